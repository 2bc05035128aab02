/**
 * Every route on a 375×812 touch phone: the page never scrolls sideways, no visible text is smaller
 * than 12 CSS px (KaTeX and SVG charts included), no chart's text is cut at its edge, and the Demos
 * menu opens inside the screen.
 */
import type { Page } from '@playwright/test';
import { demoFolderNames } from '../../build/demo-folders';
import { test, expect, openRoute, goToRoute } from './fixtures';
import { waitForVisibleDemos } from './demo-pixels';
import { clippedChartText, outsideViewport, pageOverflow, smallText } from './layout-checks';
import { exerciseIds, slideNumbers } from './site-routes';

const DEMO_NAMES = demoFolderNames();
const SLIDES = slideNumbers();
const EXERCISES = exerciseIds();

test.use({ viewport: { width: 375, height: 812 }, isMobile: true, hasTouch: true });

/** Scrolls down the page a screen at a time so lazily mounted demos and exercises render. */
async function visitWholePage(page: Page): Promise<void> {
  const height = await page.evaluate(() => document.documentElement.scrollHeight);
  for (let y = 0; y < height; y += 700) {
    await page.evaluate((top) => window.scrollTo(0, top), y);
    await waitForVisibleDemos(page);
  }
  await page.evaluate(() => window.scrollTo(0, 0));
}

/**
 * The routes in groups that each walk in one page, as a student following links does (the shell
 * disposes each view and mounts the next): far fewer page loads than a test per route, and two groups
 * run side by side on two workers. Each group opens its first route fresh.
 */
const half = <T,>(xs: readonly T[]): [T[], T[]] => [xs.slice(0, Math.ceil(xs.length / 2)), xs.slice(Math.ceil(xs.length / 2))];
const [slidesA, slidesB] = half(SLIDES.map((n) => `#/slide/${n}`));
const [exercisesA, exercisesB] = half(EXERCISES.map((id) => `#/exercise/${id}`));
const GROUPS: ReadonlyArray<{ readonly name: string; readonly routes: readonly string[] }> = [
  { name: `slides ${SLIDES[0]}–${SLIDES[slidesA.length - 1]}`, routes: slidesA },
  { name: `slides ${SLIDES[slidesA.length]}–${SLIDES.at(-1)}`, routes: slidesB },
  { name: 'every demo page and the not-found page', routes: [...DEMO_NAMES.map((name) => `#/demo/${name}`), '#/no-such-page'] },
  { name: 'the exercise list and the first half of the exercises', routes: ['#/exercises', ...exercisesA] },
  { name: 'the second half of the exercises', routes: exercisesB },
];

/**
 * Slide content sticking out past the right edge, except inside a scroll box (tables, display math,
 * code) and inside embedded demos and exercises (their own checks cover them): stricter than the
 * page's scroll width, since a box clipped by the slide would hide text without scrolling the page.
 */
function slideOverflow(page: Page): Promise<string[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll('article.slide *')]
      .filter((el) => el.getBoundingClientRect().right > window.innerWidth + 0.5)
      .filter((el) => !el.parentElement?.closest('.table-scroll, .math-display, pre, .katex, rotation-demo, rotation-exercise'))
      .map((el) => `${el.tagName.toLowerCase()}.${el.getAttribute('class') ?? ''}`),
  );
}

/** The Demos menu opens inside the screen, its items are not cut, and Escape closes it. */
async function checkMenu(page: Page, route: string): Promise<void> {
  const menu = page.locator('.nav-menu');
  await menu.locator('summary').click();
  await expect(menu.getByRole('link').first()).toBeVisible();
  expect.soft(await outsideViewport(page, '.nav-menu[open] ul'), `${route}: the Demos menu leaves the screen`).toEqual([]);
  await page.keyboard.press('Escape');
  await expect(menu).not.toHaveAttribute('open');
}

for (const group of GROUPS) {
  test(`phone, ${group.name}: no sideways scroll, no text under 12 px, the menu inside the screen`, async ({ page }) => {
    test.setTimeout(30_000 + group.routes.length * 8_000);
    for (const [i, route] of group.routes.entries()) {
      await test.step(route, async () => {
        if (i === 0) await openRoute(page, route);
        else await goToRoute(page, route);
        await expect(page.getByRole('heading', { level: 1 }).first()).toBeVisible();
        await visitWholePage(page);
        expect.soft(await pageOverflow(page), `${route}: the page scrolls sideways`).toEqual([]);
        if (route.startsWith('#/slide/')) expect.soft(await slideOverflow(page), `${route}: slide content wider than the phone`).toEqual([]);
        expect.soft(await smallText(page), `${route}: visible text under 12 px`).toEqual([]);
        expect.soft(await clippedChartText(page), `${route}: a chart's text cut at its edge`).toEqual([]);
        // The menu is the shell's, the same on every page: check it where each kind of page starts.
        if (i === 0 || route === '#/exercises' || route === '#/no-such-page') await checkMenu(page, route);
      });
    }
  });
}

test('phone: the slides’ table of contents opens inside the screen', async ({ page }) => {
  await openRoute(page, '#/slide/50');
  await page.getByRole('button', { name: 'Contents' }).click();
  await expect(page.getByRole('dialog')).toBeVisible();
  expect(await outsideViewport(page, 'dialog[open]')).toEqual([]);
  expect(await smallText(page)).toEqual([]);
});

test('phone: touch wording replaces hover wording in hints', async ({ page }) => {
  await openRoute(page, '#/slide/50');
  const detail = page.locator('.pt-detail').first();
  await expect(detail).toContainText('Tap a cell');
  await expect(detail.getByText('Hover or focus a cell')).toBeHidden();
});

test.describe('desktop', () => {
  test.use({ viewport: { width: 1280, height: 800 }, isMobile: false, hasTouch: false });

  test('Escape closes the Demos menu and gives focus back to its button', async ({ page }) => {
    await openRoute(page, '#/slide/41');
    const summary = page.locator('.nav-menu summary');
    await summary.click();
    await page.locator('.nav-menu a').first().focus();
    await page.keyboard.press('Escape');
    await expect(page.locator('.nav-menu')).not.toHaveAttribute('open');
    await expect(summary).toBeFocused();
    // The key went to the menu, not to the deck: the slide did not change.
    await expect(page).toHaveURL(/#\/slide\/41$/);
  });

  test('hints speak of hovering on a desktop', async ({ page }) => {
    await openRoute(page, '#/slide/50');
    await expect(page.locator('.pt-detail').first().getByText('Hover or focus a cell')).toBeVisible();
  });
});

/**
 * Every route on a 375×812 touch phone: the page never scrolls sideways, no visible text is smaller
 * than 12 CSS px (KaTeX and SVG charts included), and the Demos menu opens inside the screen.
 */
import { readdirSync } from 'node:fs';
import { basename, dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Page } from '@playwright/test';
import { DEMO_NAMES } from '../../src/demos/names';
import { test, expect, openRoute } from './fixtures';
import { waitForVisibleDemos } from './demo-pixels';
import { outsideViewport, pageOverflow, smallText } from './layout-checks';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '../..');
const SLIDES = readdirSync(join(ROOT, 'src/lecture/slides'))
  .filter((f) => /^\d+\.md$/.test(f))
  .map((f) => Number(f.slice(0, -3)))
  .sort((a, b) => a - b);
const EXERCISES = readdirSync(join(ROOT, 'exercises'), { recursive: true, encoding: 'utf8' })
  .filter((f) => f.endsWith('.md') && basename(f) !== 'README.md')
  .map((f) => basename(f, '.md'))
  .sort();

const ROUTES = [
  ...SLIDES.map((n) => `#/slide/${n}`),
  ...DEMO_NAMES.map((name) => `#/demo/${name}`),
  '#/exercises',
  ...EXERCISES.map((id) => `#/exercise/${id}`),
  '#/no-such-page',
];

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

for (const route of ROUTES) {
  test(`phone ${route}: no sideways scroll, no text under 12 px, the menu inside the screen`, async ({ page }) => {
    test.setTimeout(90_000);
    await openRoute(page, route);
    await expect(page.getByRole('heading', { level: 1 }).first()).toBeVisible();
    await visitWholePage(page);
    expect(await pageOverflow(page), 'the page scrolls sideways').toEqual([]);
    expect(await smallText(page), 'visible text under 12 px').toEqual([]);

    const menu = page.locator('.nav-menu');
    await menu.locator('summary').click();
    await expect(menu.getByRole('link').first()).toBeVisible();
    expect(await outsideViewport(page, '.nav-menu[open] ul'), 'the Demos menu leaves the screen').toEqual([]);
    await page.keyboard.press('Escape');
    await expect(menu).not.toHaveAttribute('open');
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

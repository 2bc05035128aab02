/**
 * The lecture deck end to end: keyboard walk through every slide and back, deep links, the
 * overview, the product table, presenter and print views, the phone layout and keyboard accessibility.
 */
import type { Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { readSlideIndex, readSlideSources, renderSlide } from '../../build/lecture-plugin';
import { demoFolderNames } from '../../build/demo-folders';
import { expect, openRoute, test } from './fixtures';
import { axeViolations } from './axe';
import { recordShifts, recordedShifts } from './layout-checks';

const SLIDES = readSlideIndex();
const FIRST = SLIDES[0];
const LAST = SLIDES[SLIDES.length - 1];
const FORMULA_COUNT = readSlideSources().reduce((sum, s) => sum + (renderSlide(s).html.match(/class="katex"/g) ?? []).length, 0);

/**
 * The deck shows slide `n`: its URL, title and visible heading, one slide at a time, no KaTeX error.
 * Read in one round trip to the page (70 slide changes × six separate assertions were most of the walk).
 */
async function expectSlide(page: Page, n: number): Promise<void> {
  const info = SLIDES.find((s) => s.n === n)!;
  const shown = () =>
    page.evaluate(() => {
      const h1 = document.querySelector<HTMLElement>('article.slide h1');
      return {
        route: location.hash.replace(/\?.*$/, ''),
        heading: h1?.textContent?.trim() ?? null,
        headingVisible: h1?.checkVisibility() ?? false,
        slides: document.querySelectorAll('article.slide').length,
        katexErrors: document.querySelectorAll('.katex-error').length,
        title: document.title,
      };
    });
  await expect
    .poll(shown, { message: `slide ${n} is shown`, intervals: [20, 50, 100, 250] })
    .toEqual({ route: `#/slide/${n}`, heading: info.title, headingVisible: true, slides: 1, katexErrors: 0, title: expect.stringMatching(new RegExp(`^${n}\\. `)) });
}

test.describe('the lecture deck', () => {
  test('walks every slide by keyboard from the first to the last and back', async ({ page }) => {
    test.setTimeout(180_000);
    // The walk is about the deck: the embedded demos and exercises stay placeholders (their code is
    // held back), so 70 slide changes do not build 3D scenes that other specs test.
    const embedded = new RegExp(`/assets/(${[...demoFolderNames(), 'widget', 'load'].join('|')})-[^/]*\\.js$`);
    await page.route(embedded, () => {});
    await openRoute(page, `#/slide/${FIRST.n}`);
    await expectSlide(page, FIRST.n);
    const keys = ['ArrowRight', 'PageDown', ' '];
    for (let i = 1; i < SLIDES.length; i++) {
      await page.keyboard.press(keys[i % keys.length]);
      await expectSlide(page, SLIDES[i].n);
    }
    // At the end, "next" stays on the last slide.
    await page.keyboard.press('ArrowRight');
    await expectSlide(page, LAST.n);
    const back = ['ArrowLeft', 'PageUp'];
    for (let i = SLIDES.length - 2; i >= 0; i--) {
      await page.keyboard.press(back[i % back.length]);
      await expectSlide(page, SLIDES[i].n);
    }
    await page.keyboard.press('End');
    await expectSlide(page, LAST.n);
    await page.keyboard.press('Home');
    await expectSlide(page, FIRST.n);
  });

  test('a deep link opens its slide, and the deck then updates in place', async ({ page }) => {
    await openRoute(page, '#/slide/56');
    await expectSlide(page, 56);
    await page.locator('section.deck').evaluate((el) => el.setAttribute('data-marker', 'same'));
    await page.getByRole('button', { name: /^Next slide/ }).click();
    await expectSlide(page, 57);
    await expect(page.locator('section.deck[data-marker="same"]')).toHaveCount(1);
    await expect(page.locator('#announcer')).toContainText('Slide 57');
    await page.goBack();
    await expectSlide(page, 56);
  });

  test('the overview lists every slide with its number and title, and opens one', async ({ page }) => {
    await openRoute(page, '#/slide/40');
    await page.keyboard.press('o');
    const dialog = page.getByRole('dialog', { name: /Contents/ });
    await expect(dialog).toBeVisible();
    const links = dialog.getByRole('link');
    await expect(links).toHaveCount(SLIDES.length);
    for (const [i, s] of SLIDES.entries()) await expect(links.nth(i)).toContainText(`${s.n} ${s.title}`);
    await expect(dialog.locator('a[aria-current="page"]')).toBeFocused();
    await dialog.getByRole('link', { name: /^62 / }).click();
    await expect(dialog).toBeHidden();
    await expectSlide(page, 62);
    // The button opens it too, and Escape closes it.
    await page.getByRole('button', { name: 'Contents' }).click();
    await expect(dialog).toBeVisible();
    await page.keyboard.press('Escape');
    await expect(dialog).toBeHidden();
  });

  test('the product table shows i·j = k and j·i = −k with the reason', async ({ page }) => {
    await openRoute(page, '#/slide/50');
    const detail = page.locator('quaternion-product-table .pt-detail');
    await page.getByRole('button', { name: 'i·j = k' }).hover();
    await expect(detail).toContainText('i·j = k');
    await expect(detail).toContainText('ijk = −1');
    await page.getByRole('button', { name: 'j·i = −k' }).focus();
    await expect(detail).toContainText('j·i = −k');
    await expect(page.getByRole('button', { name: 'j·i = −k' })).toHaveText('−k');
  });

  test('slide 52: the derivation goes step by step and the calculator multiplies what is typed', async ({ page }) => {
    await openRoute(page, '#/slide/52');
    const steps = page.locator('lecture-steps li');
    await expect(steps.nth(0)).toBeVisible();
    await expect(steps.nth(1)).toBeHidden();
    await page.getByRole('button', { name: 'Next step →' }).click();
    await expect(steps.nth(1)).toBeVisible();
    await page.getByRole('button', { name: 'Show all' }).click();
    await expect(steps.last()).toBeVisible();

    const p = page.getByLabel('p =');
    const q = page.getByLabel('q =');
    await p.fill('i');
    await q.fill('j');
    await expect(page.getByTestId('pq')).toHaveText('k');
    await expect(page.getByTestId('qp')).toHaveText('−k');
    // Typing spaces and arrows in the field must not turn the slide.
    await p.fill('');
    await p.pressSequentially('2i - j + 0.5k + 1');
    await p.press('ArrowLeft');
    await p.press('Home');
    await p.press('End');
    await expect(page).toHaveURL(/#\/slide\/52$/);
    await q.fill('2x');
    await expect(page.locator('.qcalc-msg').nth(1)).toContainText('Cannot read this');
    // The calculator reads what exercise answers may be: the slides' own j*i and (√2/2)(j + 1).
    await p.fill('i');
    await q.fill('j*i');
    await expect(page.getByTestId('pq')).toHaveText('j');
    await p.fill('(√2/2)(j + 1)');
    await q.fill('1');
    await expect(page.getByTestId('pq')).toHaveText('0.7071 j + 0.7071');
  });

  test('presenter view shows the speaker notes and keeps them while navigating', async ({ page }) => {
    await openRoute(page, '#/slide/55');
    await expect(page.locator('.presenter-panel')).toBeHidden();
    await page.keyboard.press('p');
    await expect(page).toHaveURL(/#\/slide\/55\?presenter$/);
    await expect(page.getByRole('complementary', { name: 'Presenter view' })).toContainText('half angle');
    await page.keyboard.press('ArrowRight');
    await expect(page).toHaveURL(/#\/slide\/56\?presenter$/);
    await expect(page.locator('.presenter-notes')).toContainText('720°');
    await page.getByRole('button', { name: 'Presenter' }).click();
    await expect(page.locator('.presenter-panel')).toBeHidden();
    await expect(page).toHaveURL(/#\/slide\/56$/);
  });

  test('the fullscreen button puts the deck in fullscreen, and F leaves it', async ({ page }) => {
    await openRoute(page, '#/slide/60');
    const button = page.getByRole('button', { name: 'Fullscreen' });
    await button.click();
    await expect.poll(() => page.evaluate(() => document.fullscreenElement?.className ?? '')).toContain('deck');
    await expect(button).toHaveAttribute('aria-pressed', 'true');
    await page.keyboard.press('f');
    await expect.poll(() => page.evaluate(() => document.fullscreenElement === null)).toBe(true);
    await expect(button).toHaveAttribute('aria-pressed', 'false');
  });

  test('large-type mode makes the slide text bigger', async ({ page }) => {
    await openRoute(page, '#/slide/60');
    const size = () => page.locator('article.slide').evaluate((el) => parseFloat(getComputedStyle(el).fontSize));
    const before = await size();
    await page.keyboard.press('l');
    await expect(page).toHaveURL(/\?large$/);
    await expect.poll(size).toBeGreaterThan(before * 1.3);
  });

  test('the print view has one page per slide, every formula, and descriptions instead of demos', async ({ page }) => {
    await openRoute(page, '#/slide/40?print');
    await expect(page.locator('article.slide')).toHaveCount(SLIDES.length);
    await page.emulateMedia({ media: 'print' });
    const breaks = await page.locator('article.slide').evaluateAll((els) => els.map((el) => getComputedStyle(el).breakAfter));
    expect(breaks.slice(0, -1).every((b) => b === 'page')).toBe(true);
    expect(breaks.filter((b) => b === 'page')).toHaveLength(SLIDES.length - 1);
    await expect(page.locator('.deck-toolbar')).toBeHidden();
    await expect(page.locator('rotation-demo')).toHaveCount(0);
    await expect(page.locator('.demo-print').first()).toBeVisible();
    await expect(page.locator('.katex-error')).toHaveCount(0);
    // Exactly as many formulas as the build rendered (each $…$ or $$…$$ is one .katex element).
    await expect(page.locator('.katex')).toHaveCount(FORMULA_COUNT);
    // Every slide's h1 is there, in order.
    await expect(page.locator('article.slide h1')).toHaveText(SLIDES.map((s) => s.title));
  });

  test('controls are reachable by keyboard with a visible focus ring, and text slides pass axe', async ({ page }) => {
    await openRoute(page, '#/slide/47');
    const next = page.getByRole('button', { name: /^Next slide/ });
    await next.focus();
    const outline = await next.evaluate((el) => getComputedStyle(el).outlineStyle);
    expect(outline).not.toBe('none');
    await page.keyboard.press('Enter');
    await expectSlide(page, 48);
    for (const n of [47, 50, 62, 67, 72]) {
      await openRoute(page, `#/slide/${n}`);
      await expect(page.locator('article.slide h1')).toBeVisible();
      const scope = { include: 'section.deck', exclude: ['rotation-demo', 'rotation-exercise'], tags: ['wcag2a', 'wcag2aa'], impacts: ['minor', 'moderate', 'serious', 'critical'] } as const;
      expect(await axeViolations(page, `slide ${n}`, scope)).toEqual([]);
    }
  });

  test('a text slide loads under 80 KB of gzipped JavaScript, without three.js or KaTeX JavaScript', async ({ page }) => {
    const dist = resolve(process.env.E2E_DIST ?? 'dist');
    const scripts = new Set<string>();
    page.on('request', (r) => {
      const path = new URL(r.url()).pathname;
      if (path.endsWith('.js')) scripts.add(path);
    });
    await openRoute(page, '#/slide/47');
    await expectSlide(page, 47);
    await page.waitForLoadState('networkidle');
    const sizes = [...scripts].map((p) => ({ p, gz: gzipSync(readFileSync(resolve(dist, '.' + p))).length }));
    const total = sizes.reduce((a, s) => a + s.gz, 0);
    expect(total, sizes.map((s) => `${s.p}: ${s.gz}`).join('\n')).toBeLessThan(80 * 1024);
    const source = sizes.map((s) => readFileSync(resolve(dist, '.' + s.p), 'utf8')).join('\n');
    expect(source).not.toContain('WebGLRenderer');
    expect(source).not.toContain('KaTeX parse error');
  });
});

test('a slide page at 1350 px does not move sideways when the lecture’s stylesheet comes after the first paint', async ({ page }) => {
  await page.setViewportSize({ width: 1350, height: 940 });
  // Hold the lecture's stylesheets back, as a slow network would: the shell paints first.
  let release: () => void = () => {};
  const held = new Promise<void>((resolve) => (release = resolve));
  await page.route(/\/assets\/(slide-view|katex)-[^/]*\.css$/, async (route) => {
    await held;
    await route.continue();
  });
  await page.addInitScript(recordShifts, true);
  // Not until the load event: the held stylesheets hold it back too.
  await page.goto('./#/slide/58', { waitUntil: 'commit' });
  const main = page.locator('main#main');
  await expect(main).toHaveAttribute('data-view', 'slide');
  await expect(main.locator('.loading')).toBeVisible();
  await page.waitForFunction(() => performance.getEntriesByName('first-contentful-paint').length > 0);
  const before = (await main.boundingBox())!;
  release();
  await page.locator('main#main[data-route]:not([aria-busy])').waitFor();
  await expect(page.getByRole('heading', { level: 1 }).last()).toBeVisible();
  const after = (await main.boundingBox())!;
  expect(after.x, 'the page keeps its left edge').toBe(before.x);
  expect(after.width, 'the page keeps its width').toBe(before.width);
  const shifts = await recordedShifts(page);
  expect(shifts.reduce((sum, s) => sum + s.value, 0), `layout shifts: ${JSON.stringify(shifts)}`).toBeLessThan(0.01);
});

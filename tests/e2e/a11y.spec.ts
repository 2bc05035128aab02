/**
 * Accessibility audit: axe-core on every route kind, in light and dark themes.
 * Fails on any violation of serious or critical impact.
 *
 * Each page is opened once and audited in both themes (the theme changes colours only, through the
 * prefers-color-scheme media query, so switching it on the open page is the same as opening it dark,
 * and the second theme's pass needs only the colour rules). Long walks are split so both workers share them.
 */
import type { Page } from '@playwright/test';
import { readSlideIndex } from '../../build/lecture-plugin';
import { demoFolderNames } from '../../build/demo-folders';

import { test, expect, openRoute, goToRoute } from './fixtures';
import { exerciseIds } from './site-routes';
import { axeViolations, type AxeScope } from './axe';

const DEMO_NAMES = demoFolderNames();

const SLIDES = readSlideIndex();

async function audit(page: Page, label: string, scope: AxeScope): Promise<void> {
  expect(await axeViolations(page, label, scope), `axe violations on ${label}`).toEqual([]);
}

/** The rules whose outcome depends on the colours, the only thing a theme changes. */
const COLOUR_RULES = ['color-contrast', 'link-in-text-block'];

/**
 * Audits the open page in both themes: every rule in the theme the page is in, then the colour rules
 * (or, with `everyRuleInBoth`, every rule) in the other theme, where the page stays. A walk so switches
 * theme once per page instead of twice, and each page still gets every rule in one theme and the
 * colours in both. `include` limits the audit to a part of the page: in a walk, the site's header and
 * navigation (the same on every page) are audited on the walk's first page only.
 */
async function auditBothThemes(page: Page, label: string, options: { include?: string; everyRuleInBoth?: boolean } = {}): Promise<void> {
  // Buttons ease their background into a new theme (up to a second on a busy machine); the audit is
  // of the colours the student ends up seeing, so the transitions are switched off for it.
  await page.evaluate(() => {
    if (document.getElementById('e2e-no-transitions')) return;
    const style = document.createElement('style');
    style.id = 'e2e-no-transitions';
    style.textContent = '*, *::before, *::after { transition: none !important; }';
    document.head.append(style);
  });
  const dark = await page.evaluate(() => matchMedia('(prefers-color-scheme: dark)').matches);
  const [first, second] = dark ? (['dark', 'light'] as const) : (['light', 'dark'] as const);
  await audit(page, `${label} (${first})`, { include: options.include });
  await page.emulateMedia({ colorScheme: second });
  await page.waitForFunction(() =>
    document.getAnimations().every((a) => !(a instanceof CSSTransition) || a.playState !== 'running'),
  );
  await audit(page, `${label} (${second})`, { rules: options.everyRuleInBoth ? undefined : COLOUR_RULES, include: options.include });
}

/** Splits `xs` into `n` runs of nearly equal length (long walks run side by side on the workers). */
function chunks<T>(xs: readonly T[], n: number): T[][] {
  const size = Math.ceil(xs.length / n);
  return Array.from({ length: n }, (_, i) => xs.slice(i * size, (i + 1) * size)).filter((c) => c.length > 0);
}

for (const part of chunks(SLIDES, 2)) {
  test(`slides ${part[0]!.n}–${part.at(-1)!.n} pass the audit in both themes`, async ({ page }) => {
    test.setTimeout(40_000 + part.length * 8_000);
    await openRoute(page, `#/slide/${part[0]!.n}`);
    // Walk the deck with the keyboard so each slide is audited as a student reaches it.
    for (const [i, slide] of part.entries()) {
      if (i > 0) await page.keyboard.press('ArrowRight');
      await expect(page).toHaveURL(new RegExp(`#/slide/${slide.n}$`));
      await expect(page.getByRole('heading', { level: 1 }).first()).toHaveText(slide.title);
      await auditBothThemes(page, `#/slide/${slide.n}`, { include: i === 0 ? undefined : 'main' });
    }
  });
}

test('every demo page passes the audit in both themes', async ({ page }) => {
  test.setTimeout(360_000);
  for (const [i, name] of DEMO_NAMES.entries()) {
    if (i === 0) await openRoute(page, `#/demo/${name}`);
    else await goToRoute(page, `#/demo/${name}`);
    await expect(page.getByRole('heading', { level: 1 }).first()).toBeVisible();
    // The demo has mounted: its controls and readouts are in the page.
    await expect(page.locator('.demo-page-stage [data-demo]').first()).toBeVisible();
    await auditBothThemes(page, `#/demo/${name}`, { include: i === 0 ? undefined : 'main', everyRuleInBoth: true });
  }
});

const EXERCISE_HREFS = exerciseIds().map((id) => `#/exercise/${id}`);
for (const [k, part] of chunks(['#/exercises', ...EXERCISE_HREFS], 3).entries()) {
  test(`the exercise list and the exercises, part ${k + 1} of 3, pass the audit in both themes`, async ({ page }) => {
    test.setTimeout(40_000 + part.length * 8_000);
    for (const [i, href] of part.entries()) {
      if (i === 0) await openRoute(page, href);
      else await goToRoute(page, href);
      if (href !== '#/exercises') await expect(page.getByRole('button', { name: 'Check' }).first()).toBeVisible();
      await auditBothThemes(page, href, { include: i === 0 ? undefined : 'main' });
    }
  });
}

test('the exercise list links every exercise', async ({ page }) => {
  await openRoute(page, '#/exercises');
  const hrefs = await page.locator('main a[href^="#/exercise/"]').evaluateAll((as) => [...new Set(as.map((a) => a.getAttribute('href')!))]);
  expect(hrefs.sort()).toEqual([...EXERCISE_HREFS].sort());
});

test('the not-found page passes the audit in both themes', async ({ page }) => {
  await openRoute(page, '#/nowhere');
  await expect(page.locator('.not-found')).toBeVisible();
  await auditBothThemes(page, '#/nowhere', { everyRuleInBoth: true });
});

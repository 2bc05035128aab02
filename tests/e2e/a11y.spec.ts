/**
 * Accessibility audit (hardening issue): axe-core on every route kind, in light and dark themes.
 * Fails on any violation of serious or critical impact.
 *
 * Each page is opened once and audited in both themes (the theme changes colours only, through the
 * prefers-color-scheme media query, so switching it on the open page is the same as opening it dark).
 */
import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import { readSlideIndex } from '../../build/lecture-plugin';
import { demoFolderNames } from '../../build/demo-folders';

const DEMO_NAMES = demoFolderNames();
import { test, expect, openRoute } from './fixtures';

const SLIDES = readSlideIndex();
const THEMES = ['light', 'dark'] as const;

async function audit(page: Page, label: string, onlyRules?: string[]): Promise<void> {
  const builder = new AxeBuilder({ page }).withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa']);
  const results = await (onlyRules ? builder.withRules(onlyRules) : builder).analyze();
  const serious = results.violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map((v) => `${label}: ${v.id} (${v.impact}): ${v.help} — ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(' | ')}`);
  expect(serious, `axe violations on ${label}`).toEqual([]);
}

/** Audits the open page in the light theme, then the dark one (`darkRules`: only these rules there), and goes back to light. */
async function auditBothThemes(page: Page, label: string, darkRules?: string[]): Promise<void> {
  for (const colorScheme of THEMES) {
    await page.emulateMedia({ colorScheme });
    // Buttons ease their background into the new theme; audit the colours the student ends up seeing.
    await page.waitForFunction(() =>
      document.getAnimations().every((a) => !(a instanceof CSSTransition) || a.playState !== 'running'),
    );
    await audit(page, `${label} (${colorScheme})`, colorScheme === 'dark' ? darkRules : undefined);
  }
  await page.emulateMedia({ colorScheme: 'light' });
}

// Each test does what two did before (one per theme), so it has both budgets.
test('every slide passes the audit in both themes', async ({ page }) => {
  test.setTimeout(480_000);
  await openRoute(page, `#/slide/${SLIDES[0].n}`);
  // Walk the deck with the keyboard so each slide is audited as a student reaches it.
  for (const [i, slide] of SLIDES.entries()) {
    if (i > 0) await page.keyboard.press('ArrowRight');
    await expect(page).toHaveURL(new RegExp(`#/slide/${slide.n}$`));
    await expect(page.getByRole('heading', { level: 1 }).first()).toHaveText(slide.title);
    // The dark pass re-checks contrast; the light pass checks everything.
    await auditBothThemes(page, `#/slide/${slide.n}`, ['color-contrast']);
  }
});

test('every demo page passes the audit in both themes', async ({ page }) => {
  test.setTimeout(360_000);
  for (const name of DEMO_NAMES) {
    await openRoute(page, `#/demo/${name}`);
    await expect(page.getByRole('heading', { level: 1 }).first()).toBeVisible();
    // The demo has mounted: its controls and readouts are in the page.
    await expect(page.locator('.demo-page-stage > *').first()).toBeVisible();
    await auditBothThemes(page, `#/demo/${name}`);
  }
});

test('the exercise list and every exercise pass the audit in both themes', async ({ page }) => {
  test.setTimeout(360_000);
  await openRoute(page, '#/exercises');
  await auditBothThemes(page, '#/exercises');
  const hrefs = await page.locator('main a[href^="#/exercise/"]').evaluateAll((as) => [...new Set(as.map((a) => a.getAttribute('href')!))]);
  expect(hrefs.length).toBeGreaterThanOrEqual(8);
  for (const href of hrefs) {
    await openRoute(page, href);
    await expect(page.getByRole('button', { name: 'Check' }).first()).toBeVisible();
    await auditBothThemes(page, href);
  }
});

test('the not-found page passes the audit in both themes', async ({ page }) => {
  await openRoute(page, '#/nowhere');
  await expect(page.locator('.not-found')).toBeVisible();
  await auditBothThemes(page, '#/nowhere');
});

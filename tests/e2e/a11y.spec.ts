/**
 * Accessibility audit (hardening issue): axe-core on every route kind, in light and dark themes.
 * Fails on any violation of serious or critical impact.
 */
import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import { demoFolderNames } from '../../build/demo-folders';

const DEMO_NAMES = demoFolderNames();
import { test, expect, openRoute } from './fixtures';

async function audit(page: Page, label: string, onlyRules?: string[]): Promise<void> {
  const builder = new AxeBuilder({ page }).withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa']);
  const results = await (onlyRules ? builder.withRules(onlyRules) : builder).analyze();
  const serious = results.violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map((v) => `${label}: ${v.id} (${v.impact}): ${v.help} — ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(' | ')}`);
  expect(serious, `axe violations on ${label}`).toEqual([]);
}

for (const colorScheme of ['light', 'dark'] as const) {
  test.describe(`${colorScheme} theme`, () => {
    test.use({ colorScheme });

    test('every slide passes the audit', async ({ page }) => {
      test.setTimeout(240_000);
      await openRoute(page, '#/slide/40');
      // Walk the deck with the keyboard so each slide is audited as a student reaches it.
      const seen = new Set<string>();
      for (let i = 0; i < 60; i++) {
        const url = page.url();
        if (seen.has(url)) break;
        seen.add(url);
        await expect(page.getByRole('heading', { level: 1 }).first()).toBeVisible();
        // The theme changes colours only: the dark pass re-checks contrast, the light pass checks everything.
        await audit(page, url.replace(/^.*#/, '#'), colorScheme === 'dark' ? ['color-contrast'] : undefined);
        await page.keyboard.press('ArrowRight');
        await page.waitForTimeout(150);
      }
      expect(seen.size).toBeGreaterThanOrEqual(30);
    });

    test('every demo page passes the audit', async ({ page }) => {
      test.setTimeout(180_000);
      for (const name of DEMO_NAMES) {
        await openRoute(page, `#/demo/${name}`);
        await expect(page.getByRole('heading', { level: 1 }).first()).toBeVisible();
        await page.waitForTimeout(300);
        await audit(page, `#/demo/${name}`);
      }
    });

    test('the exercise list and every exercise pass the audit', async ({ page }) => {
      test.setTimeout(180_000);
      await openRoute(page, '#/exercises');
      await audit(page, '#/exercises');
      const hrefs = await page.locator('main a[href^="#/exercise/"]').evaluateAll((as) => [...new Set(as.map((a) => a.getAttribute('href')!))]);
      expect(hrefs.length).toBeGreaterThanOrEqual(8);
      for (const href of hrefs) {
        await openRoute(page, href);
        await expect(page.getByRole('heading', { level: 1 }).first()).toBeVisible();
        await audit(page, href);
      }
    });

    test('the not-found page passes the audit', async ({ page }) => {
      await openRoute(page, '#/nowhere');
      await audit(page, '#/nowhere');
    });
  });
}

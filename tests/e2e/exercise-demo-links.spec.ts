/**
 * The "verify it in the demo" links of the shipped exercises open their demos in the browser, and the
 * demo understands every setting in the link (none is reported as ignored).
 */
import { discoverExercises } from '../../build/exercises/discover';
import { test, expect, openRoute, goToRoute } from './fixtures';

test('a "verify it in the demo" link of each demo, from the shipped exercises, opens it with all its settings understood', async ({ page }) => {
  // Every link of every variant is read by the demos' own deep-link readers in a unit test
  // (tests/unit/exercises/demo-links.test.ts); here one link per demo makes the trip in the browser.
  const byDemo = new Map<string, string>();
  for (const e of discoverExercises()) {
    for (const v of e.parsed?.exercise.variants ?? []) {
      const name = v.verifyDemo?.match(/^#\/demo\/([^?]+)/)?.[1];
      if (name && !byDemo.has(name)) byDemo.set(name, v.verifyDemo!);
    }
  }
  expect(byDemo.size).toBeGreaterThanOrEqual(5);
  test.setTimeout(30_000 + 5_000 * byDemo.size);
  for (const [i, link] of [...byDemo.values()].entries()) {
    // One page, as a student clicking the links one after another (no reload between them).
    if (i === 0) await openRoute(page, link);
    else await goToRoute(page, link);
    await expect(page.locator('.not-found')).toHaveCount(0);
    await expect(page.getByRole('heading', { level: 1 })).toBeVisible();
    await expect(page.locator('main section.demo'), link).toBeVisible();
    await expect(page.locator('main'), link).not.toContainText(/ignored/i);
  }
});

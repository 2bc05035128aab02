/**
 * Offline on a real static host. The built site is served by a strict static server
 * (scripts/static-server.mjs: a missing file is a 404, no index.html fallback), at the root (the
 * suite's web server) and under a sub-path, as on GitHub Pages or an institute's web space.
 * After the first visit the service worker has precached the site; with the network off, a reload
 * shows a slide, and the exercise and demo routes (lazy chunks never loaded online) still work.
 */
import type { BrowserContext, Page } from '@playwright/test';
import { resolve } from 'node:path';
// @ts-expect-error plain ES module without types, shared with playwright.config.ts
import { startStaticServer } from '../../scripts/static-server.mjs';
import { test, expect, openRoute } from './fixtures';

const DIST = resolve(process.env.E2E_DIST ?? 'dist');
const SUB_PATH = '/courses/geometry/rotations/';

/**
 * Waits until a service worker controls the page (it installed, i.e. precached everything, and
 * activated) and returns its scope; says so at once when the install failed (a first registration
 * whose install rejects, e.g. on a 404, is removed again).
 */
async function waitForServiceWorker(page: Page): Promise<string> {
  return page.evaluate(async () => {
    let seen = false;
    for (let waited = 0; waited < 90_000; waited += 250) {
      if (navigator.serviceWorker.controller) return (await navigator.serviceWorker.ready).scope;
      const registration = await navigator.serviceWorker.getRegistration();
      if (registration) seen = true;
      else if (seen) return 'no service worker: its install failed (a precached file could not be fetched)';
      await new Promise((done) => setTimeout(done, 250));
    }
    return 'no service worker after 90 s';
  });
}

async function checkOffline(page: Page, context: BrowserContext, expectedScope: string): Promise<void> {
  await openRoute(page, '#/slide/40');
  // Fails here when a precached file is a 404: addAll rejects, the worker never activates.
  expect(await waitForServiceWorker(page)).toBe(expectedScope);
  await context.setOffline(true);
  await expect(page.locator('.offline-note')).toBeVisible();

  await page.reload();
  await expect(page.getByRole('heading', { level: 1 }).first()).toBeVisible();
  await expect(page.locator('main#main')).toContainText(/3D rotations/i);
  await expect(page.locator('.offline-note')).toBeVisible();

  // An exercise, graded offline (its chunk and KaTeX come from the cache).
  await openRoute(page, '#/exercise/left-90');
  await page.getByRole('textbox', { name: /^Answer/ }).fill('cos(45°) + sin(45°) j');
  await page.getByRole('button', { name: 'Check' }).click();
  await expect(page.locator('.exercise-status')).toHaveText(/^Correct/);

  // A 3D demo (three.js chunk from the cache) draws frames.
  await openRoute(page, '#/demo/slerp-nlerp');
  await expect(page.locator('main section.demo .demo-figure').first()).toHaveAttribute('data-frames', /^[1-9]/);
  await context.setOffline(false);
  await expect(page.locator('.offline-note')).toBeHidden();
}

test.describe('offline on a strict static host', () => {
  // The one spec that lets the site's service worker register (the others block it: playwright.config.ts).
  test.use({ serviceWorkers: 'allow' });
  // A first visit that precaches the whole site, then three routes offline: slower than most tests.
  test.slow();
  test('at the site root: the worker installs, and offline a slide, an exercise and a demo work', async ({ page, context, baseURL }) => {
    const missing = await page.request.get('./assets/no-such-file.js');
    expect(missing.status(), 'the suite must run on a strict server (404 for a missing file)').toBe(404);
    await checkOffline(page, context, baseURL!);
  });

  test('under a sub-path: the worker installs with that scope, and offline the site works', async ({ browser }) => {
    const host = await startStaticServer({ dir: DIST, prefix: SUB_PATH });
    try {
      const context = await browser.newContext({ baseURL: host.url, serviceWorkers: 'allow' });
      const page = await context.newPage();
      const problems: string[] = [];
      page.on('console', (m) => (m.type() === 'error' || m.type() === 'warning') && problems.push(m.text()));
      page.on('pageerror', (e) => problems.push(e.message));
      expect((await page.request.get(new URL('../', host.url).href)).status(), 'nothing is served above the sub-path').toBe(404);
      await checkOffline(page, context, host.url);
      expect(problems).toEqual([]);
      await context.close();
    } finally {
      await host.close();
    }
  });
});

/**
 * The shared Playwright fixtures: every test fails if the page logs a console error or warning, or
 * throws an uncaught error. Import `test` and `expect` from here, not from @playwright/test.
 *
 * `test` gives each test a fresh browser context and page. `pageSharingTest` gives the tests of one
 * worker one page that lives as long as the worker: a test then moves through the site as a student
 * does (hash navigation with `showRoute`, no reload), which saves a new context and a page load (about
 * 1.5 s on two cores with software WebGL) per test. Each test still starts at the viewport and media
 * it asks for, with no routes held and empty storage.
 */
import { test as base, expect, type Page } from '@playwright/test';
import { BASE_URL, DEFAULT_VIEWPORT, SERVICE_WORKERS, SERVICE_WORKER_BLOCKED } from './site-url';
// @ts-expect-error plain ES module without types, shared with playwright.config.ts
import { SOFTWARE_COMPOSITOR_MESSAGE } from '../../scripts/browser.mjs';

export interface ConsoleWatch {
  /** Messages collected so far (type: text). */
  readonly messages: string[];
  /** Allows messages matching `pattern` for this test (e.g. the expected "WebGL unavailable"). */
  allow(pattern: RegExp): void;
}

export const test = base.extend<{ consoleWatch: ConsoleWatch }>({
  consoleWatch: [
    async ({ page }, use, testInfo) => {
      const messages: string[] = [];
      // Playwright's own note when it blocks the service worker, and Chromium's when its software
      // compositor (a test flag, see scripts/browser.mjs) reads a WebGL frame back: neither is the site's.
      const allowed: RegExp[] = [SERVICE_WORKER_BLOCKED, SOFTWARE_COMPOSITOR_MESSAGE as RegExp];
      const onConsole = (msg: import('@playwright/test').ConsoleMessage): void => {
        const type = msg.type();
        if (type === 'error' || type === 'warning') messages.push(`${type}: ${msg.text()} (${msg.location().url})`);
      };
      const onPageError = (error: Error): void => void messages.push(`pageerror: ${error.message}`);
      page.on('console', onConsole);
      page.on('pageerror', onPageError);
      await use({ messages, allow: (p) => allowed.push(p) });
      // A shared page outlives the test: the next test collects its own messages.
      page.off('console', onConsole);
      page.off('pageerror', onPageError);
      const unexpected = messages.filter((m) => !allowed.some((p) => p.test(m)));
      if (testInfo.status === testInfo.expectedStatus) {
        expect(unexpected, 'console errors, warnings or page errors').toEqual([]);
      }
    },
    { auto: true },
  ],
});

/** One page per worker, handed to each test as `page` (see the module comment). */
export const pageSharingTest = test.extend<object, { workerPage: { page: Page | null } }>({
  workerPage: [
    async ({ browser }, use) => {
      const holder: { page: Page | null } = { page: null };
      await use(holder);
      await holder.page?.context().close();
    },
    { scope: 'worker' },
  ],
  page: async ({ workerPage, browser, viewport }, use) => {
    // A test that crashed or closed the page leaves a new one for the next.
    if (!workerPage.page || workerPage.page.isClosed()) {
      await workerPage.page?.context().close().catch(() => {});
      const context = await browser.newContext({ baseURL: BASE_URL, viewport: DEFAULT_VIEWPORT, serviceWorkers: SERVICE_WORKERS });
      workerPage.page = await context.newPage();
    }
    const page = workerPage.page;
    await page.setViewportSize(viewport ?? DEFAULT_VIEWPORT);
    await page.emulateMedia({ colorScheme: 'light', reducedMotion: 'no-preference', media: 'screen' });
    if (page.url().startsWith(BASE_URL)) await page.evaluate(() => (localStorage.clear(), sessionStorage.clear()));
    await use(page);
    await page.unrouteAll({ behavior: 'ignoreErrors' });
  },
});

export { expect };

const asHash = (hash: string): string => (hash.startsWith('#') ? hash : '#' + hash);

/** Opens a hash route of the built site (a fresh page load) and waits for the shell to render it. */
export async function openRoute(page: Page, hash: string): Promise<void> {
  await page.goto(`./${asHash(hash)}`);
  await page.locator('main#main[data-route]:not([aria-busy])').waitFor();
  await expect(page.locator('main#main .loading')).toHaveCount(0);
}

/**
 * Shows a route in a fresh state: by hash navigation when the page already holds the site (the
 * shell disposes the old view and mounts the new one), by loading the page otherwise. Showing the
 * route the page is on passes through the not-found page first, so the view is mounted anew.
 */
export async function showRoute(page: Page, hash: string): Promise<void> {
  const onSite = page.url().startsWith(BASE_URL) && (await page.locator('main#main[data-route]').count()) > 0;
  if (!onSite) return openRoute(page, hash);
  if ((await page.evaluate(() => location.hash)) === asHash(hash)) {
    await goToRoute(page, '#/e2e-fresh-view');
  }
  await goToRoute(page, hash);
  await expect(page.locator('main#main .loading')).toHaveCount(0);
}

/**
 * Goes to a hash route inside the open page, as a link click does (no reload: the shell disposes the
 * old view and mounts the new one), and waits until the shell says the new view stands (`data-route`).
 */
export async function goToRoute(page: Page, hash: string): Promise<void> {
  const target = await page.evaluate((h) => {
    const before = location.hash;
    location.hash = h;
    return { now: location.hash, same: location.hash === before };
  }, asHash(hash));
  if (target.same) return;
  await page.waitForFunction((h) => {
    const main = document.querySelector<HTMLElement>('main#main');
    return main?.dataset.route === h && !main.hasAttribute('aria-busy');
  }, target.now);
}

/**
 * The shared Playwright fixture: every test fails if the page logs a console error or warning, or
 * throws an uncaught error. Import `test` and `expect` from here, not from @playwright/test.
 */
import { test as base, expect, type Page } from '@playwright/test';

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
      const allowed: RegExp[] = [];
      page.on('console', (msg) => {
        const type = msg.type();
        if (type === 'error' || type === 'warning') messages.push(`${type}: ${msg.text()} (${msg.location().url})`);
      });
      page.on('pageerror', (error) => messages.push(`pageerror: ${error.message}`));
      await use({ messages, allow: (p) => allowed.push(p) });
      const unexpected = messages.filter((m) => !allowed.some((p) => p.test(m)));
      if (testInfo.status === testInfo.expectedStatus) {
        expect(unexpected, 'console errors, warnings or page errors').toEqual([]);
      }
    },
    { auto: true },
  ],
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

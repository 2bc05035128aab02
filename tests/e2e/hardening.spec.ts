import { test, expect, openRoute } from './fixtures';

test.describe('offline and hosting', () => {
  test('after the first visit the site works offline and says it is offline', async ({ page, context }) => {
    await openRoute(page, '#/slide/40');
    await page.evaluate(async () => {
      const registration = await navigator.serviceWorker.ready;
      // Wait until the worker controlling this page has finished precaching.
      if (!navigator.serviceWorker.controller) {
        await new Promise<void>((resolve) => navigator.serviceWorker.addEventListener('controllerchange', () => resolve(), { once: true }));
      }
      return registration.active?.state;
    });
    await context.setOffline(true);
    await expect(page.locator('.offline-note')).toBeVisible();
    await page.reload();
    await expect(page.getByRole('heading', { level: 1 }).first()).toBeVisible();
    await expect(page.locator('.offline-note')).toBeVisible();
    await page.goto('./#/exercises');
    await expect(page.getByRole('heading', { level: 1 }).first()).toBeVisible();
    await context.setOffline(false);
    await expect(page.locator('.offline-note')).toBeHidden();
  });
});

test('the built page carries a Content Security Policy without unsafe-eval or inline scripts', async ({ page, request }) => {
  const html = await (await request.get('./')).text();
  const csp = /http-equiv="Content-Security-Policy" content="([^"]+)"/.exec(html)?.[1].replace(/&#39;/g, "'");
  expect(csp).toBeTruthy();
  expect(csp).toContain("script-src 'self'");
  expect(csp).not.toContain('unsafe-eval');
  expect(/script-src[^;]*unsafe-inline/.test(csp!)).toBe(false);
  // No inline script in the page itself.
  expect(html).not.toMatch(/<script(?![^>]*\bsrc=)[^>]*>/);
  // The fixture fails this test on any CSP violation the page logs.
  await openRoute(page, '#/slide/40');
  await expect(page.getByRole('heading', { level: 1 }).first()).toBeVisible();
});

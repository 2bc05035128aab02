import { test, expect, openRoute } from './fixtures';

// Offline on a strict static host, at the root and under a sub-path: offline.spec.ts.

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

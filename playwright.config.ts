import { defineConfig } from '@playwright/test';
// @ts-expect-error plain ES module without types, shared with scripts/ensure-browser.mjs
import { findTestBrowser, E2E_CHROMIUM_ARGS } from './scripts/browser.mjs';

import { BASE_URL, DEFAULT_VIEWPORT, E2E_PORT as PORT, SERVICE_WORKERS } from './tests/e2e/site-url';

const browser = findTestBrowser() as { path: string } | undefined;
// E2E_DIST lets several working copies of the build be tested side by side (default: dist/).
const DIST = process.env.E2E_DIST ?? 'dist';

export default defineConfig({
  testDir: 'tests/e2e',
  fullyParallel: true,
  workers: process.env.E2E_WORKERS ? Number(process.env.E2E_WORKERS) : 2,
  retries: process.env.CI ? 1 : 0,
  timeout: 60_000,
  expect: { timeout: 10_000 },
  reporter: process.env.CI ? [['list'], ['./tests/e2e/summary-reporter.ts']] : [['list'], ['./tests/e2e/summary-reporter.ts']],
  use: {
    baseURL: BASE_URL,
    viewport: DEFAULT_VIEWPORT,
    browserName: 'chromium',
    launchOptions: {
      executablePath: browser?.path,
      args: E2E_CHROMIUM_ARGS,
    },
    // The service worker would precache the shell in every new context and, after a test's first step,
    // fetch the whole course (173 files) in the background: CPU and requests for tests that never go
    // offline. Only offline.spec.ts, which tests it, lets it register (see SERVICE_WORKERS in tests/e2e/site-url.ts).
    serviceWorkers: SERVICE_WORKERS,
    trace: 'off',
    screenshot: 'off',
  },
  // The tests run against the built site (npm run build), served as a static host would: a missing
  // file is a 404 (no index.html fallback, unlike `vite preview`), so the offline test sees what a real host does.
  webServer: {
    command: `node scripts/static-server.mjs --dir ${DIST} --port ${PORT} --host 127.0.0.1`,
    url: `http://127.0.0.1:${PORT}/`,
    reuseExistingServer: !process.env.CI,
    timeout: 60_000,
  },
});

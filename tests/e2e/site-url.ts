/** Where the tests find the built site: one definition for playwright.config.ts and the fixtures. */
export const E2E_PORT = Number(process.env.E2E_PORT ?? 4317);
export const BASE_URL = `http://127.0.0.1:${E2E_PORT}/`;
/** The viewport of every test that does not ask for another. */
export const DEFAULT_VIEWPORT = { width: 1280, height: 800 } as const;
/**
 * Service workers are blocked in every test context but offline.spec.ts's: a registration would
 * download the whole course behind each test (see playwright.config.ts).
 */
export const SERVICE_WORKERS = 'block' as const;
/** What Playwright logs in the page when it blocks the site's `navigator.serviceWorker.register`. */
export const SERVICE_WORKER_BLOCKED = /Service Worker registration blocked by Playwright/;

/** Where the tests find the built site: one definition for playwright.config.ts and the fixtures. */
export const E2E_PORT = Number(process.env.E2E_PORT ?? 4317);
export const BASE_URL = `http://127.0.0.1:${E2E_PORT}/`;
/** The viewport of every test that does not ask for another. */
export const DEFAULT_VIEWPORT = { width: 1280, height: 800 } as const;

// Finds a Chromium for the end-to-end tests without downloading one where possible.
// Order: $CHROMIUM_PATH, a Chromium/Chrome on the PATH, Playwright's own managed browser.
import { existsSync, accessSync, constants } from 'node:fs';
import { delimiter, join } from 'node:path';
import { createRequire } from 'node:module';

const NAMES = ['chromium', 'chromium-browser', 'google-chrome', 'google-chrome-stable', 'chrome'];

function isExecutable(path) {
  try {
    accessSync(path, constants.X_OK);
    return true;
  } catch {
    return false;
  }
}

/** Playwright's managed Chromium, if `npx playwright install chromium` has put one on this machine. */
function playwrightManaged() {
  try {
    const require = createRequire(import.meta.url);
    const { chromium } = require('playwright-core');
    const path = chromium.executablePath();
    return path && existsSync(path) ? path : undefined;
  } catch {
    return undefined;
  }
}

/**
 * Returns `{ path, source }` of the browser to use, or undefined if none is found.
 * @returns {{ path: string, source: string } | undefined}
 */
export function findChromium() {
  const fromEnv = process.env.CHROMIUM_PATH;
  if (fromEnv) {
    if (isExecutable(fromEnv)) return { path: fromEnv, source: 'CHROMIUM_PATH' };
    throw new Error(`CHROMIUM_PATH is set to "${fromEnv}", but no executable is there.`);
  }
  for (const dir of (process.env.PATH ?? '').split(delimiter)) {
    for (const name of NAMES) {
      const candidate = join(dir, name);
      if (dir && isExecutable(candidate)) return { path: candidate, source: 'PATH' };
    }
  }
  const managed = playwrightManaged();
  return managed ? { path: managed, source: 'Playwright' } : undefined;
}

/** Launch flags: headless WebGL through SwiftShader, no background traffic on a closed network. */
export const CHROMIUM_ARGS = [
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--ignore-gpu-blocklist',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-quic',
  '--no-first-run',
  '--no-sandbox',
];

/**
 * The end-to-end tests' flags: CHROMIUM_ARGS, and the page's text and boxes rasterized by Skia on the
 * CPU instead of through SwiftShader's GL (WebGL still draws through SwiftShader). Measured on the
 * demo contract and accessibility specs: the GPU process's CPU time fell from 103 s to 73 s and the
 * specs' wall time from 2 min 21 s to 2 min 03 s, on 2 cores. Benchmarks keep CHROMIUM_ARGS, the
 * browser a student with a software GPU would have.
 */
export const E2E_CHROMIUM_ARGS = [...CHROMIUM_ARGS, '--disable-gpu-rasterization'];

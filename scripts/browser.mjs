// Finds a Chromium for the end-to-end tests and the benchmarks without downloading one where possible.
// Order: $CHROMIUM_PATH, a Chromium/Chrome on the PATH, Playwright's own managed browser.
import { existsSync, accessSync, constants } from 'node:fs';
import { delimiter, join } from 'node:path';
import { createRequire } from 'node:module';

/** Full browsers, as a student runs them (the benchmarks and Lighthouse measure one of these). */
const NAMES = ['chromium', 'chromium-browser', 'google-chrome', 'google-chrome-stable', 'chrome'];
/** Chromium's headless shell: the same Blink, V8 and ANGLE/SwiftShader, without the desktop shell. */
const HEADLESS_SHELL_NAMES = ['chromium-headless-shell', 'chrome-headless-shell'];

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

/** The first of `names` on the PATH. */
function findOnPath(names) {
  for (const dir of (process.env.PATH ?? '').split(delimiter)) {
    for (const name of names) {
      const candidate = join(dir, name);
      if (dir && isExecutable(candidate)) return { path: candidate, source: 'PATH' };
    }
  }
  return undefined;
}

/** $CHROMIUM_PATH when set (an error if nothing runs there), else undefined. */
function fromEnvironment() {
  const fromEnv = process.env.CHROMIUM_PATH;
  if (!fromEnv) return undefined;
  if (isExecutable(fromEnv)) return { path: fromEnv, source: 'CHROMIUM_PATH' };
  throw new Error(`CHROMIUM_PATH is set to "${fromEnv}", but no executable is there.`);
}

/**
 * The full Chromium (or Chrome) the benchmarks and Lighthouse use: `{ path, source }`, or undefined
 * if none is found.
 * @returns {{ path: string, source: string } | undefined}
 */
export function findChromium() {
  const found = fromEnvironment() ?? findOnPath(NAMES);
  if (found) return found;
  const managed = playwrightManaged();
  return managed ? { path: managed, source: 'Playwright' } : undefined;
}

/**
 * The browser of the end-to-end tests: Chromium's headless shell where there is one (Playwright's own
 * default for headless runs), else the full Chromium. Same engine and the same software WebGL, but
 * the full browser composites every frame through its desktop compositor and reads it back from
 * SwiftShader, and the shell does not. Measured on the whole suite, back to back on 2 cores: 6 min 22 s
 * with /usr/bin/chromium, 3 min 37 s with /usr/bin/chromium-headless-shell, all 196 tests passing.
 * @returns {{ path: string, source: string, headlessShell: boolean } | undefined}
 */
export function findTestBrowser() {
  const env = fromEnvironment();
  if (env) return { ...env, headlessShell: HEADLESS_SHELL_NAMES.some((n) => env.path.endsWith(n)) };
  const shell = findOnPath(HEADLESS_SHELL_NAMES);
  if (shell) return { ...shell, headlessShell: true };
  const full = findChromium();
  return full ? { ...full, headlessShell: false } : undefined;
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
 * The end-to-end tests' flags: CHROMIUM_ARGS, with the page rasterized and composited by Skia on the
 * CPU instead of through SwiftShader's GL (WebGL still draws through SwiftShader; its frames are read
 * back for the compositor). Measured on 2 cores:
 * - `--disable-gpu-rasterization`, on the demo contract and accessibility specs: the GPU process's CPU
 *   time fell from 103 s to 73 s and the specs' wall time from 2 min 21 s to 2 min 03 s; in the
 *   headless shell, 81 s with the flag and 109 s without.
 * - `--disable-gpu-compositing` as well, on the whole suite (198 tests), alternating two runs each:
 *   the GPU process's CPU time fell from 169–173 s to 89–100 s, all processes' from 384–391 s to
 *   297–331 s, and the wall time from 3 min 45 s–3 min 50 s to 3 min 12 s–3 min 30 s.
 * Benchmarks and Lighthouse keep CHROMIUM_ARGS, the browser a student with a software GPU would have,
 * and one e2e test (webgl.spec.ts) checks the site in that browser too.
 */
export const E2E_CHROMIUM_ARGS = [...CHROMIUM_ARGS, '--disable-gpu-rasterization', '--disable-gpu-compositing'];

/**
 * What Chromium logs in the page under E2E_CHROMIUM_ARGS when it reads a WebGL frame back for the
 * software compositor (Chromium's doing, not the site's, which never reads pixels).
 */
export const SOFTWARE_COMPOSITOR_MESSAGE = /GL Driver Message \(OpenGL, Performance, .*\): GPU stall due to ReadPixels/;

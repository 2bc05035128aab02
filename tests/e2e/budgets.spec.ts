/**
 * Bundle budgets: what a student's browser actually downloads, gzipped, per page kind.
 * Measured from the network responses of the built site, so lazy loading is what is checked.
 */
import { gzipSync } from 'node:zlib';
import type { Page } from '@playwright/test';
import { demoFolderNames } from '../../build/demo-folders';

const DEMO_NAMES = demoFolderNames();
import { test, expect, openRoute } from './fixtures';
import { SERVICE_WORKERS } from './site-url';
import { demoMetaOf } from './site-routes';
import { COMPILE_HINT } from '../../build/compile-hints';

const KB = 1024;
const BUDGET = { textSlideJs: 50 * KB, demoPage: 250 * KB, css: 40 * KB };

interface Loaded {
  js: number;
  css: number;
  fonts: number;
  threeJs: boolean;
  foreign: string[];
  /** Scripts other than the page's entry (and workers) that do not start with V8's compile hint (build/compile-hints.ts). */
  unhinted: string[];
}

async function measure(page: Page, baseURL: string, hash: string, settle: () => Promise<void>): Promise<Loaded> {
  const loaded: Loaded = { js: 0, css: 0, fonts: 0, threeJs: false, foreign: [], unhinted: [] };
  const scripts: { file: string; hinted: boolean }[] = [];
  let entry = '';
  const pending: Promise<void>[] = [];
  const site = new URL(baseURL).origin;
  page.on('response', (response) => {
    const url = new URL(response.url());
    if (url.origin !== site && url.protocol.startsWith('http')) loaded.foreign.push(url.href);
    pending.push(
      response
        .body()
        .then((body) => {
          const gz = gzipSync(body).length;
          if (response.request().resourceType() === 'document') entry = /<script type="module"[^>]*src="\.\/([^"]+)"/.exec(body.toString())?.[1] ?? '';
          if (/\.m?js$/.test(url.pathname)) {
            loaded.js += gz;
            if (!/\.worker-|\/sw\.js$/.test(url.pathname)) scripts.push({ file: url.pathname.slice(1), hinted: body.toString('utf8', 0, COMPILE_HINT.length) === COMPILE_HINT });
            if (body.includes('WebGLRenderer')) loaded.threeJs = true;
          } else if (url.pathname.endsWith('.css')) loaded.css += gz;
          else if (/\.(woff2?|ttf)$/.test(url.pathname)) loaded.fonts += body.length;
        })
        .catch(() => undefined),
    );
  });
  await openRoute(page, hash);
  await settle();
  await page.waitForLoadState('networkidle');
  await Promise.all(pending);
  expect(entry, "the page's entry script, read from its index.html").not.toBe('');
  loaded.unhinted = scripts.filter((s) => !s.hinted && s.file !== entry).map((s) => s.file);
  return loaded;
}

const kb = (n: number) => `${(n / KB).toFixed(1)} KB`;

test('a text slide loads at most 50 KB of JavaScript gzipped, without three.js', async ({ browser, baseURL }) => {
  for (const slide of [40, 47, 60]) {
    // A fresh context per slide: a cold cache, so everything the slide needs is counted.
    const context = await browser.newContext({ serviceWorkers: SERVICE_WORKERS });
    const page = await context.newPage();
    const loaded = await measure(page, baseURL!, `#/slide/${slide}`, async () => {
      await expect(page.getByRole('heading', { level: 1 }).first()).toBeVisible();
    });
    console.log(`budget: slide ${slide}: JS ${kb(loaded.js)} gzipped, CSS ${kb(loaded.css)}, fonts ${kb(loaded.fonts)}`);
    expect(loaded.foreign, 'everything is served by the site itself').toEqual([]);
    expect(loaded.threeJs, 'three.js is not loaded by a text slide').toBe(false);
    expect(loaded.unhinted, 'scripts loaded after the entry that V8 compiles lazily on the main thread').toEqual([]);
    expect(loaded.js).toBeLessThanOrEqual(BUDGET.textSlideJs);
    expect(loaded.css).toBeLessThanOrEqual(BUDGET.css);
    await context.close();
  }
});

test('a page with math asks for its KaTeX fonts before its own code, once each; a slide without math for none', async ({ browser }) => {
  const KATEX_FONT = /\/KaTeX_([\w-]+?)-[\w-]{8}\.(woff2?|ttf)$/;
  for (const { hash, chunk, fonts } of [
    { hash: '#/slide/47', chunk: /\/47-[\w-]{8}\.js$/, fonts: ['Main-Regular', 'Math-Italic'] },
    { hash: '#/exercise/left-45', chunk: /\/exercise-view-[\w-]{8}\.js$/, fonts: ['Main-Regular', 'Math-Italic'] },
    { hash: '#/slide/40', chunk: /\/40-[\w-]{8}\.js$/, fonts: [] },
  ]) {
    const context = await browser.newContext({ serviceWorkers: 'block' });
    const page = await context.newPage();
    const requests: string[] = [];
    page.on('request', (request) => requests.push(new URL(request.url()).pathname));
    await openRoute(page, hash);
    await page.waitForLoadState('networkidle');
    const fontsAsked = requests.map((path) => KATEX_FONT.exec(path)?.[1]).filter((face): face is string => face !== undefined);
    const chunkAt = requests.findIndex((path) => chunk.test(path));
    expect(chunkAt, `${hash}: its chunk was requested`).toBeGreaterThanOrEqual(0);
    for (const face of fonts) {
      expect(fontsAsked.filter((f) => f === face), `${hash}: KaTeX_${face} fetched once (the preload and the stylesheet are one request)`).toHaveLength(1);
      expect(requests.findIndex((path) => KATEX_FONT.exec(path)?.[1] === face), `${hash}: KaTeX_${face} asked for before the page's code`).toBeLessThan(chunkAt);
    }
    if (fonts.length === 0) expect(fontsAsked, `${hash} has no math`).toEqual([]);
    await context.close();
  }
});

for (const name of DEMO_NAMES) {
  test(`the demo page ${name} loads at most 250 KB gzipped in all`, async ({ page, baseURL }) => {
    const loaded = await measure(page, baseURL!, `#/demo/${name}`, async () => {
      await expect(page.locator('canvas, svg').first()).toBeVisible();
    });
    console.log(`budget: demo ${name}: JS ${kb(loaded.js)} + CSS ${kb(loaded.css)} gzipped = ${kb(loaded.js + loaded.css)}`);
    expect(loaded.foreign).toEqual([]);
    expect(loaded.unhinted, 'scripts loaded after the entry that V8 compiles lazily on the main thread').toEqual([]);
    expect(loaded.js + loaded.css).toBeLessThanOrEqual(BUDGET.demoPage);
    expect(loaded.css).toBeLessThanOrEqual(BUDGET.css);
    // An SVG demo (meta draws: 'svg') has no use for three.js: it loads only the 3D demos' chunks.
    expect(loaded.threeJs, `three.js loaded by ${name}`).toBe((await demoMetaOf(name)).draws === 'webgl');
  });
}

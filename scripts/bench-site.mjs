// Site benchmark (`npm run bench:site`): serves the built site locally, drives headless Chromium and
// prints timings. A benchmark, not a test: it prints numbers and exits 0 unless something broke.
//  - first slide: navigation → slide text and math painted
//  - each demo: navigation → first rendered frame; median script time per frame while a control moves;
//    frames rendered during 2 s of idling (render on demand: should be 0)
import { spawn } from 'node:child_process';
import { existsSync, readdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { findChromium, CHROMIUM_ARGS } from './browser.mjs';

const PORT = Number(process.env.BENCH_PORT ?? 4399);
const BASE = `http://127.0.0.1:${PORT}/`;
const RUNS = Number(process.env.BENCH_RUNS ?? 5);

// Injected before any page script: times rAF callbacks and the first WebGL draw, and when the
// slide heading and math appear.
const INSTRUMENT = () => {
  const stats = { rafCount: 0, rafDurations: [], handlerDurations: [], firstDraw: null, h1At: null, mathAt: null, svgAt: null };
  window.__bench = stats;
  // Time spent in the page's own handlers of a control move: from the capture phase at window to the
  // bubble phase at window (the demo's listeners run in between).
  for (const type of ['input', 'keydown', 'pointermove']) {
    let start = 0;
    window.addEventListener(type, () => (start = performance.now()), { capture: true });
    window.addEventListener(type, () => stats.handlerDurations.push(performance.now() - start));
  }
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) =>
    raf((t) => {
      const start = performance.now();
      try {
        cb(t);
      } finally {
        stats.rafCount++;
        stats.rafDurations.push(performance.now() - start);
      }
    });
  for (const proto of [window.WebGLRenderingContext?.prototype, window.WebGL2RenderingContext?.prototype]) {
    if (!proto) continue;
    for (const name of ['drawElements', 'drawArrays']) {
      const original = proto[name];
      proto[name] = function (...args) {
        if (stats.firstDraw === null) stats.firstDraw = performance.now();
        return original.apply(this, args);
      };
    }
  }
  new MutationObserver(() => {
    const now = performance.now();
    if (stats.h1At === null && document.querySelector('main h1')) stats.h1At = now;
    if (stats.mathAt === null && document.querySelector('main .katex')) stats.mathAt = now;
    if (stats.svgAt === null && document.querySelector('main svg, main canvas')) stats.svgAt = now;
  }).observe(document, { childList: true, subtree: true });
};

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? (s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : NaN;
};
const fmt = (ms) => (Number.isFinite(ms) ? `${ms.toFixed(1)} ms` : 'n/a');

async function waitForServer() {
  for (let i = 0; i < 100; i++) {
    try {
      if ((await fetch(BASE)).ok) return;
    } catch {}
    await new Promise((r) => setTimeout(r, 200));
  }
  throw new Error(`the preview server did not start on ${BASE}`);
}

async function main() {
  // Vite's own CLI run by this Node (not through npx, whose child would outlive server.kill()).
  const viteCli = fileURLToPath(new URL('../node_modules/vite/bin/vite.js', import.meta.url));
  const server = spawn(process.execPath, [viteCli, 'preview', '--port', String(PORT), '--strictPort', '--host', '127.0.0.1', '--bypass-lock'], { stdio: 'ignore' });
  try {
    await waitForServer();
    const found = findChromium();
    const browser = await chromium.launch({ executablePath: found?.path, args: CHROMIUM_ARGS });
    const newPage = async () => {
      const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, serviceWorkers: 'block' });
      await context.addInitScript(INSTRUMENT);
      return { context, page: await context.newPage() };
    };

    // First slide: text (slide 40) and a slide with math (slide 47).
    console.log(`\nFirst slide painted (median of ${RUNS} cold loads)`);
    for (const slide of [40, 47]) {
      const text = [];
      const math = [];
      const fcp = [];
      for (let r = 0; r < RUNS; r++) {
        const { context, page } = await newPage();
        await page.goto(`${BASE}#/slide/${slide}`);
        await page.waitForSelector('main h1');
        if (slide === 47) await page.waitForSelector('main .katex', { timeout: 10000 }).catch(() => console.log('  (no math found on slide 47)'));
        await page.waitForTimeout(100);
        const s = await page.evaluate(() => ({ ...window.__bench, fcp: performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? null }));
        text.push(s.h1At);
        if (s.mathAt !== null) math.push(s.mathAt);
        if (s.fcp !== null) fcp.push(s.fcp);
        await context.close();
      }
      console.log(`  slide ${slide}: heading in DOM ${fmt(median(text))}, math ${fmt(median(math))}, first contentful paint ${fmt(median(fcp))}   (goal < 500 ms)`);
    }

    // The demo names: the folders of src/demos that hold a meta.ts (plain Node cannot import the TypeScript module).
    const demosDir = new URL('../src/demos/', import.meta.url);
    const DEMO_NAMES = readdirSync(demosDir, { withFileTypes: true })
      .filter((entry) => entry.isDirectory() && existsSync(new URL(`${entry.name}/meta.ts`, demosDir)))
      .map((entry) => entry.name)
      .sort((x, y) => x.localeCompare(y));
    console.log('\nDemos');
    console.log('  demo             first frame   script/frame (median, control moving)   frames in 2 s idle');
    for (const name of DEMO_NAMES) {
      const { context, page } = await newPage();
      await page.goto(`${BASE}#/demo/${name}`);
      await page.waitForSelector('main canvas, main svg', { timeout: 15000 }).catch(() => undefined);
      await page.waitForTimeout(1000);
      const first = await page.evaluate(() => window.__bench.firstDraw ?? window.__bench.svgAt);
      // Move a control: the first slider on the page by keyboard, else drag across the 3D view.
      await page.evaluate(() => {
        window.__bench.rafDurations = [];
        window.__bench.handlerDurations = [];
      });
      const slider = page.locator('main input[type=range]').first();
      const canvas = page.locator('main canvas').first();
      if (await slider.count()) {
        await slider.focus();
        for (let i = 0; i < 40; i++) {
          await page.keyboard.press(i % 20 < 10 ? 'ArrowRight' : 'ArrowLeft');
          await page.waitForTimeout(16);
        }
      } else if (await canvas.count()) {
        const box = await canvas.boundingBox();
        if (box) {
          const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
          await page.mouse.move(cx, cy);
          await page.mouse.down();
          for (let i = 0; i < 40; i++) {
            await page.mouse.move(cx + 60 * Math.sin(i / 6), cy + 40 * Math.cos(i / 6));
            await page.waitForTimeout(16);
          }
          await page.mouse.up();
        }
      }
      await page.waitForTimeout(200);
      const moved = await page.evaluate(() => ({ raf: window.__bench.rafDurations, handlers: window.__bench.handlerDurations }));
      // Script per frame: the handlers of one move plus the frame it asks for (0 when nothing is drawn).
      const perFrame = moved.handlers.length ? median(moved.handlers) + (moved.raf.length ? median(moved.raf) : 0) : NaN;
      await page.mouse.move(0, 0);
      await page.waitForTimeout(500);
      const before = await page.evaluate(() => window.__bench.rafCount);
      await page.waitForTimeout(2000);
      const idle = (await page.evaluate(() => window.__bench.rafCount)) - before;
      console.log(`  ${name.padEnd(16)} ${fmt(first).padStart(11)}   ${fmt(perFrame).padStart(10)}                              ${String(idle).padStart(3)}`);
      await context.close();
    }
    console.log('\nGoals: first frame < 1000 ms, script per frame < 4 ms, 0 frames while idle.');
    await browser.close();
  } finally {
    server.kill();
  }
}

main().catch((error) => {
  console.error(error);
  process.exit(1);
});

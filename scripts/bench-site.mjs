// Site benchmark (`npm run bench:site`): serves the built site locally, drives headless Chromium and
// prints timings. A benchmark, not a test: it prints numbers and exits 0 unless something broke.
//  - first slide: navigation → slide text and math painted
//  - each demo: navigation → first rendered frame; median script time per frame while a control moves;
//    frames rendered during 2 s of idling (render on demand: should be 0)
//  - first picture: navigation → the 3D figure's first frame (its "drawing…" note ends) per demo page and
//    slide 58, median of BENCH_RUNS cold loads at 1280×800 and at a 390×844 phone
//  - blocking time on load per route (text slide, exercise, every demo): the long tasks (> 50 ms)
//    after the first contentful paint, as Lighthouse's total blocking time counts them, unthrottled
//  - Lighthouse 12 on the same routes and slide 58: desktop with the service worker, and mobile both with
//    it (a real first visit) and with sw.js refused: scores, TBT, LCP, FCP, bytes transferred
// Environment: BENCH_PORT (4399), BENCH_DIST (the build to serve, dist/), BENCH_RUNS (cold loads per
// timing, 5), BENCH_ROUTES (a regular expression: only the routes it matches), BENCH_LIGHTHOUSE=0
// (skip Lighthouse), BENCH_LH_RUNS (Lighthouse runs per route and preset, 1; the median is shown),
// BENCH_NO_WEBGL=1 (also Lighthouse with WebGL turned off, to see what drawing through SwiftShader
// costs), BENCH_JSON (write every number there as JSON).
import { spawn } from 'node:child_process';
import { existsSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { findChromium, CHROMIUM_ARGS } from './browser.mjs';
import { formatLighthouse, lighthouseRoutes } from './lighthouse-routes.mjs';
import { cpuLoopMs, describeMachineSpeed, readCpuTimes } from './machine-speed.mjs';

const PORT = Number(process.env.BENCH_PORT ?? 4399);
const BASE = `http://127.0.0.1:${PORT}/`;
const RUNS = Number(process.env.BENCH_RUNS ?? 5);
// BENCH_DIST: another build to measure (default dist/), e.g. a copy of an older build for before/after.
const DIST = process.env.BENCH_DIST ?? 'dist';
const ROUTE_FILTER = new RegExp(process.env.BENCH_ROUTES ?? '.');
/** Every number printed, for BENCH_JSON. */
const report = {};

// Injected before any page script: times rAF callbacks and the first WebGL draw, and when the
// slide heading and math appear.
const INSTRUMENT = () => {
  const stats = { rafCount: 0, rafDurations: [], handlerDurations: [], firstDraw: null, h1At: null, mathAt: null, svgAt: null, pictureAt: null, longTasks: [] };
  window.__bench = stats;
  // Long tasks (> 50 ms on the main thread) from the very start: the observer exists before any page script.
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) stats.longTasks.push({ start: e.startTime, duration: e.duration });
    }).observe({ type: 'longtask', buffered: true });
  } catch {}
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
    // The first picture: a 3D figure's first frame ends its "drawing…" note (src/scene/drawing-note.ts).
    if (stats.pictureAt === null && document.querySelector('main .demo-figure[data-picture="drawn"]')) stats.pictureAt = now;
  }).observe(document, { childList: true, subtree: true, attributes: true, attributeFilter: ['data-picture'] });
};

/** The two sizes pages are measured at: a laptop, and a phone (390 px wide at 3 device pixels per CSS pixel, touch). */
const DESKTOP = { viewport: { width: 1280, height: 800 } };
const PHONE = { viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, isMobile: true, hasTouch: true };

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
  throw new Error(`the static server did not start on ${BASE}`);
}

async function main() {
  // The numbers below scale with how fast the machine is right now: say so next to them.
  const machineBefore = { loopMsBefore: cpuLoopMs(), before: readCpuTimes() };
  // The strict static server the e2e tests use (a missing file is a 404, as on a real host; `vite
  // preview` answers index.html for it, and Lighthouse then marked robots.txt invalid: SEO 91 vs 100).
  const staticServer = fileURLToPath(new URL('./static-server.mjs', import.meta.url));
  const server = spawn(process.execPath, [staticServer, '--dir', DIST, '--port', String(PORT), '--host', '127.0.0.1'], { stdio: 'ignore' });
  try {
    await waitForServer();
    const found = findChromium();
    const browser = await chromium.launch({ executablePath: found?.path, args: CHROMIUM_ARGS });
    const newPage = async (size = DESKTOP) => {
      const context = await browser.newContext({ ...size, serviceWorkers: 'block' });
      await context.addInitScript(INSTRUMENT);
      return { context, page: await context.newPage() };
    };

    // First slide: text (slide 40) and a slide with math (slide 47).
    console.log(`\nFirst slide painted (median of ${RUNS} cold loads)`);
    report.firstSlide = [];
    for (const slide of [40, 47].filter((n) => ROUTE_FILTER.test(`#/slide/${n}`))) {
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
      report.firstSlide.push({ slide, headingMs: median(text), mathMs: median(math), fcpMs: median(fcp) });
      console.log(`  slide ${slide}: heading in DOM ${fmt(median(text))}, math ${fmt(median(math))}, first contentful paint ${fmt(median(fcp))}   (goal < 500 ms)`);
    }

    const DEMO_NAMES = demoNames();
    const shownDemos = DEMO_NAMES.filter((n) => ROUTE_FILTER.test(`#/demo/${n}`));
    report.demos = [];
    console.log('\nDemos (script per move = the handlers of one move + the frame it asks for, median)');
    console.log('  demo             first frame   per slider step   per drag move   frames in 2 s idle');
    for (const name of shownDemos) {
      const { context, page } = await newPage();
      await page.goto(`${BASE}#/demo/${name}`);
      await page.waitForSelector('main canvas, main svg', { timeout: 15000 }).catch(() => undefined);
      await page.waitForTimeout(1000);
      const first = await page.evaluate(() => window.__bench.firstDraw ?? window.__bench.svgAt);
      const slider = await scriptPerMove(page, () => stepFirstSlider(page));
      const drag = await scriptPerMove(page, () => dragAcrossView(page));
      await page.mouse.move(0, 0);
      await page.waitForTimeout(500);
      const before = await page.evaluate(() => window.__bench.rafCount);
      await page.waitForTimeout(2000);
      const idle = (await page.evaluate(() => window.__bench.rafCount)) - before;
      report.demos.push({ name, firstFrameMs: first, sliderStepMs: slider, dragMoveMs: drag, idleFrames: idle });
      console.log(`  ${name.padEnd(16)} ${fmt(first).padStart(11)}   ${fmt(slider).padStart(15)}   ${fmt(drag).padStart(13)}   ${String(idle).padStart(18)}`);
      await context.close();
    }
    console.log('\nGoals: first frame < 1000 ms, script per move < 4 ms, 0 frames while idle.');

    // First picture: navigation → the first frame of the 3D figure (its "drawing…" note ends), or the
    // SVG drawn, per demo page and for the slide that opens with a demo (58), at a laptop's and a phone's size.
    const pictureRoutes = [...shownDemos.map((n) => `#/demo/${n}`), '#/slide/58'].filter((r) => ROUTE_FILTER.test(r));
    report.firstPicture = [];
    console.log(`\nFirst picture (navigation → first frame drawn; median of ${RUNS} cold loads)`);
    console.log('  route                      1280×800     390×844 (phone, 3× pixels)');
    for (const route of pictureRoutes) {
      const row = { route };
      for (const [key, size] of [['desktopMs', DESKTOP], ['phoneMs', PHONE]]) {
        const samples = [];
        for (let r = 0; r < RUNS; r++) {
          const { context, page } = await newPage(size);
          await page.goto(`${BASE}${route}`);
          await page
            .waitForFunction(() => window.__bench.pictureAt !== null || (window.__bench.svgAt !== null && !document.querySelector('main .demo-figure[data-picture="drawing"]') && document.querySelector('main section.demo')), null, { timeout: 30000 })
            .catch(() => undefined);
          const s = await page.evaluate(() => window.__bench);
          samples.push(s.pictureAt ?? s.svgAt ?? NaN);
          await context.close();
        }
        row[key] = median(samples.filter(Number.isFinite));
      }
      report.firstPicture.push(row);
      console.log(`  ${route.padEnd(24)} ${fmt(row.desktopMs).padStart(11)} ${fmt(row.phoneMs).padStart(11)}`);
    }

    // Blocking time on load, per route, unthrottled (Lighthouse below adds its presets' throttling).
    const routes = ['#/slide/47', '#/slide/58', '#/exercise/left-45', ...DEMO_NAMES.map((n) => `#/demo/${n}`)].filter((r) => ROUTE_FILTER.test(r));
    report.blocking = [];
    console.log(`\nBlocking time on load (long tasks after first contentful paint, no throttling; median of ${RUNS} cold loads)`);
    console.log('  route                    TBT        longest task   long tasks');
    for (const route of routes) {
      const samples = [];
      for (let r = 0; r < RUNS; r++) {
        const { context, page } = await newPage();
        samples.push(await blockingOnLoad(page, `${BASE}${route}`));
        await context.close();
      }
      const row = { route, tbtMs: median(samples.map((x) => x.tbt)), longestMs: median(samples.map((x) => x.longest)), count: median(samples.map((x) => x.count)) };
      report.blocking.push(row);
      console.log(`  ${route.padEnd(24)} ${fmt(row.tbtMs).padStart(9)}   ${fmt(row.longestMs).padStart(12)}   ${String(row.count).padStart(10)}`);
    }
    console.log('\nGoal: total blocking time < 200 ms on every demo page.');
    await browser.close();

    if (process.env.BENCH_LIGHTHOUSE !== '0') {
      const runs = Number(process.env.BENCH_LH_RUNS ?? 1);
      console.log(`\nLighthouse 12 (headless Chromium, WebGL through SwiftShader; median of ${runs} run${runs === 1 ? '' : 's'})`);
      // Desktop with the worker as a student's browser runs it; mobile both with it and with sw.js refused,
      // so that what the worker's own work costs a first visit on a phone is seen beside the page's.
      const desktop = await lighthouseRoutes({ executablePath: found?.path, base: BASE, routes, runs, presets: ['desktop'], workers: ['active'] });
      const mobile = await lighthouseRoutes({ executablePath: found?.path, base: BASE, routes, runs, presets: ['mobile'], workers: ['active', 'blocked'] });
      report.lighthouse = [...desktop, ...mobile];
      console.log(formatLighthouse(report.lighthouse));
      console.log('\nGoals: performance ≥ 95 (desktop) and ≥ 90 (mobile, worker active) on every route; a text slide\'s first visit ≤ 300 KB.');
      if (process.env.BENCH_NO_WEBGL === '1') {
        const demoRoutes = routes.filter((r) => r.startsWith('#/demo/'));
        console.log('\nThe same demo pages with WebGL turned off (--disable-3d-apis): what drawing through SwiftShader costs');
        report.lighthouseNoWebgl = await lighthouseRoutes({ executablePath: found?.path, base: BASE, routes: demoRoutes, runs, extraArgs: ['--disable-3d-apis'] });
        console.log(formatLighthouse(report.lighthouseNoWebgl));
      }
    }
    report.machine = describeMachineSpeed({ ...machineBefore, loopMsAfter: cpuLoopMs(), after: readCpuTimes() });
    console.log(`\n${report.machine}`);
    if (process.env.BENCH_JSON) writeFileSync(process.env.BENCH_JSON, JSON.stringify(report, null, 2));
  } finally {
    server.kill();
  }
}

/** The demo names: the folders of src/demos that hold a meta.ts (plain Node cannot import the TypeScript module). */
function demoNames() {
  const demosDir = new URL('../src/demos/', import.meta.url);
  return readdirSync(demosDir, { withFileTypes: true })
    .filter((entry) => entry.isDirectory() && existsSync(new URL(`${entry.name}/meta.ts`, demosDir)))
    .map((entry) => entry.name)
    .sort((x, y) => x.localeCompare(y));
}

/** Median script time per move while `move()` moves a control: handlers plus the frame asked for; NaN if nothing moved. */
async function scriptPerMove(page, move) {
  await page.evaluate(() => {
    window.__bench.rafDurations = [];
    window.__bench.handlerDurations = [];
  });
  if (!(await move())) return NaN;
  await page.waitForTimeout(200);
  const moved = await page.evaluate(() => ({ raf: window.__bench.rafDurations, handlers: window.__bench.handlerDurations }));
  return moved.handlers.length ? median(moved.handlers) + (moved.raf.length ? median(moved.raf) : 0) : NaN;
}

/** Steps the page's first slider 40 times by keyboard; false if there is none. */
async function stepFirstSlider(page) {
  const slider = page.locator('main input[type=range]').first();
  if (!(await slider.count())) return false;
  await slider.focus();
  for (let i = 0; i < 40; i++) {
    await page.keyboard.press(i % 20 < 10 ? 'ArrowRight' : 'ArrowLeft');
    await page.waitForTimeout(16);
  }
  return true;
}

/** Drags 40 moves in a loop across the middle of the first 3D view; false if there is none. */
async function dragAcrossView(page) {
  const canvas = page.locator('main canvas').first();
  const box = (await canvas.count()) ? await canvas.boundingBox() : null;
  if (!box) return false;
  const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  for (let i = 0; i < 40; i++) {
    await page.mouse.move(cx + 60 * Math.sin(i / 6), cy + 40 * Math.cos(i / 6));
    await page.waitForTimeout(16);
  }
  await page.mouse.up();
  return true;
}

/**
 * Loads `url` and waits until the main thread has had no long task for 2 s (at most 10 s); returns the
 * blocking time (the part of each long task over 50 ms, counted from the first contentful paint, as
 * Lighthouse's TBT), the longest task and how many there were.
 */
async function blockingOnLoad(page, url) {
  await page.goto(url);
  await page.waitForSelector('main h1');
  const startedAt = Date.now();
  let lastCount = -1, quietSince = Date.now();
  while (Date.now() - startedAt < 10_000 && Date.now() - quietSince < 2000) {
    await page.waitForTimeout(250);
    const count = await page.evaluate(() => window.__bench.longTasks.length);
    if (count !== lastCount) {
      lastCount = count;
      quietSince = Date.now();
    }
  }
  const { tasks, fcp } = await page.evaluate(() => ({ tasks: window.__bench.longTasks, fcp: performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? 0 }));
  const counted = tasks.filter((t) => t.start + t.duration > fcp);
  const tbt = counted.reduce((sum, t) => sum + Math.max(0, t.start + t.duration - Math.max(t.start, fcp) - 50), 0);
  return { tbt, longest: tasks.reduce((m, t) => Math.max(m, t.duration), 0), count: tasks.length };
}

main().catch((error) => {
  console.error(error);
  process.exit(1);
});

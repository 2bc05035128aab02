// Lighthouse 12 on a few routes of the served site, with the desktop and the mobile presets, for
// `npm run bench:site`. It starts its own headless Chromium (the one the e2e tests use, with the same
// SwiftShader WebGL flags) with a DevTools port, and lets Lighthouse open one fresh tab per run
// (Lighthouse resets the cache, storage and service workers before each run).
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import lighthouse from 'lighthouse';
import desktopConfig from 'lighthouse/core/config/desktop-config.js';
import { CHROMIUM_ARGS } from './browser.mjs';
import { unattributedBlockingMs } from './lighthouse-blocking.mjs';

/** The presets, as `lighthouse --preset=desktop` and the default (mobile: Moto G Power, slow 4G, 4× CPU). */
export const PRESETS = { desktop: desktopConfig, mobile: undefined };

const CATEGORIES = ['performance', 'accessibility', 'best-practices', 'seo'];

/** Starts Chromium with a DevTools port chosen by the system; resolves once it listens. */
async function launchChromium(executablePath, extraArgs) {
  const profile = mkdtempSync(join(tmpdir(), 'bench-lighthouse-'));
  const child = spawn(executablePath, ['--headless=new', '--remote-debugging-port=0', `--user-data-dir=${profile}`, ...CHROMIUM_ARGS, ...extraArgs, 'about:blank'], {
    stdio: ['ignore', 'ignore', 'pipe'],
  });
  const port = await new Promise((resolve, reject) => {
    let text = '';
    const timer = setTimeout(() => reject(new Error(`Chromium printed no DevTools port in 20 s:\n${text}`)), 20_000);
    child.stderr.on('data', (chunk) => {
      text += chunk;
      const match = /DevTools listening on ws:\/\/[^:]+:(\d+)\//.exec(text);
      if (match) {
        clearTimeout(timer);
        resolve(Number(match[1]));
      }
    });
    child.on('exit', (code) => reject(new Error(`Chromium exited (${code}) before listening:\n${text}`)));
  });
  return {
    port,
    async close() {
      const exited = new Promise((resolve) => child.once('exit', resolve));
      child.kill();
      await Promise.race([exited, new Promise((resolve) => setTimeout(resolve, 5000))]);
      rmSync(profile, { recursive: true, force: true });
    },
  };
}

const median = (xs) => {
  const s = xs.filter(Number.isFinite).sort((a, b) => a - b);
  return s.length ? (s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : NaN;
};

/**
 * One row from a route's runs: the median of each number, the first run's LCP element, and the range
 * (lowest, highest) of the performance score and of Lighthouse's benchmark index. On a shared 2-core
 * host one route's mobile score moved 72–98 over nine runs in one browser, with the benchmark index at
 * 1,008–1,604: a median is read with its range.
 */
export function summarizeRuns(samples) {
  const row = {};
  for (const key of Object.keys(samples[0])) row[key] = key === 'lcpElement' ? samples[0][key] : median(samples.map((s) => s[key]));
  const range = (key) => {
    const values = samples.map((s) => s[key]).filter(Number.isFinite);
    return values.length ? [Math.min(...values), Math.max(...values)] : [NaN, NaN];
  };
  row.performanceRange = range('performance');
  row.benchmarkRange = range('benchmarkIndex');
  return row;
}

/** How each run treats the site's service worker: `active` (a real first visit registers it) or `blocked` (sw.js is refused). */
export const WORKER_MODES = ['active', 'blocked'];

/**
 * Runs Lighthouse `runs` times per route, preset and worker mode; returns one row per (route, preset,
 * worker) with the median of each number: scores 0–100, TBT/LCP/FCP in ms, CLS, the main thread's
 * script time, the bytes transferred (KB) and Lighthouse's benchmark index of the host's CPU. `workers: ['blocked']` refuses `sw.js` (Lighthouse's
 * blockedUrlPatterns), which shows what the worker's own work costs a first visit.
 * `extraArgs` go to Chromium (e.g. `--disable-3d-apis` to see what WebGL costs).
 */
export async function lighthouseRoutes({ executablePath, base, routes, presets = Object.keys(PRESETS), runs = 1, extraArgs = [], workers = ['active'] }) {
  const browser = await launchChromium(executablePath, extraArgs);
  const rows = [];
  try {
    for (const route of routes) {
      for (const preset of presets) {
        for (const worker of workers) {
          const samples = [];
          for (let r = 0; r < runs; r++) {
            const flags = { port: browser.port, hostname: '127.0.0.1', output: 'json', logLevel: 'error', onlyCategories: CATEGORIES, ...(worker === 'blocked' ? { blockedUrlPatterns: ['*sw.js'] } : {}) };
            const result = await lighthouse(`${base}${route}`, flags, PRESETS[preset]);
            const lhr = result?.lhr;
            if (!lhr) throw new Error(`Lighthouse returned nothing for ${route}`);
            if (lhr.runtimeError) throw new Error(`Lighthouse on ${route}: ${lhr.runtimeError.code} ${lhr.runtimeError.message}`);
            const audit = (id) => lhr.audits[id]?.numericValue ?? NaN;
            samples.push({
              ...Object.fromEntries(CATEGORIES.map((c) => [c, Math.round((lhr.categories[c]?.score ?? NaN) * 100)])),
              tbt: audit('total-blocking-time'),
              // Of it, what no script of the page ran in (lighthouse-blocking.mjs: mostly the browser waiting for its GPU process).
              tbtUnattributed: unattributedBlockingMs(lhr.audits['long-tasks']?.details?.items, audit('first-contentful-paint')),
              lcp: audit('largest-contentful-paint'),
              fcp: audit('first-contentful-paint'),
              cls: audit('cumulative-layout-shift'),
              script: audit('bootup-time'),
              kb: audit('total-byte-weight') / 1024,
              // Lighthouse's own yardstick of the host's CPU (it warns under 1000: its 4× slowdown then
              // simulates a slower phone than the preset's): a score is read together with it.
              benchmarkIndex: lhr.environment?.benchmarkIndex ?? NaN,
              lcpElement: lhr.audits['largest-contentful-paint-element']?.details?.items?.[0]?.items?.[0]?.node?.snippet ?? '',
            });
          }
          rows.push({ route, preset, worker, runs, ...summarizeRuns(samples) });
        }
      }
    }
  } finally {
    await browser.close();
  }
  return rows;
}

/** The rows as an aligned table for the terminal. */
export function formatLighthouse(rows) {
  const ms = (v) => (Number.isFinite(v) ? `${Math.round(v)} ms` : 'n/a');
  const spread = ([low, high] = [NaN, NaN]) => (Number.isFinite(low) && low !== high ? `${Math.round(low)}–${Math.round(high)}` : '');
  const lines = ['  route                    preset   worker    perf  (runs)  a11y  best  seo     TBT  (no script)       LCP       FCP     CLS    script   transfer  bench  (runs)'];
  for (const r of rows) {
    lines.push(
      `  ${r.route.padEnd(24)} ${r.preset.padEnd(8)} ${(r.worker ?? 'active').padEnd(8)} ${String(r.performance).padStart(5)} ${spread(r.performanceRange).padStart(7)} ${String(r.accessibility).padStart(5)} ${String(r['best-practices']).padStart(5)} ${String(r.seo).padStart(4)} ${ms(r.tbt).padStart(9)} ${ms(r.tbtUnattributed).padStart(12)} ${ms(r.lcp).padStart(9)} ${ms(r.fcp).padStart(9)} ${r.cls.toFixed(3).padStart(7)} ${ms(r.script).padStart(9)} ${(Number.isFinite(r.kb) ? `${Math.round(r.kb)} KB` : 'n/a').padStart(10)} ${(Number.isFinite(r.benchmarkIndex) ? String(Math.round(r.benchmarkIndex)) : 'n/a').padStart(6)} ${spread(r.benchmarkRange).padStart(11)}`,
    );
  }
  return lines.join('\n');
}

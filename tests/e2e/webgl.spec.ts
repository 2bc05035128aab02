/**
 * The WebGL rules of the demo stage (DESIGN.md "Three.js stage rules"): a canvas really
 * draws; visiting every slide with a demo or an exercise forward and back twice never exceeds
 * Chromium's context budget; without WebGL the demo says so in words and its numbers keep working; a lost context shows
 * a message and the demo recovers when it is restored; in a browser that composites through the GPU
 * (not the tests' CPU compositor, see scripts/browser.mjs) a demo draws and nothing is logged.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium, type Page } from '@playwright/test';
import { test, expect, openRoute } from './fixtures';
import { SERVICE_WORKERS, SERVICE_WORKER_BLOCKED } from './site-url';
import { demoStats, pixelStats, waitForVisibleDemos } from './demo-pixels';
import { discoverExercises } from '../../build/exercises/discover';
import { demoFolderNames, slidesWithDemo } from '../../build/demo-folders';

const DEMO_NAMES = demoFolderNames();
// @ts-expect-error plain ES module without types, shared with playwright.config.ts
import { findTestBrowser, CHROMIUM_ARGS, E2E_CHROMIUM_ARGS } from '../../scripts/browser.mjs';

const SLIDES_DIR = join(dirname(fileURLToPath(import.meta.url)), '../../src/lecture/slides');
const SLIDES = readdirSync(SLIDES_DIR)
  .filter((f) => /^\d+\.md$/.test(f))
  .map((f) => Number(f.slice(0, -3)))
  .sort((a, b) => a - b);
const SLIDES_WITH_DEMOS = SLIDES.filter((n) => readFileSync(join(SLIDES_DIR, `${n}.md`), 'utf8').includes('<rotation-demo'));
// Where a WebGL context can be made: a demo or an exercise (with a 3D figure or preview) in the
// slide's text, or an exercise file that names the slide.
const SLIDES_WITH_EXERCISES = new Set(discoverExercises().map((e) => e.parsed?.exercise.slide));
const SLIDES_WITH_3D = SLIDES.filter(
  (n) => SLIDES_WITH_DEMOS.includes(n) || SLIDES_WITH_EXERCISES.has(n) || readFileSync(join(SLIDES_DIR, `${n}.md`), 'utf8').includes('<rotation-exercise'),
);

/** Loses (or restores) the first demo canvas's WebGL context through WEBGL_lose_context, as a GPU reset would. */
async function setContextLost(page: Page, lost: boolean): Promise<void> {
  await page.evaluate((lose) => {
    const w = window as unknown as { __lose?: WEBGL_lose_context };
    if (lose) {
      const canvas = document.querySelector('.demo-figure canvas') as HTMLCanvasElement;
      w.__lose = canvas.getContext('webgl2')!.getExtension('WEBGL_lose_context')!;
      w.__lose.loseContext();
    } else w.__lose!.restoreContext();
  }, lost);
}

const NO_WEBGL = /needs WebGL, which this browser has turned off or does not support/;
const LOST = /The 3D view was interrupted/;

test('smoke: a WebGL canvas draws pixels that are not all one colour', async ({ page }) => {
  await openRoute(page, '#/demo/gimbal-lock');
  const figure = page.locator('.demo-figure');
  await expect(figure).toHaveAttribute('data-context', 'ok');
  await expect(figure).toHaveAttribute('data-frames', /^[1-9]/);
  const stats = await pixelStats(page, figure.locator('canvas'));
  expect(stats.distinct).toBeGreaterThan(100);
  expect(stats.dominant).toBeLessThan(0.95);
  expect(stats.black).toBeLessThan(0.05);
  // The page connected to the GPU from a worker while the demo's code loaded (src/scene/gpu-warmup.ts).
  const loaded = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name));
  expect(loaded.filter((url) => /gpu-warmup\.worker-[^/]*\.js$/.test(url)), 'the GPU warm-up worker').toHaveLength(1);
});

test('context budget: visiting every slide with a demo or an exercise forward and back never exceeds the WebGL context limit', async ({ page, consoleWatch }) => {
  test.setTimeout(300_000);
  expect(SLIDES_WITH_DEMOS.length, 'slides that embed demos').toBeGreaterThan(0);
  await openRoute(page, `#/slide/${SLIDES[0]}`);
  let most = 0;
  // Slides without demos or exercises make no context; leaving a slide for any other disposes its
  // demos, so going straight from one such slide to the next is the walk that matters.
  // One round trip is enough to catch a leak: it creates more stages than Chromium's 16 live
  // contexts (checked below), so contexts that were never freed would hit the limit on the way.
  const walk = [...SLIDES_WITH_3D, ...[...SLIDES_WITH_3D].reverse()];
  for (const n of walk) {
    await page.evaluate((hash) => (location.hash = hash), `#/slide/${n}`);
    await expect(page.locator('main#main .loading')).toHaveCount(0);
    await expect(page.locator(`article[data-slide="${n}"]`)).toBeVisible();
    if (SLIDES_WITH_DEMOS.includes(n)) await waitForVisibleDemos(page);
    const stats = await demoStats(page);
    most = Math.max(most, stats.liveContexts);
    expect(stats.liveContexts, `live WebGL contexts on slide ${n}`).toBeLessThanOrEqual(4);
  }
  // A slide with nothing 3D on it holds no context.
  const plain = SLIDES.find((n) => !SLIDES_WITH_3D.includes(n))!;
  await page.evaluate((hash) => (location.hash = hash), `#/slide/${plain}`);
  await expect(page.locator(`article[data-slide="${plain}"]`)).toBeVisible();
  await expect.poll(async () => (await demoStats(page)).liveContexts, 'live contexts on a slide without demos').toBe(0);
  const stats = await demoStats(page);
  expect(consoleWatch.messages.filter((m) => /Too many active WebGL contexts/.test(m))).toEqual([]);
  expect(stats.disposed, 'every stage but the ones on the last slide was disposed').toBeGreaterThanOrEqual(stats.created - stats.liveContexts);
  if (stats.lastDisposedMemory) expect(stats.lastDisposedMemory).toEqual({ geometries: 0, textures: 0 });
  expect(stats.created, 'the walk creates more stages than the browser could hold at once').toBeGreaterThan(16);
  const measured = `${stats.created} stages created, at most ${most} live at once, over ${walk.length} slide visits`;
  test.info().annotations.push({ type: 'measured', description: measured });
  console.log(`context budget: ${measured}`);
});

test('a lost context shows a message, the numbers keep working, and the picture comes back on restore', async ({ page, consoleWatch }) => {
  // Chromium itself may warn about calls on a lost context; the page's own behaviour is what is tested.
  consoleWatch.allow(/CONTEXT_LOST_WEBGL|WebGL: INVALID_OPERATION/);
  await openRoute(page, '#/demo/rotate-point');
  const figure = page.locator('.demo-figure');
  await expect(figure).toHaveAttribute('data-frames', /^[1-9]/);
  await setContextLost(page, true);
  await expect(figure.getByRole('status')).toHaveText(LOST);
  await expect(figure).toHaveAttribute('data-context', 'lost');
  const rotated = page.locator('.demo-readout').filter({ hasText: /^q·p·q̄/ });
  const before = await rotated.innerText();
  const angle = page.getByRole('slider', { name: 'Angle of q' });
  await angle.focus();
  await page.keyboard.press('Home');
  await expect(rotated).not.toHaveText(before);
  const framesLost = Number(await figure.getAttribute('data-frames'));
  await setContextLost(page, false);
  await expect(figure).toHaveAttribute('data-context', 'ok');
  await expect(figure.getByRole('status')).toBeHidden();
  await expect.poll(async () => Number(await figure.getAttribute('data-frames'))).toBeGreaterThan(framesLost);
  const stats = await pixelStats(page, figure.locator('canvas'));
  expect(stats.distinct).toBeGreaterThan(40);
  expect(stats.black).toBeLessThan(0.05);
});

// Every other WebGL demo (rotate-point has the full test above; complex-plane draws SVG).
for (const name of DEMO_NAMES.filter((n) => n !== 'complex-plane' && n !== 'rotate-point')) {
  test(`${name}: a lost context shows the message and the picture comes back on restore`, async ({ page, consoleWatch }) => {
    consoleWatch.allow(/CONTEXT_LOST_WEBGL|WebGL: INVALID_OPERATION/);
    await openRoute(page, `#/demo/${name}`);
    const figure = page.locator('.demo-figure').first();
    await expect(figure).toHaveAttribute('data-frames', /^[1-9]/);
    await setContextLost(page, true);
    await expect(figure.getByRole('status')).toHaveText(LOST);
    const framesLost = Number(await figure.getAttribute('data-frames'));
    await setContextLost(page, false);
    await expect(figure).toHaveAttribute('data-context', 'ok');
    await expect(figure.getByRole('status')).toBeHidden();
    await expect.poll(async () => Number(await figure.getAttribute('data-frames'))).toBeGreaterThan(framesLost);
  });
}

/**
 * Runs `run` on a page of a browser of its own, started with `args`. `problems` collects page errors
 * and console errors and warnings (all but Playwright's note that it blocked the service worker).
 */
async function inBrowserWith(args: readonly string[], baseURL: string, run: (page: Page, problems: string[]) => Promise<void>): Promise<void> {
  const browser = await chromium.launch({ executablePath: (findTestBrowser() as { path: string } | undefined)?.path, args: [...args] });
  try {
    const page = await browser.newPage({ baseURL, serviceWorkers: SERVICE_WORKERS });
    const problems: string[] = [];
    page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
    page.on('console', (m) => {
      if ((m.type() === 'error' || m.type() === 'warning') && !SERVICE_WORKER_BLOCKED.test(m.text())) problems.push(`console ${m.type()}: ${m.text()}`);
    });
    await run(page, problems);
    await page.close();
  } finally {
    await browser.close();
  }
}

// The other tests composite the page on the CPU (E2E_CHROMIUM_ARGS, for speed), so Chromium reads each
// WebGL frame back and says so in the console. A student's browser composites through the GPU.
test('with GPU compositing, as in a student’s browser: a demo page and a slide with demos draw, and nothing is logged', async ({ baseURL }) => {
  await inBrowserWith(CHROMIUM_ARGS as string[], baseURL!, async (page, problems) => {
    await openRoute(page, '#/demo/gimbal-lock');
    const figure = page.locator('.demo-figure');
    await expect(figure).toHaveAttribute('data-frames', /^[1-9]/);
    const stats = await pixelStats(page, figure.locator('canvas'));
    expect(stats.distinct, 'colours in the picture').toBeGreaterThan(100);
    expect(stats.black, 'share of black (an undrawn canvas)').toBeLessThan(0.05);
    const slide = slidesWithDemo('slerp-nlerp')[0]!;
    await page.evaluate((hash) => (location.hash = hash), `#/slide/${slide}`);
    const embedded = page.locator('rotation-demo[name="slerp-nlerp"]').first();
    await embedded.scrollIntoViewIfNeeded();
    await expect(embedded.locator('.demo-figure')).toHaveAttribute('data-frames', /^[1-9]/);
    const onSlide = await pixelStats(page, embedded.locator('.demo-figure canvas').first());
    expect(onSlide.distinct, `slide ${slide}: colours in the picture`).toBeGreaterThan(20);
    expect(problems).toEqual([]);
  });
});

test.describe('with WebGL disabled (a separate browser started with --disable-webgl --disable-3d-apis)', () => {
  const withoutWebGL = (baseURL: string, run: (page: Page, problems: string[]) => Promise<void>): Promise<void> =>
    inBrowserWith([...E2E_CHROMIUM_ARGS, '--disable-webgl', '--disable-3d-apis'], baseURL, run);

  // complex-plane draws SVG: it must simply work without WebGL. Every other demo must say so in words.
  test('every demo page without WebGL: the 3D demos say so, the page and its controls work, nothing throws', async ({ baseURL }) => {
    test.setTimeout(120_000);
    await withoutWebGL(baseURL!, async (page, problems) => {
      for (const name of DEMO_NAMES) {
        await openRoute(page, `#/demo/${name}`);
        await expect(page.getByRole('heading', { level: 1 })).toBeVisible();
        if (name === 'complex-plane') await expect(page.locator('main svg').first()).toBeVisible();
        else await expect(page.locator('.demo-figure').first().getByRole('status')).toHaveText(NO_WEBGL);
        // Operate the first control by keyboard: the demo's state logic still runs.
        const slider = page.locator('main input[type=range]').first();
        if (await slider.count()) {
          const status = await page.locator('main').innerText();
          await slider.focus();
          await page.keyboard.press('End');
          await expect.poll(() => page.locator('main').innerText()).not.toBe(status);
        }
      }
      expect(problems).toEqual([]);
    });
  });

  for (const name of ['rotate-point', 'gimbal-lock'] as const) {
    test(`${name} says so in words, its readouts keep working, and nothing throws`, async ({ baseURL }) => {
      await withoutWebGL(baseURL!, async (page, problems) => {
        await openRoute(page, `#/demo/${name}`);
        const figure = page.locator('.demo-figure');
        await expect(figure.getByRole('status')).toHaveText(NO_WEBGL);
        await expect(figure).toHaveAttribute('data-context', 'none');
        await expect(figure.locator('canvas')).toHaveCount(0);
        const readouts = page.locator('.demo-readouts').first();
        const before = await readouts.innerText();
        const slider = page.getByRole('slider').first();
        await slider.focus();
        await page.keyboard.press('Home');
        await expect(readouts).not.toHaveText(before);
        expect(problems).toEqual([]);
      });
    });
  }

  test('slide 62 shows the message inside the slide and the slide still works', async ({ baseURL }) => {
    await withoutWebGL(baseURL!, async (page, problems) => {
      await openRoute(page, '#/slide/62');
      const element = page.locator('rotation-demo[name="gimbal-lock"]');
      await element.scrollIntoViewIfNeeded();
      await expect(element.getByRole('status').filter({ hasText: NO_WEBGL })).toBeVisible();
      const b = element.getByRole('slider', { name: /^b:/ });
      await b.focus();
      await page.keyboard.press('End');
      await expect(element.locator('.demo-status')).toHaveText(/^Gimbal lock/);
      await expect(page.locator('article[data-slide="62"]')).toBeVisible();
      expect(problems).toEqual([]);
    });
  });
});

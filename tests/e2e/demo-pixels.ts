/**
 * Helpers for demo end-to-end tests: pixel statistics of a screenshot (is the picture drawn, did it
 * change) and the stage's counters (`window.__demoStats`, see src/demos/README.md).
 */
import type { Locator, Page } from '@playwright/test';

/** What a screenshot of a region looks like, in numbers. */
export interface PixelStats {
  /** Distinct colours (5 bits per channel). A flat or black area has 1–2; a 3D scene has hundreds. */
  readonly distinct: number;
  /** Share of the most common colour (0…1). */
  readonly dominant: number;
  /** Share of near-black pixels: a WebGL canvas that never drew is black. */
  readonly black: number;
  /** The PNG, base64, to compare two pictures. */
  readonly png: string;
}

/**
 * Screenshots the lower `fraction` of `locator` (the part below the view captions) and counts its
 * colours, decoding the PNG in the page (no image library needed in Node).
 */
export async function pixelStats(page: Page, locator: Locator, fraction = 0.75): Promise<PixelStats> {
  await locator.scrollIntoViewIfNeeded();
  const box = await locator.boundingBox();
  if (!box) throw new Error('pixelStats: the element is not visible');
  const clip = { x: box.x + 2, y: box.y + box.height * (1 - fraction), width: box.width - 4, height: box.height * fraction - 2 };
  const png = (await page.screenshot({ clip })).toString('base64');
  const counts = await page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const canvas = document.createElement('canvas');
    canvas.width = img.width;
    canvas.height = img.height;
    const ctx = canvas.getContext('2d')!;
    ctx.drawImage(img, 0, 0);
    const data = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
    const histogram = new Map<number, number>();
    let black = 0;
    for (let i = 0; i < data.length; i += 4) {
      const r = data[i]!, g = data[i + 1]!, b = data[i + 2]!;
      if (r < 16 && g < 16 && b < 16) black++;
      const key = ((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3);
      histogram.set(key, (histogram.get(key) ?? 0) + 1);
    }
    const total = data.length / 4;
    return { distinct: histogram.size, dominant: Math.max(...histogram.values()) / total, black: black / total };
  }, png);
  return { ...counts, png };
}

/** The stage counters of the page (all zero before any 3D demo was shown). */
export async function demoStats(page: Page): Promise<{
  frames: number;
  liveContexts: number;
  created: number;
  disposed: number;
  lastDisposedMemory: { geometries: number; textures: number } | null;
}> {
  return page.evaluate(() => {
    const s = (window as unknown as { __demoStats?: Record<string, unknown> }).__demoStats;
    return {
      frames: (s?.frames as number) ?? 0,
      liveContexts: (s?.liveContexts as number) ?? 0,
      created: (s?.created as number) ?? 0,
      disposed: (s?.disposed as number) ?? 0,
      lastDisposedMemory: (s?.lastDisposedMemory as { geometries: number; textures: number } | null) ?? null,
    };
  });
}

/** Waits until every `<rotation-demo>` near the viewport has mounted its demo. */
export async function waitForVisibleDemos(page: Page): Promise<void> {
  await page.waitForFunction(() =>
    [...document.querySelectorAll('rotation-demo')].every((el) => {
      const r = el.getBoundingClientRect();
      const near = r.bottom > -200 && r.top < innerHeight + 200;
      const state = (el as HTMLElement).dataset.state;
      return !near || state === 'mounted' || state === 'error' || state === undefined;
    }),
  );
}

/**
 * Waits until a demo's picture stands: a 3D figure has drawn a frame and draws no more over two
 * animation frames (the stage renders on demand); an SVG figure is laid out after two frames.
 */
export async function pictureSettled(demo: Locator): Promise<void> {
  const figure = demo.locator('.demo-figure');
  if ((await figure.locator('canvas').count()) > 0) await figure.and(demo.page().locator('[data-frames]:not([data-frames="0"])')).waitFor();
  await figure.evaluate(async (el) => {
    const frame = () => new Promise((r) => requestAnimationFrame(r));
    for (let last = el.getAttribute('data-frames'); ; ) {
      await frame();
      await frame();
      const now = el.getAttribute('data-frames');
      if (now === last) return;
      last = now;
    }
  });
}

/** The text of all readouts and the status (what a student reads next to the picture). */
export async function demoNumbers(demo: Locator): Promise<string> {
  return (await demo.locator('.demo-readouts, .demo-status').allInnerTexts()).join('\n');
}

/** Opening a demo for a behaviour spec: alone at #/demo/<name> or embedded in a slide, in a fresh view. */
import type { Locator, Page } from '@playwright/test';
import { expect, showRoute } from '../fixtures';
import { pictureSettled, pixelStats } from '../demo-pixels';

/** Shows a demo alone (`where = 'alone'`) or in slide `where` and returns its root (`section.demo`). */
export async function openDemo(page: Page, name: string, where: 'alone' | number = 'alone', query = ''): Promise<Locator> {
  if (where === 'alone') {
    await showRoute(page, `#/demo/${name}${query}`);
    const demo = page.locator('main section.demo');
    await expect(demo).toBeVisible();
    return demo;
  }
  await showRoute(page, `#/slide/${where}`);
  const element = page.locator(`rotation-demo[name="${name}"]`).first();
  await element.scrollIntoViewIfNeeded();
  await expect(element).toHaveAttribute('data-state', 'mounted');
  return element.locator('section.demo');
}

/** The readout whose title is exactly `title` (titles and values are adjacent spans, so match the title). */
export function readoutTitled(root: Locator, title: string | RegExp): Locator {
  const exact = typeof title === 'string' ? new RegExp(`^${title.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}$`) : title;
  return root.locator('.demo-readout').filter({ has: root.page().locator('.demo-readout-title', { hasText: exact }) });
}

/** Drags with one finger from (x, y) by (dx, dy) through Chromium's touch input (CDP), like a phone. */
export async function touchDrag(page: Page, x: number, y: number, dx: number, dy: number): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  const point = (px: number, py: number) => [{ x: px, y: py, id: 1, radiusX: 4, radiusY: 4, force: 1 }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: point(x, y) });
  for (let i = 1; i <= 6; i++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: point(x + (dx * i) / 6, y + (dy * i) / 6) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
}

/** The demo region (the shared layout's section) with the given accessible name. */
export function demoRegion(page: Page, name: RegExp): Locator {
  return page.getByRole('region', { name });
}

/** Screenshot of the figure, to compare before and after a change. */
export const picture = (root: Locator): Promise<Buffer> => root.locator('.demo-figure').screenshot();

/** The picture becomes different from `before` (polled: the stage draws on the next frame). */
export async function expectPictureChanges(root: Locator, before: Buffer): Promise<void> {
  await expect.poll(async () => (await picture(root)).equals(before), { message: 'the picture changed' }).toBe(false);
}

/** The 3D view shows many colours and is not an undrawn (black) canvas. */
export async function expectNotBlank(root: Locator): Promise<void> {
  await pictureSettled(root);
  const stats = await pixelStats(root.page(), root.locator('.demo-figure'), 1);
  expect(stats.distinct, 'the 3D view shows many colours, not a flat background').toBeGreaterThan(40);
  expect(stats.black, 'the canvas drew (an undrawn WebGL canvas is black)').toBeLessThan(0.05);
}

/**
 * The values a slider passes through while a demo plays, read every 100 ms until `done(value)`
 * holds (fails after `timeout` ms): to check that reduced motion moves in steps.
 */
export async function valuesWhilePlaying(slider: Locator, done: (value: number) => boolean, timeout: number): Promise<Set<number>> {
  const seen = new Set<number>();
  await expect
    .poll(
      async () => {
        const v = Number(await slider.inputValue());
        seen.add(v);
        return done(v);
      },
      { timeout, intervals: [100] },
    )
    .toBe(true);
  return seen;
}

/**
 * The demo contract, for every registered demo (the folders of src/demos), checked the way a student
 * meets a demo: first embedded in its slide (its placeholder holds the demo's height while the code
 * loads; the picture is drawn; a slider moves picture and numbers, not the slide), then alone at
 * #/demo/<name> (not blank, every control labelled and working from the keyboard, no frames while
 * idle), then a bad deep link (ignored with a message), then leaving (everything freed). A second test
 * does the same on a 375 px phone. Each test walks one page, so the steps share the page load.
 */
import type { Locator, Page } from '@playwright/test';
import { demoFolderNames, slidesWithDemo } from '../../../build/demo-folders';
import { test, expect, openRoute, goToRoute } from '../fixtures';
import { demoNumbers, demoStats, pictureSettled, pixelStats } from '../demo-pixels';
import { demoMetaOf } from '../site-routes';
import { recordShifts, recordedShifts, type Shift } from '../layout-checks';

/** Holds the demo's code back until `release()`, so its placeholder can be measured. */
async function holdDemoChunk(page: Page, name: string): Promise<() => void> {
  let release: () => void = () => {};
  const held = new Promise<void>((r) => (release = r));
  await page.route(new RegExp(`/assets/${name}-[^/]*\\.js$`), async (route) => {
    await held;
    await route.continue();
  });
  return release;
}

/** Opens the demo's first slide with the demo's code held back; checks the placeholder against the demo. */
async function embeddedWithPlaceholder(page: Page, name: string): Promise<Locator> {
  const slides = slidesWithDemo(name);
  expect(slides.length, `a slide places <rotation-demo name="${name}">`).toBeGreaterThan(0);
  const release = await holdDemoChunk(page, name);
  await openRoute(page, `#/slide/${slides[0]}`);
  const element = page.locator(`rotation-demo[name="${name}"]`).first();
  await element.scrollIntoViewIfNeeded(); // in view, so it starts loading (held above)
  await expect(element.locator('.rotation-demo-placeholder')).toContainText(`${(await demoMetaOf(name)).title}drawing…`);
  const placeholder = (await element.boundingBox())!.height;
  release();
  await expect(element).toHaveAttribute('data-state', 'mounted');
  const root = element.locator('section.demo');
  await expect(root).toBeVisible();
  await pictureSettled(root);
  const final = (await element.boundingBox())!.height;
  expect.soft(Math.abs(final - placeholder) / final, `slide ${slides[0]}: placeholder ${placeholder} px vs demo ${final} px`).toBeLessThan(0.06);
  return root;
}

/** The picture varies (not one colour, not an undrawn black canvas). */
async function expectDrawn(page: Page, root: Locator, where: string): Promise<PixelStats> {
  await pictureSettled(root);
  const stats = await pixelStats(page, root.locator('.demo-figure'));
  expect.soft(stats.distinct, `${where}: colours in the picture`).toBeGreaterThan(20);
  expect.soft(stats.dominant, `${where}: share of the commonest colour`).toBeLessThan(0.97);
  expect.soft(stats.black, `${where}: share of black (an undrawn canvas)`).toBeLessThan(0.2);
  return stats;
}
type PixelStats = Awaited<ReturnType<typeof pixelStats>>;

/** Moving the first slider with the keyboard changes the numbers and the picture (and not the route). */
async function firstSliderMoves(page: Page, root: Locator, where: string): Promise<void> {
  const sliders = root.getByRole('slider');
  if ((await sliders.count()) === 0) return;
  const before = await expectDrawn(page, root, where);
  const text = await demoNumbers(root);
  const url = page.url();
  const slider = sliders.first();
  await slider.focus();
  const atMax = await slider.evaluate((el) => Number((el as HTMLInputElement).value) >= Number((el as HTMLInputElement).max));
  for (let i = 0; i < 10; i++) await page.keyboard.press(atMax ? 'ArrowLeft' : 'ArrowRight');
  await expect.poll(() => demoNumbers(root), { message: `${where}: the first slider changes the numbers` }).not.toBe(text);
  await pictureSettled(root);
  expect.soft((await pixelStats(page, root.locator('.demo-figure'))).png !== before.png, `${where}: the first slider changes the picture`).toBe(true);
  expect(page.url(), `${where}: the arrow keys moved the slider, not the page`).toBe(url);
}

/**
 * Every visible control has a label and answers the keyboard: a slider moves, a menu changes its
 * choice, a toggle flips (what each one does to the picture is the demo's own spec).
 */
async function everyControlFromTheKeyboard(page: Page, root: Locator): Promise<void> {
  const controls = root.locator('input, select');
  for (let i = 0; i < (await controls.count()); i++) {
    const control = controls.nth(i);
    if (!(await control.isVisible()) || (await control.isDisabled())) continue;
    const info = await control.evaluate((el) => {
      const input = el as HTMLInputElement;
      const label = (input.labels?.[0]?.textContent ?? el.getAttribute('aria-label') ?? '').trim();
      return { label, type: input.type ?? '', tag: el.tagName, checked: input.checked };
    });
    expect.soft(info.label, `control ${i} (${info.tag} ${info.type}) has a label`).not.toBe('');
    const value = await control.inputValue();
    await control.focus();
    await expect(control).toBeFocused();
    if (info.type === 'range') {
      const atMax = await control.evaluate((el) => Number((el as HTMLInputElement).value) >= Number((el as HTMLInputElement).max));
      for (let k = 0; k < 3; k++) await page.keyboard.press(atMax ? 'ArrowLeft' : 'ArrowRight');
      expect.soft(await control.inputValue(), `slider "${info.label}" moves`).not.toBe(value);
    } else if (info.tag === 'SELECT') {
      const last = await control.evaluate((el) => (el as HTMLSelectElement).selectedIndex === (el as HTMLSelectElement).options.length - 1);
      await page.keyboard.press(last ? 'ArrowUp' : 'ArrowDown');
      expect.soft(await control.inputValue(), `menu "${info.label}" changes its choice`).not.toBe(value);
    } else if (info.type === 'checkbox' || info.type === 'radio') {
      await page.keyboard.press('Space');
      if (info.type === 'checkbox') expect.soft(await control.isChecked(), `toggle "${info.label}" flips`).toBe(!info.checked);
    }
  }
}

/** The first documented deep-link key of a demo, from its meta.ts. */
async function firstKey(name: string): Promise<string> {
  const keys = (await demoMetaOf(name)).keys.map((k) => k.key);
  expect(keys.length, `${name} documents its deep-link keys`).toBeGreaterThan(0);
  return keys[0]!;
}

for (const name of demoFolderNames()) {
  test(`demo ${name}: embedded, alone, every control, idle, a bad link, and freed on leaving`, async ({ page }) => {
    test.setTimeout(90_000);
    await test.step('embedded in its slide', async () => {
      const root = await embeddedWithPlaceholder(page, name);
      await firstSliderMoves(page, root, 'embedded');
    });

    const root = page.locator('main section.demo');
    const webgl = await test.step('alone: drawn, described, the first slider moves it', async () => {
      await goToRoute(page, `#/demo/${name}`);
      await expect(root).toBeVisible();
      await expect(root.locator('.demo-description')).not.toBeEmpty();
      await expectDrawn(page, root, 'alone');
      await firstSliderMoves(page, root, 'alone');
      return (await root.locator('.demo-figure canvas').count()) > 0;
    });

    await test.step('every control works from the keyboard', () => everyControlFromTheKeyboard(page, root));

    if (webgl) {
      await test.step('no frames while nothing changes (idle 2 s)', async () => {
        await pictureSettled(root);
        const start = await demoStats(page);
        const readouts = await demoNumbers(root);
        await page.waitForTimeout(2000);
        const end = await demoStats(page);
        expect.soft(await demoNumbers(root), 'nothing plays by itself: the numbers stay').toBe(readouts);
        expect.soft(end.frames - start.frames, 'frames drawn while idle').toBe(0);
        expect.soft(end.liveContexts, 'live WebGL contexts').toBe(1);
        expect.soft(Number(await root.locator('.demo-figure').getAttribute('data-geometries')), 'the scene uses GPU geometries').toBeGreaterThan(0);
      });
    }

    await test.step('a bad deep link is ignored with a message', async () => {
      // Every demo documents at least one key; "%%" is no value any of them accepts.
      await goToRoute(page, `#/demo/${name}?${await firstKey(name)}=%25%25`);
      await expect(root.getByRole('note').filter({ hasText: 'Ignored in the link' })).toBeVisible();
      await expect(root.locator('.demo-description')).toContainText('Ignored in the link');
    });

    await test.step('leaving frees every context, geometry and texture', async () => {
      await goToRoute(page, '#/slide/40');
      const left = await demoStats(page);
      expect(left.liveContexts).toBe(0);
      expect(left.disposed).toBe(left.created);
      if (webgl) expect(left.lastDisposedMemory).toEqual({ geometries: 0, textures: 0 });
    });
  });

  test(`demo ${name} on a 375 px phone: the placeholder holds its height, the controls sit below the picture, nothing overflows`, async ({ page }) => {
    await page.setViewportSize({ width: 375, height: 740 });
    await embeddedWithPlaceholder(page, name);
    const { root, shifts } = await openWatchingShifts(page, name);
    expect.soft(shifts.reduce((sum, s) => sum + s.value, 0), `layout shift while the page opened: ${JSON.stringify(shifts)}`).toBeLessThan(0.01);
    const figure = (await root.locator('.demo-figure').boundingBox())!;
    const panel = (await root.locator('.demo-panel').boundingBox())!;
    expect.soft(panel.y, 'the controls start below the picture').toBeGreaterThanOrEqual(figure.y + figure.height - 1);
    expect.soft(figure.width, 'the picture spans the phone').toBeGreaterThan(300);
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
    expect(overflow, 'the page scrolls sideways by').toBeLessThanOrEqual(0);
  });

  // On a laptop the figure sits beside the panel: a panel filled in later (an async build's parts)
  // would change the figure's size and move its views (0.04 on slerp-nlerp once).
  test(`demo ${name} at 1280 px: nothing moves while the page opens`, async ({ page }) => {
    await page.addInitScript(recordShifts, true);
    await openRoute(page, `#/demo/${name}`);
    await pictureSettled(page.locator('main section.demo'));
    const shifts = await recordedShifts(page);
    expect(shifts.reduce((sum, s) => sum + s.value, 0), `layout shift while the page opened: ${JSON.stringify(shifts)}`).toBeLessThan(0.01);
  });
}

/**
 * Opens `#/demo/<name>` from the page already open and records the layout shifts until the picture has
 * settled (its loading text, then the demo, its picture, and the parts laid out only near the screen):
 * a student's eyes lose their place when text jumps.
 */
async function openWatchingShifts(page: Page, name: string): Promise<{ root: Locator; shifts: Shift[] }> {
  await page.evaluate(recordShifts, false);
  await goToRoute(page, `#/demo/${name}`);
  const root = page.locator('main section.demo');
  await expect(root).toBeVisible();
  await pictureSettled(root);
  return { root, shifts: await recordedShifts(page) };
}

test('a demo page says what the demo shows while its code loads, and only the demo remains once it is built', async ({ page }) => {
  // Hold the demo's own chunk back, as a slow phone network would.
  let release: () => void = () => {};
  const held = new Promise<void>((resolve) => (release = resolve));
  await page.route(/\/assets\/gimbal-lock-[^/]*\.js$/, async (route) => {
    await held;
    await route.continue();
  });
  // Not openRoute: the shell marks the page busy until the view has mounted, which here waits for the chunk.
  await page.goto('./#/demo/gimbal-lock');
  const loading = page.locator('.demo-page-loading');
  await expect(loading).toBeVisible();
  await expect(loading).toHaveAttribute('role', 'status');
  await expect(loading).toContainText('Loading the demo…');
  await expect(loading).toContainText((await demoMetaOf('gimbal-lock')).description);
  await expect(page.locator('.demo-page-stage [data-demo]')).toHaveCount(0);
  release();
  await expect(page.locator('.demo-page-stage [data-demo="gimbal-lock"]')).toBeVisible();
  await expect(loading).toHaveCount(0);
  await expect(page.locator('.demo-page-stage > *')).toHaveCount(1);
  await expect(page.locator('main#main[data-route]:not([aria-busy])')).toHaveCount(1);
  // At one device pixel per CSS pixel the stage keeps multisampling (see the high-density test below).
  const antialias = await page.locator('.demo-page-stage canvas.demo-canvas').evaluate((canvas: HTMLCanvasElement) => canvas.getContext('webgl2')!.getContextAttributes()!.antialias);
  expect(antialias, 'multisampled at device pixel ratio 1').toBe(true);
});

test.describe('on a high-density screen (device pixel ratio 2)', () => {
  test.use({ deviceScaleFactor: 2 });
  test('the 3D view draws at the screen\'s pixels without multisampling, and a student sees the picture', async ({ page }) => {
    await openRoute(page, '#/demo/gizmos');
    const root = page.locator('main section.demo');
    await pictureSettled(root);
    const buffer = await root.locator('canvas.demo-canvas').evaluate((canvas: HTMLCanvasElement) => {
      // getContext returns the stage's own context: a canvas has one.
      const gl = canvas.getContext('webgl2')!;
      return { antialias: gl.getContextAttributes()!.antialias, width: gl.drawingBufferWidth, cssWidth: canvas.clientWidth };
    });
    expect(buffer.antialias, 'multisampled').toBe(false);
    expect(buffer.width, 'drawing buffer width in device pixels').toBe(Math.floor(buffer.cssWidth * 2));
    const stats = await pixelStats(page, root.locator('.demo-figure'));
    expect(stats.distinct, 'colours in the picture').toBeGreaterThan(20);
    expect(stats.black, 'share of black pixels').toBeLessThan(0.05);
  });
});

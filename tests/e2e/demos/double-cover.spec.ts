/**
 * The double-cover, slerp-nlerp and gizmos demos (issue 5), alone at #/demo/<name> and embedded in
 * their slides: the 3D view is not blank, moving a control changes both the picture and the readout,
 * every control works from the keyboard, and double-cover reports q = −q₀ at 360°.
 */
import type { Locator, Page } from '@playwright/test';
import { test, expect, openRoute } from '../fixtures';
import { pixelStats } from '../demo-pixels';

/** The demo region (the shared layout's section) with the given accessible name. */
function demo(page: Page, name: RegExp): Locator {
  return page.getByRole('region', { name });
}

/** Waits until the demo's stage has drawn at least one frame, then for the frames to settle. */
async function rendered(root: Locator): Promise<void> {
  const figure = root.locator('.demo-figure');
  await expect(figure).toHaveAttribute('data-context', 'ok');
  await expect(figure).toHaveAttribute('data-frames', /^[1-9]/);
  await root.page().waitForTimeout(150);
}

async function expectNotBlank(root: Locator): Promise<void> {
  const stats = await pixelStats(root.page(), root.locator('.demo-figure'), 1);
  expect(stats.distinct, 'the 3D view shows many colours, not a flat background').toBeGreaterThan(40);
  expect(stats.black, 'the canvas drew (an undrawn WebGL canvas is black)').toBeLessThan(0.05);
}

/** The readout whose title is exactly `title` (titles and values are adjacent spans, so match the title). */
function readoutTitled(root: Locator, title: string | RegExp): Locator {
  const exact = typeof title === 'string' ? new RegExp(`^${title.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}$`) : title;
  return root.locator('.demo-readout').filter({ has: root.page().locator('.demo-readout-title', { hasText: exact }) });
}

/** Screenshot of the figure, to compare before and after a change. */
const picture = (root: Locator): Promise<Buffer> => root.locator('.demo-figure').screenshot();

async function expectPictureChanges(root: Locator, before: Buffer): Promise<void> {
  await root.page().waitForTimeout(200);
  await expect.poll(async () => (await picture(root)).equals(before), { message: 'the picture changed' }).toBe(false);
}

test.describe('double-cover', () => {
  const region = (page: Page) => demo(page, /Double cover demo/);

  test('alone: not blank; the slider changes picture, readout and plot; 360° says q = −q₀, 720° q = q₀', async ({ page }) => {
    await openRoute(page, '#/demo/double-cover');
    const root = region(page);
    await rendered(root);
    await expectNotBlank(root);
    const status = root.getByTestId('cover-status');
    await expect(status).toHaveText(/^q = q₀: the starting orientation/);
    const q = readoutTitled(root, 'q');
    const qBefore = await q.textContent();
    const marker = await root.locator('.plot-marker').getAttribute('x1');
    const before = await picture(root);

    const alpha = root.getByLabel('Turn α');
    await alpha.focus();
    for (let i = 0; i < 5; i++) await page.keyboard.press('PageUp'); // 5 × 72° (a tenth of the range)
    await expect(alpha).toHaveValue('360');
    await expect(status).toHaveText(/^q = −q₀/);
    await expect(status).toHaveAttribute('data-sign', '-1');
    await expect(q).not.toHaveText(qBefore!);
    await expect(q).toContainText('w −1.0000');
    expect(await root.locator('.plot-marker').getAttribute('x1')).not.toBe(marker);
    await expect(root.locator('.demo-description')).toContainText('q = −q₀');
    await expectPictureChanges(root, before);

    await page.keyboard.press('End');
    await expect(alpha).toHaveValue('720');
    await expect(status).toHaveText(/^q = q₀: after two full turns/);
    await expect(q).toContainText('w 1.0000');
  });

  test('alone: every control works from the keyboard', async ({ page }) => {
    await openRoute(page, '#/demo/double-cover');
    const root = region(page);
    await rendered(root);
    const status = root.getByTestId('cover-status');

    // Jump buttons (Enter) and play (Space): play runs to the end and stops.
    await root.getByRole('button', { name: 'Go to α = 360°' }).focus();
    await page.keyboard.press('Enter');
    await expect(status).toHaveText(/^q = −q₀/);
    await root.getByRole('button', { name: 'Go to α = 0°' }).press('Enter');
    await expect(root.getByLabel('Turn α')).toHaveValue('0');
    await root.getByRole('button', { name: 'Go to α = 720°' }).press('Enter');
    await expect(root.getByLabel('Turn α')).toHaveValue('720');
    const playButton = root.getByRole('button', { name: /^Play/ });
    await root.getByRole('button', { name: 'Go to α = 0°' }).press('Enter');
    await playButton.focus();
    await page.keyboard.press('Space');
    await expect(root.getByRole('button', { name: 'Pause' })).toBeVisible();
    await expect.poll(async () => Number(await root.getByLabel('Turn α').inputValue())).toBeGreaterThan(0);
    await root.getByRole('button', { name: 'Pause' }).press('Space');
    const paused = await root.getByLabel('Turn α').inputValue();
    await page.waitForTimeout(300);
    await expect(root.getByLabel('Turn α')).toHaveValue(paused);

    // Axis select: the plot's curves change with the axis.
    const xCurve = root.locator('polyline.plot-series--x');
    const curveBefore = await xCurve.getAttribute('points');
    const axis = root.getByLabel('Axis â');
    await axis.focus();
    await page.keyboard.press('ArrowDown');
    await expect(axis).toHaveValue('x');
    expect(await xCurve.getAttribute('points')).not.toBe(curveBefore);

    // The −q copy toggle shows the −q readout, whose components are the negated ones.
    const minus = readoutTitled(root, '−q');
    await expect(minus).toBeHidden();
    await root.getByLabel('Show a copy turned by −q').focus();
    await page.keyboard.press('Space');
    await expect(minus).toBeVisible();
    await expect(root.locator('.demo-description')).toContainText('turned by −q');

    // Belt swing slider and the untangle button; the view slider turns the camera.
    const belt = readoutTitled(root, 'Belt');
    await root.getByRole('button', { name: 'Go to α = 720°' }).press('Enter');
    await expect(belt).toContainText('720°');
    const before = await picture(root);
    const swing = root.getByLabel('Swing the belt (ends held)');
    await swing.focus();
    await page.keyboard.press('End');
    await expect(swing).toHaveValue('100');
    await expect(belt).toContainText('turns through 0°');
    await expect(root.locator('.demo-description')).toContainText('completely flat');
    await expectPictureChanges(root, before);
    await page.keyboard.press('Home');
    await root.getByRole('button', { name: 'Try to untangle' }).press('Enter');
    await expect(swing).toHaveValue('100', { timeout: 8000 });
    const view = root.getByLabel('View from');
    const before2 = await picture(root);
    await view.focus();
    await page.keyboard.press('ArrowRight');
    await expect(view).toHaveValue('5');
    await expectPictureChanges(root, before2);
  });

  test('at 360° a full twist remains however the belt is swung', async ({ page }) => {
    await openRoute(page, '#/demo/double-cover?alpha=360&untangle=100');
    const root = region(page);
    await rendered(root);
    await expect(readoutTitled(root, 'Belt')).toContainText('360°');
    await expect(root.locator('.demo-description')).toContainText('a full twist always remains');
  });

  test('embedded in slide 56: renders and reports q = −q₀ at 360°', async ({ page }) => {
    await openRoute(page, '#/slide/56');
    const element = page.locator('rotation-demo[name="double-cover"]');
    await element.scrollIntoViewIfNeeded();
    await expect(element).toHaveAttribute('data-state', 'mounted');
    const root = region(page);
    await rendered(root);
    await expectNotBlank(root);
    const before = await picture(root);
    await root.getByRole('button', { name: 'Go to α = 360°' }).press('Enter');
    await expect(root.getByTestId('cover-status')).toHaveText(/^q = −q₀/);
    await expectPictureChanges(root, before);
  });
});

test.describe('slerp-nlerp', () => {
  const region = (page: Page) => demo(page, /LERP, NLERP and SLERP demo/);
  const methodLine = (root: Locator, i: number) => root.locator('.demo-method-line').nth(i);

  test('alone: not blank; t changes picture and readouts; SLERP turns linearly, LERP loses length', async ({ page }) => {
    await openRoute(page, '#/demo/slerp-nlerp?preset=wide&t=0');
    const root = region(page);
    await rendered(root);
    await expectNotBlank(root);
    const before = await picture(root);
    const slerpLine = methodLine(root, 2);
    await expect(slerpLine).toContainText('turned 0.0°');
    const t = root.getByLabel('Interpolation t');
    await t.focus();
    for (let i = 0; i < 5; i++) await page.keyboard.press('PageUp'); // 5 × 0.1
    await expect(t).toHaveValue('0.5');
    await expect(slerpLine).toContainText('turned 85.0°'); // half of 170°
    await expect(methodLine(root, 1)).toContainText('turned 85.0°'); // NLERP meets SLERP at ½
    await expect(methodLine(root, 0)).toContainText(/\|q\| 0\.7\d\d/); // LERP: cos(42.5°) = 0.737
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowLeft'); // t = 0.48 (the speed readout stays the same for SLERP)
    await expect(slerpLine).toContainText('speed 170.0°/t');
    await expectPictureChanges(root, before);
  });

  test('alone: the negative pair goes the long way without the shortest path', async ({ page }) => {
    await openRoute(page, '#/demo/slerp-nlerp?preset=negative&t=1');
    const root = region(page);
    await rendered(root);
    const keys = readoutTitled(root, 'Keys');
    await expect(keys).toContainText('the short way, 60°');
    await expect(methodLine(root, 2)).toContainText('turned 60.0°');
    const before = await picture(root);
    const toggle = root.getByLabel(/Shortest path/);
    await toggle.focus();
    await page.keyboard.press('Space');
    await expect(toggle).not.toBeChecked();
    await expect(keys).toContainText('the long way round, 300°');
    await expect(methodLine(root, 2)).toContainText('turned 300.0°');
    await expect(root.locator('.plot-tick', { hasText: '360°' })).toHaveCount(1);
    await expectPictureChanges(root, before);
  });

  test('alone: every control works from the keyboard', async ({ page }) => {
    await openRoute(page, '#/demo/slerp-nlerp?preset=quarter&t=0');
    const root = region(page);
    await rendered(root);
    const t = root.getByLabel('Interpolation t');

    await root.getByRole('button', { name: 'Play' }).press('Enter');
    await expect.poll(async () => Number(await t.inputValue()), { timeout: 10_000 }).toBe(1);
    await expect(root.getByRole('button', { name: 'Play again from t = 0' })).toBeVisible();

    const keys = readoutTitled(root, 'Keys');
    const preset = root.getByLabel('Keys', { exact: true });
    await preset.focus();
    await page.keyboard.press('ArrowDown');
    await expect(preset).toHaveValue('wide');
    await expect(keys).toContainText('170°');

    const slerpQ = root.locator('.demo-readout.method-slerp');
    const qBefore = await slerpQ.textContent();
    await root.getByRole('button', { name: 'Negate b (same orientation)' }).press('Enter');
    await expect(preset).toHaveValue('custom');
    await expect(keys).toContainText('flipped to −b');
    await expect(slerpQ).toHaveText(qBefore!); // shortest path: the same interpolation

    await root.getByText('Set the keys with sliders').press('Enter');
    const yawB = root.getByLabel('b: yaw (Y)');
    await yawB.focus();
    const before = await picture(root);
    await page.keyboard.press('ArrowRight');
    await expect(slerpQ).not.toHaveText(qBefore!);
    await expectPictureChanges(root, before);
    for (const name of ['a: yaw (Y)', 'a: pitch (X)', 'a: roll (Z)', 'b: pitch (X)', 'b: roll (Z)']) {
      const s = root.getByLabel(name);
      const v = await s.inputValue();
      await s.focus();
      await page.keyboard.press(v === (await s.getAttribute('max')) ? 'ArrowDown' : 'ArrowUp');
      await expect(s, name).not.toHaveValue(v);
    }
  });

  test('embedded in slide 58: renders and responds to t', async ({ page }) => {
    await openRoute(page, '#/slide/58');
    const element = page.locator('rotation-demo[name="slerp-nlerp"]');
    await element.scrollIntoViewIfNeeded();
    await expect(element).toHaveAttribute('data-state', 'mounted');
    const root = region(page);
    await rendered(root);
    await expectNotBlank(root);
    const before = await picture(root);
    const line = methodLine(root, 2);
    const text = await line.textContent();
    await root.getByLabel('Interpolation t').press('End');
    await expect(line).not.toHaveText(text!);
    await expectPictureChanges(root, before);
  });
});

test.describe('gizmos', () => {
  const region = (page: Page) => demo(page, /Gizmos demo/);
  const qReadout = (root: Locator) => readoutTitled(root, 'q');
  const matrix = (root: Locator) => root.locator('.demo-matrix');

  test('alone: not blank; dragging the rotation gizmo changes picture, quaternion, Euler angles and matrix', async ({ page }) => {
    await openRoute(page, '#/demo/gizmos');
    const root = region(page);
    await rendered(root);
    await expectNotBlank(root);
    const q = qReadout(root);
    await expect(q).toContainText('w 1.0000');
    const matrixBefore = await matrix(root).textContent();
    const before = await picture(root);
    // The free trackball sphere sits at the gizmo's centre, which is the model at the view's centre.
    const box = (await root.locator('.demo-view').boundingBox())!;
    const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
    await page.mouse.move(cx + 4, cy + 4);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(cx + 4 + i * 8, cy + 4 + i * 3);
    await page.mouse.up();
    await expect(q).not.toContainText('w 1.0000');
    expect(await matrix(root).textContent()).not.toBe(matrixBefore);
    await expectPictureChanges(root, before);
  });

  test('alone: keyboard on the view switches gizmos and nudges rotation, position and scale', async ({ page }) => {
    await openRoute(page, '#/demo/gizmos?euler=YXZ');
    const root = region(page);
    await rendered(root);
    const view = root.getByRole('group', { name: /3D editor view/ });
    await view.focus();
    const euler = readoutTitled(root, 'YXZ (°)');
    const before = await picture(root);
    await page.keyboard.press('ArrowRight'); // rotate mode: +15° about X
    await page.keyboard.press('ArrowUp'); // +15° about Y (world)
    await expect(euler).toContainText('15.0°');
    await expectPictureChanges(root, before);

    await page.keyboard.press('w');
    await expect(root.getByRole('button', { name: 'Translate (W)' })).toHaveAttribute('aria-pressed', 'true');
    await page.keyboard.press('PageUp');
    await expect(readoutTitled(root, 'Position')).toContainText('z 0.2500');
    await expect(matrix(root)).toContainText('0.250');

    await page.keyboard.press('r');
    await expect(root.getByRole('button', { name: 'Scale (R)' })).toHaveAttribute('aria-pressed', 'true');
    await page.keyboard.press('+');
    await expect(readoutTitled(root, 'Scale')).toContainText('x 1.2500');

    await page.keyboard.press('Home');
    await expect(qReadout(root)).toContainText('w 1.0000');
    await expect(readoutTitled(root, 'Scale')).toContainText('x 1.0000');
  });

  test('alone: every panel control works from the keyboard', async ({ page }) => {
    await openRoute(page, '#/demo/gizmos');
    const root = region(page);
    await rendered(root);
    const q = qReadout(root);

    await root.getByRole('button', { name: 'Turn +15° about Y' }).press('Enter');
    await expect(q).toContainText('y 0.1305');
    await root.getByRole('button', { name: 'Turn −15° about Y' }).press('Enter');
    await expect(q).toContainText('w 1.0000');
    await root.getByRole('button', { name: 'Turn +15° about Z' }).press('Space');
    await expect(q).toContainText('z 0.1305');

    await root.getByRole('button', { name: 'Translate (W)' }).press('Enter');
    await root.getByRole('button', { name: 'Move +0.25 along X' }).press('Enter');
    await expect(readoutTitled(root, 'Position')).toContainText('x 0.2500');

    await root.getByRole('button', { name: 'Scale (R)' }).press('Enter');
    await root.getByRole('button', { name: '×1.25 uniformly (grow)' }).press('Enter');
    await expect(readoutTitled(root, 'Scale')).toContainText('y 1.2500');
    await root.getByRole('button', { name: '÷1.25 along Z (shrink)' }).press('Enter');
    await expect(readoutTitled(root, 'Scale')).toContainText('z 1.0000');

    const local = root.getByRole('checkbox', { name: /local/ });
    await local.focus();
    await page.keyboard.press('Space');
    await expect(local).toBeChecked();
    const snap = root.getByRole('checkbox', { name: /Snap/ });
    await snap.focus();
    await page.keyboard.press('Space');
    await expect(snap).toBeChecked();

    const order = root.getByRole('combobox', { name: 'Euler angles' });
    await order.focus();
    await page.keyboard.press('ArrowDown');
    await expect(order).toHaveValue('YXZ');
    await expect(readoutTitled(root, 'YXZ (°)')).toBeVisible();

    // Typed Euler angles, with a clear message for bad input.
    await root.getByText('Type Euler angles (degrees)').press('Enter');
    const first = root.getByLabel('Y (°)');
    await first.fill('90');
    await root.getByLabel('X (°)').fill('0');
    await root.getByLabel('Z (°)').fill('');
    await root.getByRole('button', { name: 'Set rotation' }).press('Enter');
    await expect(root.getByRole('alert')).toContainText('third Euler angle (Z) must be a number');
    await root.getByLabel('Z (°)').fill('0');
    await root.getByLabel('Z (°)').press('Enter');
    await expect(root.getByRole('alert')).toHaveText('');
    await expect(q).toContainText('y 0.7071');
    await expect(q).toContainText('w 0.7071');

    await root.getByRole('button', { name: 'Reset (Home)' }).press('Enter');
    await expect(q).toContainText('w 1.0000');
  });

  for (const [slide, mode, key] of [[69, 'Rotate', 'E'], [70, 'Translate', 'W'], [71, 'Scale', 'R']] as const) {
    test(`embedded in slide ${slide}: opens with the ${mode.toLowerCase()} gizmo and responds`, async ({ page }) => {
      await openRoute(page, `#/slide/${slide}`);
      const element = page.locator('rotation-demo[name="gizmos"]');
      await element.scrollIntoViewIfNeeded();
      await expect(element).toHaveAttribute('data-state', 'mounted');
      const root = region(page);
      await rendered(root);
      await expectNotBlank(root);
      await expect(root.getByRole('button', { name: `${mode} (${key})` })).toHaveAttribute('aria-pressed', 'true');
      const before = await picture(root);
      const matrixBefore = await matrix(root).textContent();
      await root.getByRole('group', { name: /3D editor view/ }).focus();
      await page.keyboard.press('ArrowRight');
      await expect.poll(() => matrix(root).textContent()).not.toBe(matrixBefore);
      await expectPictureChanges(root, before);
    });
  }
});

test.describe('render on demand and reduced motion', () => {
  for (const name of ['double-cover', 'slerp-nlerp', 'gizmos', 'hypersphere']) {
    test(`${name}: no frames are drawn while nothing changes, and nothing plays by itself`, async ({ page }) => {
      await openRoute(page, `#/demo/${name}`);
      const figure = page.locator('.demo-figure');
      await expect(figure).toHaveAttribute('data-frames', /^[1-9]/);
      await page.waitForTimeout(500);
      const frames = await figure.getAttribute('data-frames');
      const readouts = await page.locator('.demo-readouts').innerText();
      await page.waitForTimeout(1500);
      await expect(figure).toHaveAttribute('data-frames', frames!);
      expect(await page.locator('.demo-readouts').innerText()).toBe(readouts);
    });
  }

  test('with reduced motion, double-cover plays in 45° jumps when asked and stops at 720°', async ({ page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await openRoute(page, '#/demo/double-cover');
    const root = page.getByRole('region', { name: /Double cover demo/ });
    const alpha = root.getByLabel('Turn α');
    await page.waitForTimeout(800);
    await expect(alpha).toHaveValue('0');
    await root.getByRole('button', { name: /^Play/ }).press('Enter');
    const seen = new Set<number>();
    await expect
      .poll(async () => {
        const v = Number(await alpha.inputValue());
        seen.add(v);
        return v;
      }, { timeout: 20_000, intervals: [100] })
      .toBe(720);
    for (const v of seen) expect(v % 45, `α = ${v} is a 45° step`).toBe(0);
    await expect(root.getByRole('button', { name: 'Play again from 0°' })).toBeVisible();
  });
});

/**
 * The first three demos (issue 5): complex-plane, rotate-point, gimbal-lock, alone (#/demo/<name>)
 * and embedded in their slides (43, 53/54, 62): the picture is drawn, controls change picture and
 * numbers, every control works from the keyboard, gimbal lock is detected, the stage is idle when
 * nothing moves and frees what it made.
 */
import type { Locator, Page } from '@playwright/test';
import { test, expect, openRoute } from '../fixtures';
import { demoStats, pixelStats, waitForVisibleDemos } from '../demo-pixels';

const DEMOS = [
  { name: 'complex-plane', slide: 43, webgl: false },
  { name: 'rotate-point', slide: 53, webgl: true },
  { name: 'gimbal-lock', slide: 62, webgl: true },
] as const;

/** Opens a demo alone or in its slide and returns its root (`section.demo`). */
async function openDemo(page: Page, name: string, where: 'alone' | number, query = ''): Promise<Locator> {
  if (where === 'alone') {
    await openRoute(page, `#/demo/${name}${query}`);
    const demo = page.locator('main section.demo');
    await expect(demo).toBeVisible();
    return demo;
  }
  await openRoute(page, `#/slide/${where}`);
  const element = page.locator(`rotation-demo[name="${name}"]`).first();
  await element.scrollIntoViewIfNeeded();
  await expect(element).toHaveAttribute('data-state', 'mounted');
  return element.locator('section.demo');
}

/** Waits until the stage has drawn (WebGL) or the SVG is laid out. */
async function settled(page: Page, demo: Locator): Promise<void> {
  const figure = demo.locator('.demo-figure');
  if ((await figure.locator('canvas').count()) > 0) await expect(figure).toHaveAttribute('data-frames', /^[1-9]/);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

/** The text of all readouts and the status (what a student reads next to the picture). */
async function numbers(demo: Locator): Promise<string> {
  return (await demo.locator('.demo-readouts, .demo-status').allInnerTexts()).join('\n');
}

for (const demo of DEMOS) {
  for (const where of ['alone', demo.slide] as const) {
    const place = where === 'alone' ? 'alone' : `on slide ${where}`;

    test(`${demo.name} ${place}: the picture is drawn (its pixels vary, not one colour, not black)`, async ({ page }) => {
      const root = await openDemo(page, demo.name, where);
      await settled(page, root);
      const stats = await pixelStats(page, root.locator('.demo-figure'));
      expect(stats.distinct).toBeGreaterThan(40);
      expect(stats.dominant).toBeLessThan(0.95);
      expect(stats.black).toBeLessThan(0.2);
    });

    test(`${demo.name} ${place}: moving a slider with the keyboard changes both the picture and the numbers`, async ({ page }) => {
      const root = await openDemo(page, demo.name, where);
      await settled(page, root);
      const before = await pixelStats(page, root.locator('.demo-figure'));
      const textBefore = await numbers(root);
      // The first slider of each demo moves the main object: c's angle, p's x, the outer ring.
      const slider = root.getByRole('slider').first();
      await slider.focus();
      for (let i = 0; i < 20; i++) await page.keyboard.press('ArrowLeft');
      await settled(page, root);
      expect(await numbers(root)).not.toBe(textBefore);
      const after = await pixelStats(page, root.locator('.demo-figure'));
      expect(after.png).not.toBe(before.png);
      // The arrows moved the slider, not the slide.
      if (where !== 'alone') await expect(page).toHaveURL(new RegExp(`#/slide/${where}`));
    });
  }

  test(`${demo.name}: every slider has a visible label and works from the keyboard`, async ({ page }) => {
    const root = await openDemo(page, demo.name, 'alone');
    const sliders = root.getByRole('slider');
    const count = await sliders.count();
    expect(count).toBeGreaterThanOrEqual(2);
    for (let i = 0; i < count; i++) {
      const s = sliders.nth(i);
      if (!(await s.isVisible())) continue;
      const label = await s.evaluate((el) => (el as HTMLInputElement).labels?.[0]?.textContent?.trim() ?? '');
      expect(label, `slider ${i} has a visible label`).not.toBe('');
      const value = await s.inputValue();
      const textBefore = await numbers(root);
      await s.focus();
      await page.keyboard.press('Home');
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('ArrowRight');
      expect(await s.inputValue(), `slider "${label}" moves`).not.toBe(value);
      expect(await numbers(root), `slider "${label}" changes the numbers`).not.toBe(textBefore);
    }
  });

  if (demo.webgl) {
    test(`${demo.name}: no frames while nothing changes (idle 2 s) and everything is freed on leaving`, async ({ page }) => {
      const root = await openDemo(page, demo.name, 'alone');
      await settled(page, root);
      await page.waitForTimeout(300);
      const start = await demoStats(page);
      await page.waitForTimeout(2000);
      const end = await demoStats(page);
      expect(end.frames - start.frames, 'frames drawn while idle').toBe(0);
      expect(end.liveContexts).toBe(1);
      const memory = Number(await root.locator('.demo-figure').getAttribute('data-geometries'));
      expect(memory, 'the scene uses GPU geometries').toBeGreaterThan(0);
      await openRoute(page, '#/slide/40');
      const left = await demoStats(page);
      expect(left.liveContexts).toBe(0);
      expect(left.disposed).toBe(left.created);
      expect(left.lastDisposedMemory).toEqual({ geometries: 0, textures: 0 });
    });
  }

  test(`${demo.name}: on a 375 px phone the controls sit below the picture and nothing overflows sideways`, async ({ page }) => {
    await page.setViewportSize({ width: 375, height: 740 });
    const root = await openDemo(page, demo.name, 'alone');
    await settled(page, root);
    const figure = await root.locator('.demo-figure').boundingBox();
    const panel = await root.locator('.demo-panel').boundingBox();
    expect(panel!.y).toBeGreaterThanOrEqual(figure!.y + figure!.height - 1);
    expect(figure!.width).toBeGreaterThan(300);
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
    expect(overflow).toBeLessThanOrEqual(0);
  });

  for (const width of [1280, 375]) {
    test(`${demo.name} on slide ${demo.slide}, ${width} px wide: the placeholder has the demo's final height while it loads`, async ({ page }) => {
      await page.setViewportSize({ width, height: 800 });
      // Hold the demo's chunk back so the placeholder can be measured, then let it through.
      let release: () => void = () => {};
      const held = new Promise<void>((r) => (release = r));
      await page.route(new RegExp(`/assets/${demo.name}-[^/]*\\.js$`), async (route) => {
        await held;
        await route.continue();
      });
      await openRoute(page, `#/slide/${demo.slide}`);
      const element = page.locator(`rotation-demo[name="${demo.name}"]`).first();
      await element.scrollIntoViewIfNeeded(); // in view, so it starts loading (held above)
      await expect(element.locator('.rotation-demo-placeholder')).toContainText('Demo:');
      const placeholder = (await element.boundingBox())!.height;
      release();
      await expect(element).toHaveAttribute('data-state', 'mounted');
      const final = (await element.boundingBox())!.height;
      expect(Math.abs(final - placeholder) / final, `placeholder ${placeholder} px vs demo ${final} px`).toBeLessThan(0.06);
    });
  }
}

test.describe('complex-plane', () => {
  test('the rule is shown: angles add and magnitudes multiply, and |c| = 1 is a pure rotation', async ({ page }) => {
    const root = await openDemo(page, 'complex-plane', 'alone');
    await expect(root).toContainText('Angles add: 26.6° + 45.0° = 71.6°');
    await expect(root).toContainText('Magnitudes multiply: 1.118 × 1.000 = 1.118');
    await expect(root.locator('.demo-status')).toHaveText(/^\|c\| = 1: multiplying by c is a pure rotation/);
    const mag = root.getByRole('slider', { name: 'Magnitude |c|' });
    await mag.focus();
    for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowRight');
    await expect(root.locator('.demo-status')).toHaveText(/\|c\| = 1\.20: multiplying by c rotates by 45\.0° and scales by 1\.20/);
    await expect(root).toContainText('1.118 × 1.200 = 1.342');
    await root.getByRole('button', { name: 'Make |c| = 1' }).press('Enter');
    await expect(root.locator('.demo-status')).toHaveText(/pure rotation/);
  });

  test('the conjugate toggle mirrors z across the real axis', async ({ page }) => {
    const root = await openDemo(page, 'complex-plane', 'alone');
    const toggle = root.getByRole('checkbox', { name: /conjugate/ });
    await toggle.focus();
    await page.keyboard.press('Space');
    await expect(toggle).toBeChecked();
    await expect(root.locator('.cp-table')).toContainText('1.000 − 0.500i');
  });

  test('"Multiply again" multiplies z by c; "Walk the circle" goes once around and comes back to z', async ({ page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' }); // steps land at once
    const root = await openDemo(page, 'complex-plane', 'alone');
    const zRow = root.locator('.cp-row-z');
    await root.getByRole('button', { name: /Multiply again/ }).press('Enter');
    await expect(zRow).toContainText('0.354 + 1.061i');
    await expect(zRow).toContainText('71.6°');
    await root.getByRole('button', { name: 'Reset' }).press('Enter');
    await expect(zRow).toContainText('1.000 + 0.500i');
    await root.getByRole('button', { name: 'Walk the circle' }).press('Enter');
    await expect(root).toContainText('Walked 8 steps');
    await expect(zRow).toContainText('1.000 + 0.500i'); // 8 × 45° = 360°
  });

  test('z and c can be dragged with the mouse and moved with the arrow keys', async ({ page }) => {
    const root = await openDemo(page, 'complex-plane', 'alone');
    const zRow = root.locator('.cp-row-z');
    const handle = root.locator('.cp-handle.cp-z');
    const box = (await handle.boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 - 60, box.y + box.height / 2 - 60, { steps: 5 });
    await page.mouse.up();
    await expect(zRow).not.toContainText('1.000 + 0.500i');
    await root.getByRole('button', { name: 'Reset' }).click();
    await handle.focus();
    await page.keyboard.press('ArrowUp');
    await expect(zRow).toContainText('1.000 + 0.550i');
    const c = root.locator('.cp-handle.cp-c');
    await c.focus();
    await page.keyboard.press('ArrowLeft');
    await expect(root.locator('.cp-row-c')).toContainText('46.0°');
    await expect(root).toContainText('28.8° + 46.0° = 74.8°');
  });

  test('ends with the slide\'s question on its own page', async ({ page }) => {
    const root = await openDemo(page, 'complex-plane', 'alone');
    await expect(root).toContainText('Wouldn’t it be cool to have the same for 3D rotations?');
  });
});

test.describe('rotate-point', () => {
  test('shows q·p (w ≠ 0, not a point) and q·p·q̄ (w = 0, the rotated point)', async ({ page }) => {
    const root = await openDemo(page, 'rotate-point', 'alone');
    await expect(root).toContainText('w = −0.3536 ≠ 0: q·p is not a point');
    const rotated = root.locator('.demo-readout').filter({ hasText: /^q·p·q̄/ });
    await expect(rotated).toContainText('x 0.0000 y 0.5000 z −1.0000 w 0.0000');
  });

  test('compose: q0·q1 is first q1 then q0, and the other order ends elsewhere', async ({ page }) => {
    const root = await openDemo(page, 'rotate-point', 'alone');
    const toggle = root.getByRole('checkbox', { name: /Compose/ });
    await toggle.focus();
    await page.keyboard.press('Space');
    await expect(root).toContainText('first q₁ then q₀ gives (0.50, 0.00, −1.00); first q₀ then q₁ gives (0.00, 1.00, 0.50): the order matters.');
    await root.getByRole('button', { name: 'Swap q₀ and q₁' }).press('Enter');
    await expect(root).toContainText('first q₁ then q₀ gives (0.00, 1.00, 0.50)');
    // Same axis for both: the orders agree.
    await root.getByRole('combobox', { name: 'Axis of q₁' }).selectOption('x');
    await expect(root).toContainText('both orders give');
  });

  test('the axis menus work from the keyboard', async ({ page }) => {
    const root = await openDemo(page, 'rotate-point', 'alone');
    const axis = root.getByRole('combobox', { name: 'Axis of q' });
    const before = await numbers(root);
    await axis.focus();
    await page.keyboard.press('ArrowDown');
    await expect(axis).toHaveValue('z');
    expect(await numbers(root)).not.toBe(before);
  });

  test('a deep link sets p, the axis and the angle', async ({ page }) => {
    const root = await openDemo(page, 'rotate-point', 'alone', '?p=0,0,1&axis=X&angle=90');
    const rotated = root.locator('.demo-readout').filter({ hasText: /^q·p·q̄/ });
    await expect(rotated).toContainText('x 0.0000 y −1.0000 z 0.0000 w 0.0000');
  });

  test('slide 54 embeds it too', async ({ page }) => {
    const root = await openDemo(page, 'rotate-point', 54);
    await expect(root.getByRole('checkbox', { name: /Compose/ })).toBeVisible();
  });
});

test.describe('gimbal-lock', () => {
  const status = (root: Locator) => root.locator('.demo-status');

  for (const where of ['alone', 62] as const) {
    test(`${where === 'alone' ? 'alone' : 'on slide 62'}: "Gimbal lock" at middle angle 90°, not at 45°`, async ({ page }) => {
      const root = await openDemo(page, 'gimbal-lock', where);
      const b = root.getByRole('slider', { name: /^b:/ });
      await b.focus();
      await page.keyboard.press('End'); // b = 90°
      await expect(b).toHaveValue('90');
      await expect(status(root)).toHaveText(/^Gimbal lock/);
      await expect(root.locator('.demo-badge')).toBeVisible();
      for (let i = 0; i < 45; i++) await page.keyboard.press('ArrowLeft');
      await expect(b).toHaveValue('45');
      await expect(status(root)).not.toHaveText(/^Gimbal lock/);
      await expect(status(root)).toHaveText(/^No gimbal lock/);
      await expect(root.locator('.demo-badge')).toBeHidden();
    });
  }

  test('at the lock, sliders a and c turn the model about the same axis', async ({ page }) => {
    const root = await openDemo(page, 'gimbal-lock', 'alone', '?seq=XYZ&a=20&b=90&c=30');
    await expect(status(root)).toHaveText(/^Gimbal lock/);
    const axisA = await root.locator('.demo-readout').filter({ hasText: /^axis of a/ }).locator('.demo-readout-items').innerText();
    const axisC = await root.locator('.demo-readout').filter({ hasText: /^axis of c/ }).locator('.demo-readout-items').innerText();
    expect(axisA).toBe(axisC);
    await expect(root.locator('.demo-readout').filter({ hasText: /^a∠c/ })).toContainText('0.0°');
  });

  test('"Go to gimbal lock" reaches the lock for ZXZ at b = 0°, and the sequence menu works from the keyboard', async ({ page }) => {
    const root = await openDemo(page, 'gimbal-lock', 'alone', '?seq=ZXZ');
    await expect(status(root)).toHaveText(/^No gimbal lock/);
    await root.getByRole('button', { name: 'Go to gimbal lock' }).press('Enter');
    await expect(status(root)).toHaveText(/^Gimbal lock/);
    await expect(root.getByRole('slider', { name: /^b:/ })).toHaveValue('0');
    const seq = root.getByRole('combobox', { name: 'Euler sequence' });
    await seq.focus();
    await page.keyboard.press('ArrowDown');
    await expect(seq).not.toHaveValue('ZXZ');
    // Same orientation, another sequence: no longer at its lock.
    await expect(status(root)).not.toHaveText(/^Gimbal lock/);
    await root.getByRole('button', { name: 'Reset' }).press('Enter');
    await expect(status(root)).toHaveText(/^No gimbal lock/);
  });

  test('the quaternion copy turns with the arrow keys and a mouse drag, also at gimbal lock', async ({ page }) => {
    const root = await openDemo(page, 'gimbal-lock', 'alone', '?b=90');
    const q = root.locator('.demo-readout').filter({ hasText: /^q/ }).first();
    const before = await q.innerText();
    const view = root.getByRole('group', { name: /Quaternion-controlled aircraft/ });
    await view.focus();
    await page.keyboard.press('ArrowUp');
    await expect(q).not.toHaveText(before);
    const afterKey = await q.innerText();
    const box = (await view.boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 40, box.y + box.height / 2 + 10, { steps: 4 });
    await page.mouse.up();
    await expect(q).not.toHaveText(afterKey);
  });

  test('a bad deep link is ignored with a message, not an error', async ({ page }) => {
    const root = await openDemo(page, 'gimbal-lock', 'alone', '?seq=QQQ&b=abc');
    await expect(root.getByRole('note')).toContainText('seq="QQQ" is not one of');
    await expect(root.getByRole('combobox', { name: 'Euler sequence' })).toHaveValue('XYZ');
  });
});

/** Drags with one finger from (x, y) by (dx, dy) through Chromium's touch input (CDP), like a phone. */
async function touchDrag(page: Page, x: number, y: number, dx: number, dy: number): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  const point = (px: number, py: number) => [{ x: px, y: py, id: 1, radiusX: 4, radiusY: 4, force: 1 }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: point(x, y) });
  for (let i = 1; i <= 6; i++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: point(x + (dx * i) / 6, y + (dy * i) / 6) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
}

test.describe('touch', () => {
  test.use({ hasTouch: true, viewport: { width: 375, height: 740 } });

  test('a finger drags z on the complex plane', async ({ page }) => {
    const root = await openDemo(page, 'complex-plane', 'alone');
    const handle = root.locator('.cp-handle.cp-z');
    await handle.scrollIntoViewIfNeeded();
    const box = (await handle.boundingBox())!;
    await touchDrag(page, box.x + box.width / 2, box.y + box.height / 2, -50, -40);
    await expect(root.locator('.cp-row-z')).not.toContainText('1.000 + 0.500i');
  });

  test('a finger turns the quaternion copy of the gimbal demo', async ({ page }) => {
    const root = await openDemo(page, 'gimbal-lock', 'alone');
    const view = root.getByRole('group', { name: /Quaternion-controlled aircraft/ });
    await view.scrollIntoViewIfNeeded();
    const q = root.locator('.demo-readout').filter({ hasText: /^q/ }).first();
    const before = await q.innerText();
    const box = (await view.boundingBox())!;
    await touchDrag(page, box.x + box.width / 2, box.y + box.height / 2, 60, 20);
    await expect(q).not.toHaveText(before);
  });

  test('a finger moves a slider', async ({ page }) => {
    const root = await openDemo(page, 'rotate-point', 'alone');
    const slider = root.getByRole('slider', { name: 'Angle of q' });
    await slider.scrollIntoViewIfNeeded();
    const box = (await slider.boundingBox())!;
    await page.touchscreen.tap(box.x + 8, box.y + box.height / 2);
    await expect(slider).not.toHaveValue('90');
  });
});

test('with reduced motion, "Go to gimbal lock" jumps there at once', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  const root = await openDemo(page, 'gimbal-lock', 'alone');
  await settled(page, root);
  const before = await demoStats(page);
  await root.getByRole('button', { name: 'Go to gimbal lock' }).click();
  await expect(root.locator('.demo-status')).toHaveText(/^Gimbal lock/);
  await page.waitForTimeout(500);
  // One frame for the jump, maybe one more when the longer status text resizes the figure; the animation would take ~40.
  expect((await demoStats(page)).frames - before.frames, 'frames for the jump').toBeLessThanOrEqual(3);
});

test('embedded demos mount when scrolled near and the page never holds more than a few contexts', async ({ page }) => {
  await openRoute(page, '#/slide/62');
  await waitForVisibleDemos(page);
  const stats = await demoStats(page);
  expect(stats.liveContexts).toBeLessThanOrEqual(2);
});

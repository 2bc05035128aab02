/**
 * The gimbal-lock demo's behaviour (slide 62): the lock at the middle angle's limit (±90° for XYZ,
 * 0° for ZXZ), a and c turning about one axis there, the quaternion copy that never locks (keys, mouse,
 * finger), reduced motion, and the slide's demos mounting only when near.
 */
import type { Locator, Page } from '@playwright/test';
import { pageSharingTest as test, test as freshPageTest, expect, showRoute } from '../fixtures';
import { demoNumbers as numbers, demoStats, pictureSettled, waitForVisibleDemos } from '../demo-pixels';
import { openDemo, touchDrag } from './open-demo';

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
      // Page Down is a tenth of the range (18°): 90 → 54, then 9 steps of 1°.
      for (let i = 0; i < 2; i++) await page.keyboard.press('PageDown');
      await expect(b).toHaveValue('54');
      for (let i = 0; i < 9; i++) await page.keyboard.press('ArrowLeft');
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

  test('"Show a and c at the lock" goes to the lock, swings a then c, and both give the same orientation', async ({ page }) => {
    const root = await openDemo(page, 'gimbal-lock', 'alone', '?seq=XYZ&a=20&b=30&c=15');
    await expect(status(root)).toHaveText(/^No gimbal lock/);
    const slider = (name: string) => root.getByRole('slider', { name: new RegExp(`^${name}:`) });
    await root.getByRole('button', { name: 'Show a and c at the lock' }).press('Enter');
    await expect(slider('b')).toHaveValue('90');
    await expect(status(root)).toHaveText(/^Gimbal lock/);
    await expect(root.getByRole('button', { name: 'Stop' })).toHaveAttribute('aria-pressed', 'true');
    // a swings first (c stays), then c (a is back).
    await expect.poll(async () => Number(await slider('a').inputValue()), { message: 'a swings' }).toBeGreaterThan(25);
    await expect(slider('c')).toHaveValue('15');
    const verdict = root.locator('.demo-swing-verdict');
    await expect(verdict).toContainText('Now c');
    await expect.poll(async () => Number(await slider('c').inputValue()), { message: 'c swings' }).toBeGreaterThan(20);
    await expect(slider('a')).toHaveValue('20');
    await expect(verdict).toHaveText(/^The same orientation/, { timeout: 15_000 });
    await expect(root.getByRole('button', { name: 'Show a and c at the lock' })).toHaveAttribute('aria-pressed', 'false');
    const swingA = root.locator('.demo-swing .demo-readout').nth(0);
    const swingC = root.locator('.demo-swing .demo-readout').nth(1);
    await expect(swingA).toBeVisible();
    await expect(swingC).toBeVisible();
    await expect(swingA.locator('.demo-readout-title')).toHaveText('a 65°');
    await expect(swingC.locator('.demo-readout-title')).toHaveText('c 60°');
    expect(await swingA.locator('.demo-readout-items').innerText()).toBe(await swingC.locator('.demo-readout-items').innerText());
    // Back where it started, still locked; the rings keep their axis colours (no tint at the lock).
    await expect(slider('a')).toHaveValue('20');
    await expect(slider('c')).toHaveValue('15');
    await expect(status(root)).toHaveText(/^Gimbal lock/);
  });

  test('XYZ locked at b = −90°: c swings the opposite way to make the same move', async ({ page }) => {
    const root = await openDemo(page, 'gimbal-lock', 'alone', '?seq=XYZ&a=20&b=-90&c=15');
    await expect(status(root)).toHaveText(/^Gimbal lock/);
    await root.getByRole('button', { name: 'Show a and c at the lock' }).click();
    await expect(root.locator('.demo-swing-verdict')).toHaveText(/^The same orientation/, { timeout: 15_000 });
    await expect(root.locator('.demo-swing .demo-readout-title').nth(1)).toHaveText('c −30°');
  });

  test('the five readouts fold under "Numbers"', async ({ page }) => {
    const root = await openDemo(page, 'gimbal-lock', 'alone');
    const numbersBox = root.locator('details.demo-numbers');
    await expect(numbersBox).toHaveAttribute('open', '');
    await expect(numbersBox.locator('.demo-readout')).toHaveCount(5);
    await numbersBox.locator('summary').click();
    await expect(numbersBox.locator('.demo-readout').first()).toBeHidden();
    await expect(status(root)).toBeVisible();
  });

  test('a bad deep link is ignored with a message, not an error', async ({ page }) => {
    const root = await openDemo(page, 'gimbal-lock', 'alone', '?seq=QQQ&b=abc');
    await expect(root.getByRole('note')).toContainText('seq="QQQ" is not one of');
    await expect(root.getByRole('combobox', { name: 'Euler sequence' })).toHaveValue('XYZ');
  });
});
test.describe('touch', () => {
  freshPageTest.use({ hasTouch: true, viewport: { width: 375, height: 740 } });

  freshPageTest('a finger turns the quaternion copy of the gimbal demo', async ({ page }) => {
    const root = await openDemo(page, 'gimbal-lock', 'alone');
    const view = root.getByRole('group', { name: /Quaternion-controlled aircraft/ });
    await view.scrollIntoViewIfNeeded();
    const q = root.locator('.demo-readout').filter({ hasText: /^q/ }).first();
    const before = await q.innerText();
    const box = (await view.boundingBox())!;
    await touchDrag(page, box.x + box.width / 2, box.y + box.height / 2, 60, 20);
    await expect(q).not.toHaveText(before);
  });});

test('with reduced motion, "Go to gimbal lock" jumps there at once', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  const root = await openDemo(page, 'gimbal-lock', 'alone');
  await pictureSettled(root);
  const before = await demoStats(page);
  await root.getByRole('button', { name: 'Go to gimbal lock' }).click();
  await expect(root.locator('.demo-status')).toHaveText(/^Gimbal lock/);
  await page.waitForTimeout(500);
  // One frame for the jump, maybe one more when the longer status text resizes the figure; the animation would take ~40.
  expect((await demoStats(page)).frames - before.frames, 'frames for the jump').toBeLessThanOrEqual(3);
});
test('with reduced motion, "Show a and c at the lock" holds each pose instead of moving', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  const root = await openDemo(page, 'gimbal-lock', 'alone', '?seq=XYZ&a=20&b=90&c=15');
  const slider = (name: string) => root.getByRole('slider', { name: new RegExp(`^${name}:`) });
  // Every frame's values, read in the page (a poll from the test would miss a pose on a busy machine).
  const sliders = [await slider('a').elementHandle(), await slider('c').elementHandle()] as const;
  await page.evaluate(([a, c]) => {
    const seen = { a: [] as string[], c: [] as string[], stop: false };
    (window as unknown as { __swingSeen: typeof seen }).__swingSeen = seen;
    requestAnimationFrame(function record() {
      seen.a.push((a as HTMLInputElement).value);
      seen.c.push((c as HTMLInputElement).value);
      if (!seen.stop) requestAnimationFrame(record);
    });
  }, sliders);
  // The recorder stops however the wait ends: the page is shared with the worker's next tests.
  const stopRecording = () =>
    page.evaluate(() => {
      const s = (window as unknown as { __swingSeen: { a: string[]; c: string[]; stop: boolean } }).__swingSeen;
      s.stop = true;
      return { a: [...new Set(s.a)], c: [...new Set(s.c)] };
    });
  let seen: { a: string[]; c: string[] };
  try {
    await root.getByRole('button', { name: 'Show a and c at the lock' }).click();
    await expect(root.locator('.demo-swing-verdict')).toHaveText(/^The same orientation/, { timeout: 15_000 });
  } finally {
    seen = await stopRecording();
  }
  // Only the poses, no values in between, and both poses shown.
  expect(seen.a.every((v) => v === '20' || v === '65'), `a took ${seen.a}`).toBe(true);
  expect(seen.c.every((v) => v === '15' || v === '60'), `c took ${seen.c}`).toBe(true);
  expect(seen.a.includes('65') && seen.c.includes('60'), `a took ${seen.a}, c took ${seen.c}`).toBe(true);
  await page.emulateMedia({ reducedMotion: null });
});
test('embedded demos mount when scrolled near and the page never holds more than a few contexts', async ({ page }) => {
  await showRoute(page, '#/slide/62');
  await waitForVisibleDemos(page);
  const stats = await demoStats(page);
  expect(stats.liveContexts).toBeLessThanOrEqual(2);
});
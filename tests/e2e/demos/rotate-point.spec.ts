/**
 * The rotate-point demo's behaviour (slides 53–54): q·p is not a point but q·p·q̄ is, composing two
 * rotations in both orders, the axis menus, the deep link, and a finger on a slider.
 */
import type { Locator, Page } from '@playwright/test';
import { pageSharingTest as test, test as freshPageTest, expect, showRoute } from '../fixtures';
import { demoNumbers as numbers, demoStats, pictureSettled, waitForVisibleDemos } from '../demo-pixels';
import { openDemo, touchDrag } from './open-demo';

test.describe('rotate-point', () => {
  test('shows q·p (w ≠ 0, not a point) and q·p·q̄ (w = 0, the rotated point)', async ({ page }) => {
    const root = await openDemo(page, 'rotate-point', 'alone');
    await expect(root).toContainText('w = −0.3536 ≠ 0: q·p is not a point');
    const rotated = root.locator('.demo-readout').filter({ hasText: /^q·p·q̄/ });
    await expect(rotated).toContainText('x 0.0000 y 0.5000 z −1.0000 w 0.0000');
  });

  for (const [label, viewport] of [['desktop', { width: 1280, height: 800 }], ['phone', { width: 375, height: 812 }]] as const) {
    test(`${label}: the camera fits the content, not a ball around the origin (labels spread over the view, centred)`, async ({ page }) => {
      await page.setViewportSize(viewport);
      const root = await openDemo(page, 'rotate-point', 'alone');
      await pictureSettled(root);
      const view = root.locator('.demo-view');
      await expect(view).toHaveAttribute('data-label-rects', /axis of q/);
      const { w, h, rects } = await view.evaluate((v) => ({ w: v.clientWidth, h: v.clientHeight, rects: JSON.parse(v.dataset.labelRects ?? '[]') as { x: number; y: number; w: number; h: number }[] }));
      const left = Math.min(...rects.map((r) => r.x)), right = Math.max(...rects.map((r) => r.x + r.w));
      const top = Math.min(...rects.map((r) => r.y)), bottom = Math.max(...rects.map((r) => r.y + r.h));
      expect((right - left) / w, 'the labels span most of the width').toBeGreaterThan(0.6);
      if (w / h > 0.8) expect((bottom - top) / h, 'and most of the height of a squarish view').toBeGreaterThan(0.6);
      expect(Math.abs((top + bottom) / 2 - h / 2) / h, 'centred vertically').toBeLessThan(0.15);
      await page.setViewportSize({ width: 1280, height: 800 });
    });
  }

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
test.describe('touch', () => {
  freshPageTest.use({ hasTouch: true, viewport: { width: 375, height: 740 } });

  freshPageTest('a finger moves a slider', async ({ page }) => {
    const root = await openDemo(page, 'rotate-point', 'alone');
    const slider = root.getByRole('slider', { name: 'Angle of q' });
    await slider.scrollIntoViewIfNeeded();
    const box = (await slider.boundingBox())!;
    await page.touchscreen.tap(box.x + 8, box.y + box.height / 2);
    await expect(slider).not.toHaveValue('90');
  });});

/**
 * The complex-plane demo's behaviour (slide 43): angles add and magnitudes multiply, the conjugate
 * mirrors z, multiplying again and walking the circle, dragging z and c with the mouse, the keys and a
 * finger. What every demo shares (drawn, keyboard, phone, idle, freed) is in contract.spec.ts.
 */
import type { Locator, Page } from '@playwright/test';
import { pageSharingTest as test, test as freshPageTest, expect, showRoute } from '../fixtures';
import { demoNumbers as numbers, demoStats, pictureSettled, waitForVisibleDemos } from '../demo-pixels';
import { openDemo, touchDrag } from './open-demo';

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

  for (const [label, viewport] of [['desktop', { width: 1280, height: 800 }], ['phone', { width: 375, height: 812 }]] as const) {
    test(`${label}: the plane fits the figure and its content: grid to every edge, z·c inside even at |z·c| = 3.75`, async ({ page }) => {
      await page.setViewportSize(viewport);
      const root = await openDemo(page, 'complex-plane', 'alone', '?z=2,1.5&mag=1.5&angle=40');
      await expect(root).toContainText('2.500 × 1.500 = 3.750');
      const rects = await root.locator('.demo-view').evaluate((view) => {
        const box = (el: Element | null) => {
          const r = el!.getBoundingClientRect();
          return { left: r.left, top: r.top, right: r.right, bottom: r.bottom };
        };
        return { view: box(view), grid: box(view.querySelector('.cp-grid')), product: box(view.querySelector('.cp-dot.cp-p')), label: box(view.querySelector('.cp-label.cp-p')) };
      });
      const inside = (a: typeof rects.view, b: typeof rects.view) => a.left >= b.left - 0.5 && a.right <= b.right + 0.5 && a.top >= b.top - 0.5 && a.bottom <= b.bottom + 0.5;
      // No blank band: the grid reaches every edge of the picture.
      expect(rects.grid.left).toBeLessThanOrEqual(rects.view.left);
      expect(rects.grid.right).toBeGreaterThanOrEqual(rects.view.right);
      expect(rects.grid.top).toBeLessThanOrEqual(rects.view.top);
      expect(rects.grid.bottom).toBeGreaterThanOrEqual(rects.view.bottom);
      expect(inside(rects.product, rects.view), 'the z·c dot is inside the picture').toBe(true);
      expect(inside(rects.label, rects.view), 'the z·c label is inside the picture').toBe(true);
      await page.setViewportSize({ width: 1280, height: 800 });
    });
  }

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
test.describe('touch', () => {
  freshPageTest.use({ hasTouch: true, viewport: { width: 375, height: 740 } });

  freshPageTest('a finger drags z on the complex plane', async ({ page }) => {
    const root = await openDemo(page, 'complex-plane', 'alone');
    const handle = root.locator('.cp-handle.cp-z');
    await handle.scrollIntoViewIfNeeded();
    const box = (await handle.boundingBox())!;
    await touchDrag(page, box.x + box.width / 2, box.y + box.height / 2, -50, -40);
    await expect(root.locator('.cp-row-z')).not.toContainText('1.000 + 0.500i');
  });});

/**
 * The gizmos demo's behaviour (slides 69–71): dragging and keys on the view turn, move and scale the
 * model, every panel control from the keyboard, typed Euler angles, and each slide's starting gizmo.
 */
import type { Locator, Page } from '@playwright/test';
import { pageSharingTest as test, expect, showRoute } from '../fixtures';
import { pictureSettled } from '../demo-pixels';
import { demoRegion, expectNotBlank, expectPictureChanges, openDemo, picture, readoutTitled } from './open-demo';

test.describe('gizmos', () => {
  const region = (page: Page) => demoRegion(page, /Gizmos demo/);
  const qReadout = (root: Locator) => readoutTitled(root, 'q');
  const matrix = (root: Locator) => root.locator('.demo-matrix');

  test('alone: not blank; dragging the rotation gizmo changes picture, quaternion, Euler angles and matrix', async ({ page }) => {
    await showRoute(page, '#/demo/gizmos');
    const root = region(page);
    await pictureSettled(root);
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

  test('alone: q, Euler, axis-angle, position, scale and the matrix fold under "Numbers"; the gizmo buttons stay', async ({ page }) => {
    await showRoute(page, '#/demo/gizmos');
    const root = region(page);
    const numbersBox = root.locator('details.demo-numbers');
    await expect(numbersBox).toHaveAttribute('open', '');
    await expect(matrix(root)).toBeVisible();
    await numbersBox.locator('summary').press('Enter');
    await expect(matrix(root)).toBeHidden();
    await expect(qReadout(root)).toBeHidden();
    await expect(root.getByRole('group', { name: 'Gizmo', exact: true })).toBeVisible();
    await numbersBox.locator('summary').press('Enter');
    await expect(matrix(root)).toBeVisible();
  });

  test('alone: keyboard on the view switches gizmos and nudges rotation, position and scale', async ({ page }) => {
    await showRoute(page, '#/demo/gizmos?euler=YXZ');
    const root = region(page);
    await pictureSettled(root);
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
    await showRoute(page, '#/demo/gizmos');
    const root = region(page);
    await pictureSettled(root);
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
      const root = await openDemo(page, 'gizmos', slide);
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
/**
 * The slerp-nlerp demo's behaviour (slide 58): SLERP turns at constant speed and LERP loses length,
 * the negative pair and the shortest path, play, every control from the keyboard, embedded in 58.
 */
import type { Locator, Page } from '@playwright/test';
import { pageSharingTest as test, expect, showRoute } from '../fixtures';
import { pictureSettled } from '../demo-pixels';
import { demoRegion, expectNotBlank, expectPictureChanges, openDemo, picture, readoutTitled } from './open-demo';

test.describe('slerp-nlerp', () => {
  const region = (page: Page) => demoRegion(page, /LERP, NLERP and SLERP demo/);
  const methodLine = (root: Locator, i: number) => root.locator('.demo-method-line').nth(i);

  test('alone: not blank; t changes picture and readouts; SLERP turns linearly, LERP loses length', async ({ page }) => {
    await showRoute(page, '#/demo/slerp-nlerp?preset=wide&t=0');
    const root = region(page);
    await pictureSettled(root);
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

  test('alone: the NLERP/SLERP gap at the same t is drawn in the views, not only in numbers', async ({ page }) => {
    await showRoute(page, '#/demo/slerp-nlerp?preset=wide&t=0.35');
    const root = region(page);
    await pictureSettled(root);
    await expect(methodLine(root, 1)).toContainText('turned 54.3°');
    await expect(methodLine(root, 2)).toContainText('turned 59.5°');
    const views = root.locator('.demo-view');
    // Each view says how far it is from the other method, over the picture.
    await expect(views.nth(1).locator('.demo-gap-badge')).toHaveText('5.2° behind SLERP');
    await expect(views.nth(1).locator('.demo-gap-badge')).toBeVisible();
    await expect(views.nth(2).locator('.demo-gap-badge')).toHaveText('5.2° ahead of NLERP');
    await expect(views.nth(0).locator('.demo-gap-badge')).toHaveText('5.2° behind SLERP');
    // The ghost of the other method's nose is drawn visibly apart from this view's own nose.
    for (const i of [1, 2]) await expect.poll(async () => Number(await views.nth(i).getAttribute('data-gap-px')), { message: `view ${i}: the noses drawn apart` }).toBeGreaterThan(6);
    const before = await picture(root);
    // Half-way, NLERP meets SLERP: no gap, and the picture changes (the arc goes).
    const t = root.getByLabel('Interpolation t');
    await t.focus();
    await page.keyboard.press('PageUp'); // 0.45
    for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
    await expect(t).toHaveValue('0.5');
    await expect(views.nth(1).locator('.demo-gap-badge')).toHaveText('level with SLERP');
    await expect(views.nth(1)).toHaveAttribute('data-gap-px', '0');
    await expectPictureChanges(root, before);
    await expect(root.locator('.demo-description')).toContainText('NLERP is level with SLERP');
  });

  test('alone: the readouts sit in a "Numbers" disclosure (open at first) and the words behind "Describe"', async ({ page }) => {
    await showRoute(page, '#/demo/slerp-nlerp?preset=wide&t=0.35');
    const root = region(page);
    const numbersBox = root.locator('details.demo-numbers');
    await expect(numbersBox).toHaveAttribute('open', '');
    await expect(methodLine(root, 2)).toBeVisible();
    await numbersBox.locator('summary').press('Enter');
    await expect(numbersBox).not.toHaveAttribute('open');
    await expect(methodLine(root, 2)).toBeHidden();
    await expect(readoutTitled(root, 'Keys')).toBeHidden();
    // The plots and the controls stay.
    await expect(root.getByLabel('Interpolation t')).toBeVisible();
    await expect(root.locator('.plot').first()).toBeVisible();
    await numbersBox.locator('summary').press('Enter');
    await expect(methodLine(root, 2)).toBeVisible();
    const describe = root.getByRole('button', { name: 'Describe the picture' });
    await expect(root.locator('.demo-description')).toHaveClass(/is-collapsed/);
    await describe.press('Enter');
    await expect(describe).toHaveAttribute('aria-expanded', 'true');
    await expect(root.locator('.demo-description')).toBeVisible();
    await expect(root.locator('.demo-description')).toContainText('5.2° behind SLERP');
  });

  test('alone: the negative pair goes the long way without the shortest path', async ({ page }) => {
    await showRoute(page, '#/demo/slerp-nlerp?preset=negative&t=1');
    const root = region(page);
    await pictureSettled(root);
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
    await showRoute(page, '#/demo/slerp-nlerp?preset=quarter&t=0');
    const root = region(page);
    await pictureSettled(root);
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
    const root = await openDemo(page, 'slerp-nlerp', 58);
    await expectNotBlank(root);
    const before = await picture(root);
    const line = methodLine(root, 2);
    const text = await line.textContent();
    await root.getByLabel('Interpolation t').press('End');
    await expect(line).not.toHaveText(text!);
    await expectPictureChanges(root, before);
  });
});
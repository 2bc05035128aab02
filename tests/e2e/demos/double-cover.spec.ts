/**
 * The double-cover demo's behaviour (slide 56): 360° gives q = −q₀ and 720° q₀ again, every control
 * from the keyboard, the belt trick, and reduced motion (45° jumps).
 */
import type { Locator, Page } from '@playwright/test';
import { pageSharingTest as test, expect, showRoute } from '../fixtures';
import { pictureSettled } from '../demo-pixels';
import { demoRegion, expectNotBlank, expectPictureChanges, openDemo, picture, readoutTitled, valuesWhilePlaying } from './open-demo';

test.describe('double-cover', () => {
  const region = (page: Page) => demoRegion(page, /Double cover demo/);

  test('alone: not blank; the slider changes picture, readout and plot; 360° says q = −q₀, 720° q = q₀', async ({ page }) => {
    await showRoute(page, '#/demo/double-cover');
    const root = region(page);
    await pictureSettled(root);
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
    await showRoute(page, '#/demo/double-cover');
    const root = region(page);
    await pictureSettled(root);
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

    // Belt swing slider and the untangle button; the arrow keys on the view turn the camera.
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
    const view = root.getByRole('group', { name: /turn the view/ });
    const before2 = await picture(root);
    await view.focus();
    await page.keyboard.press('ArrowRight');
    await expect(view).toHaveAttribute('data-orbit', 'turned');
    await expectPictureChanges(root, before2);
  });

  test('at 360° a full twist remains however the belt is swung', async ({ page }) => {
    await showRoute(page, '#/demo/double-cover?alpha=360&untangle=100');
    const root = region(page);
    await pictureSettled(root);
    await expect(readoutTitled(root, 'Belt')).toContainText('360°');
    await expect(root.locator('.demo-description')).toContainText('a full twist always remains');
  });

  test('embedded in slide 56: renders and reports q = −q₀ at 360°', async ({ page }) => {
    const root = await openDemo(page, 'double-cover', 56);
    await expectNotBlank(root);
    const before = await picture(root);
    await root.getByRole('button', { name: 'Go to α = 360°' }).press('Enter');
    await expect(root.getByTestId('cover-status')).toHaveText(/^q = −q₀/);
    await expectPictureChanges(root, before);
  });
});
test.describe('reduced motion', () => {
  test('with reduced motion, double-cover plays in 45° jumps when asked and stops at 720°', async ({ page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await showRoute(page, '#/demo/double-cover');
    const root = page.getByRole('region', { name: /Double cover demo/ });
    const alpha = root.getByLabel('Turn α');
    await page.waitForTimeout(300);
    await expect(alpha).toHaveValue('0');
    await root.getByRole('button', { name: /^Play/ }).press('Enter');
    const seen = await valuesWhilePlaying(alpha, (v) => v === 720, 20_000);
    for (const v of seen) expect(v % 45, `α = ${v} is a 45° step`).toBe(0);
    await expect(root.getByRole('button', { name: 'Play again from 0°' })).toBeVisible();
  });});

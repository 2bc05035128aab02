/**
 * The hypersphere demo (slides 57–58): the projection and the model are drawn, the angle slider moves
 * the picture and the readouts, 360° reports q = −q₀ (= −1, at infinity), and every control works
 * from the keyboard; embedded in slides 57 and 58 it mounts and responds.
 */
import type { Locator, Page } from '@playwright/test';
import { pageSharingTest as test, expect, showRoute } from '../fixtures';
import { pictureSettled, pixelStats } from '../demo-pixels';
import { demoRegion, expectNotBlank, expectPictureChanges, openDemo, picture, valuesWhilePlaying } from './open-demo';

const region = (page: Page): Locator => demoRegion(page, /Hypersphere demo/);

/** The stage drew at least once and its frames have settled. */
async function drawn(root: Locator): Promise<void> {
  await expect(root.locator('.demo-figure')).toHaveAttribute('data-context', 'ok');
  await pictureSettled(root);
}

test.describe('hypersphere', () => {
  test('alone: both views drawn; the angle slider moves picture and readouts; 360° shows q = −q₀', async ({ page }) => {
    await showRoute(page, '#/demo/hypersphere');
    const root = region(page);
    await drawn(root);
    for (const view of await root.locator('.demo-view').all()) {
      const stats = await pixelStats(page, view, 0.8);
      expect(stats.distinct, 'each view shows many colours').toBeGreaterThan(30);
      expect(stats.black, 'the canvas drew').toBeLessThan(0.05);
    }
    const status = root.getByTestId('hypersphere-status');
    const q = root.locator('.hypersphere-q');
    const minus = root.locator('.hypersphere-minus');
    await expect(q).toContainText('0.866 j + 0.5');
    await expect(minus).toContainText('−0.866 j − 0.5');
    const before = await picture(root);

    const angle = root.getByLabel('Turn α');
    await angle.focus();
    await page.keyboard.press('ArrowRight');
    await expect(angle).toHaveValue('121');
    await expect(q).not.toContainText('0.866 j + 0.5');
    await expectPictureChanges(root, before);

    await angle.fill('360');
    await expect(status).toHaveText(/^q = −q₀ = −1/);
    await expect(status).toHaveAttribute('data-sign', '-1');
    await expect(q).toContainText('−1');
    await expect(minus).toContainText('1');
    await expect(root.locator('.hypersphere-badge').first()).toContainText('q = −1 is at infinity');
    await expect(root.locator('.demo-description')).toContainText('q = −q₀ = −1');
    await page.keyboard.press('End');
    await expect(status).toHaveText(/^q = q₀ = 1 again/);
  });

  test('alone: every control works from the keyboard', async ({ page }) => {
    await showRoute(page, '#/demo/hypersphere');
    const root = region(page);
    await drawn(root);
    const status = root.getByTestId('hypersphere-status');
    const angle = root.getByLabel('Turn α');
    const description = root.locator('.demo-description');

    // Jump buttons (Enter) and play/pause (Space).
    await root.getByRole('button', { name: 'Go to α = 360°' }).press('Enter');
    await expect(status).toHaveText(/^q = −q₀/);
    await root.getByRole('button', { name: 'Go to α = 720°' }).press('Enter');
    await expect(angle).toHaveValue('720');
    await root.getByRole('button', { name: 'Go to α = 0°' }).press('Enter');
    await expect(angle).toHaveValue('0');
    await expect(status).toHaveText(/^q = q₀ = 1: no turn yet/);
    await root.getByRole('button', { name: /^Play/ }).press('Space');
    await expect(root.getByRole('button', { name: 'Pause' })).toHaveAttribute('aria-pressed', 'true');
    await expect.poll(async () => Number(await angle.inputValue())).toBeGreaterThan(0);
    await root.getByRole('button', { name: 'Pause' }).press('Space');
    const paused = await angle.inputValue();
    await page.waitForTimeout(300);
    await expect(angle).toHaveValue(paused);

    // The axis: the readout of q changes component.
    await root.getByRole('button', { name: 'Go to α = 0°' }).press('Enter');
    await angle.focus();
    // Page Up is a tenth of the range (72°), then 18 steps of 1° make 90°.
    await page.keyboard.press('PageUp');
    await expect(angle).toHaveValue('72');
    for (let i = 0; i < 18; i++) await page.keyboard.press('ArrowRight');
    await expect(angle).toHaveValue('90');
    await expect(root.locator('.hypersphere-q')).toContainText('0.7071 j + 0.7071');
    const axis = root.getByLabel('Axis â');
    await axis.focus();
    await page.keyboard.press('ArrowDown');
    await expect(axis).toHaveValue('x');
    await expect(root.locator('.hypersphere-q')).toContainText('0.7071 i + 0.7071');

    // The keys and t: SLERP and NLERP share the ends and meet at t = ½.
    const gap = root.locator('.hypersphere-interpolation .demo-readout').nth(2);
    const t = root.getByLabel('Interpolation t');
    await t.focus();
    await page.keyboard.press('Home');
    await expect(gap).toContainText('meet here');
    await page.keyboard.press('End');
    await expect(gap).toContainText('meet here');
    // Five tenths of the range down from 1, then a step up and back with the arrows.
    for (let i = 0; i < 5; i++) await page.keyboard.press('PageDown');
    await page.keyboard.press('ArrowLeft');
    await expect(t).not.toHaveValue('0.5');
    await page.keyboard.press('ArrowRight');
    await expect(t).toHaveValue('0.5');
    await expect(gap).toContainText('meet here');
    await page.keyboard.press('PageDown');
    await expect(gap).toContainText('apart');
    const keys = root.getByLabel('Keys a, b');
    const slerpText = await root.locator('.method-slerp').textContent();
    await keys.focus();
    await page.keyboard.press('ArrowDown');
    await expect(keys).toHaveValue('quarter');
    await expect(root.locator('.method-slerp')).not.toHaveText(slerpText!);

    // The model shows SLERP at t, then q again.
    const model = root.getByLabel('The model shows');
    await model.focus();
    await page.keyboard.press('ArrowDown');
    await expect(model).toHaveValue('slerp');
    await expect(root.locator('.hypersphere-badge--model')).toContainText('SLERP');
    await expect(description).toContainText('The model shows SLERP at t');

    // Hiding the keys hides the interpolation and puts the model back on q.
    await keys.focus();
    await page.keyboard.press('End');
    await expect(keys).toHaveValue('none');
    await expect(root.locator('.hypersphere-interpolation')).toBeHidden();
    await expect(model).toHaveValue('q');

    // The arrow keys on the first view turn both cameras (the stage's orbit; orbit.spec.ts tests it fully).
    const before = await picture(root);
    const view = root.getByRole('group', { name: /turn the view/ });
    await view.focus();
    await page.keyboard.press('ArrowRight');
    await expect(root.locator('.demo-view[data-orbit="turned"]')).toHaveCount(2);
    await expectPictureChanges(root, before);

    // "Describe the picture" opens the text description.
    const describe = root.getByRole('button', { name: 'Describe the picture' });
    await describe.press('Enter');
    await expect(describe).toHaveAttribute('aria-expanded', 'true');
    await expect(description).toBeVisible();
  });

  test('a deep link sets the state', async ({ page }) => {
    await showRoute(page, '#/demo/hypersphere?angle=180&axis=z&keys=tilted&t=0.5&model=nlerp');
    const root = region(page);
    await drawn(root);
    await expect(root.getByTestId('hypersphere-status')).toHaveText(/half turn, on the unit sphere/);
    await expect(root.locator('.hypersphere-q')).toContainText('k');
    await expect(root.getByLabel('The model shows')).toHaveValue('nlerp');
    await expect(root.locator('.demo-description')).toContainText('At t = 0.5');
  });

  test('with reduced motion, play jumps by 45° and holds on 360°, where q = −q₀', async ({ page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await showRoute(page, '#/demo/hypersphere?angle=300&keys=none');
    const root = region(page);
    await drawn(root);
    const angle = root.getByLabel('Turn α');
    await root.getByRole('button', { name: /^Play/ }).press('Enter');
    const seen = await valuesWhilePlaying(angle, (v) => v >= 405, 15_000);
    expect([...seen].filter((v) => v !== 300 && v % 45 !== 0), 'only 45° steps').toEqual([]);
    expect(seen.has(360)).toBe(true);
    await root.getByRole('button', { name: 'Pause' }).press('Enter');
    await root.getByRole('button', { name: 'Go to α = 360°' }).press('Enter');
    await expect(root.getByTestId('hypersphere-status')).toHaveText(/^q = −q₀/);
  });

  test('embedded in slide 57: mounts, draws and responds', async ({ page }) => {
    const root = await openDemo(page, 'hypersphere', 57);
    await expectNotBlank(root);
    const before = await picture(root);
    await root.getByRole('button', { name: 'Go to α = 360°' }).press('Enter');
    await expect(root.getByTestId('hypersphere-status')).toHaveText(/^q = −q₀/);
    await expectPictureChanges(root, before);
  });

  test('embedded in slide 58 (the keys alone): mounts, draws and responds to t', async ({ page }) => {
    const root = await openDemo(page, 'hypersphere', 58);
    await expectNotBlank(root);
    const before = await picture(root);
    const slerp = await root.locator('.method-slerp').textContent();
    const t = root.getByRole('slider', { name: 'Interpolation t' });
    await t.focus();
    for (let i = 0; i < 10; i++) await page.keyboard.press('ArrowRight');
    await expect(root.locator('.method-slerp')).not.toHaveText(slerp!);
    await expectPictureChanges(root, before);
  });
});

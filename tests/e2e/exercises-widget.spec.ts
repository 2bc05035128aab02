/**
 * The exercise widget in the browser: answered right, and unreadable (a message, no attempt counted),
 * with real accessible names, KaTeX and a 3D preview; progress survives a reload; the orientation
 * exercise by keyboard; exercises embedded in slides. Each exercise's grading is in Vitest.
 */
import type { Locator, Page } from '@playwright/test';
import { test, expect, openRoute } from './fixtures';

const status = (page: Page): Locator => page.locator('.exercise-status[role="status"]');
const attempts = (page: Page): Locator => page.locator('.exercise-attempts');

async function open(page: Page, id: string): Promise<void> {
  await openRoute(page, `#/exercise/${id}`);
  await expect(page.getByRole('button', { name: 'Check' })).toBeVisible();
}

async function answer(page: Page, text: string, name: RegExp = /^Answer/): Promise<void> {
  await page.getByRole('textbox', { name }).fill(text);
  await page.getByRole('button', { name: 'Check' }).click();
}

test.beforeEach(async ({ page }) => {
  // Each test starts with no saved progress.
  await page.addInitScript(() => {
    if (!sessionStorage.getItem('cleared')) {
      localStorage.clear();
      sessionStorage.setItem('cleared', '1');
    }
  });
});

// The grading of each slide-59 exercise (right, wrong with its feedback, unreadable) runs in Vitest
// on the real widget and files: tests/unit/exercises/widget/shipped-exercises.test.ts. Here stays
// what needs the browser: accessible names, KaTeX and 3D previews, reloads, keyboard, slides, WebGL.
test('turnabout: unreadable input says what and where, marks the field, and counts no attempt', async ({ page }) => {
  await open(page, 'turnabout');
  await answer(page, '(j + 1');
  await expect(status(page)).toHaveText(/^Could not read Answer: the bracket "\(" at character 1 is never closed\./);
  await expect(status(page)).toContainText('Nothing was counted');
  await expect(attempts(page)).toHaveText('Attempts: 0 · Not solved yet');
  await expect(page.getByRole('textbox', { name: /^Answer/ })).toHaveAttribute('aria-invalid', 'true');
});

test('identity-other: the sandwich typed as the product restates the question (no attempt); its value makes three parts right', async ({ page }) => {
  await open(page, 'identity-other');
  await page.getByRole('radio', { name: 'No, there is another one' }).check();
  await page.getByRole('textbox', { name: /^Answer \(b\)/ }).fill('-1');
  await page.getByRole('textbox', { name: /^Answer \(c\)/ }).fill('(-1)*(x i + y j + z k)*conj(-1)');
  await page.getByRole('button', { name: 'Check' }).click();
  await expect(status(page)).toContainText('Write the result, not the expression');
  await expect(status(page)).toContainText('Nothing was counted');
  await page.getByRole('textbox', { name: /^Answer \(c\)/ }).fill('(x, y, z)');
  await page.getByRole('button', { name: 'Check' }).click();
  await expect(status(page)).toHaveText(/^Correct\. Every part is right\./);
});

test('left-90: Check pressed at once after typing and held past the preview delay still checks (the preview does not push the button away)', async ({ page }) => {
  await open(page, 'left-90');
  // The page's timers run on a paused clock, so the press comes before the preview's 250 ms delay
  // has run out however slow the machine is.
  await page.clock.install();
  await page.clock.pauseAt(Date.now() + 1000);
  await page.getByRole('textbox', { name: /^Answer/ }).fill('cos(45°) + sin(45°) j');
  // Press Check before the preview (with its 12 rem 3D view) has appeared, hold it past the delay,
  // release where the button was: as a quick student's mouse does.
  const box = (await page.getByRole('button', { name: 'Check' }).boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.clock.runFor(600);
  await expect(page.locator('.exercise-preview'), 'no preview while Check is held').toHaveText('');
  await page.mouse.up();
  await page.clock.runFor(100);
  await expect(status(page)).toHaveText(/^Correct\./);
  await expect(page.locator('.exercise-preview')).toContainText('x = 0, y = 0.707107, z = 0, w = 0.707107');
});

test('left-90: cos(45°) + sin(45°) j is right, and the preview shows it as a labelled quaternion and in 3D', async ({ page }) => {
  await open(page, 'left-90');
  await page.getByRole('textbox', { name: /^Answer/ }).fill('cos(45°) + sin(45°) j');
  const preview = page.locator('.exercise-preview');
  await expect(preview).toContainText('x = 0, y = 0.707107, z = 0, w = 0.707107');
  await expect(preview).toContainText('a rotation by 90° about +Y (a turn to the left)');
  await expect(preview.locator('.katex')).toBeVisible();
  await expect(page.locator('.exercise-figure canvas')).toBeVisible();
  await page.getByRole('button', { name: 'Check' }).click();
  await expect(status(page)).toHaveText(/^Correct\./);
  await expect(page.getByRole('link', { name: 'Verify it in the demo' })).toHaveAttribute('href', /#\/demo\/rotate-point/);
  await expect(page.getByRole('heading', { name: 'Worked solution' })).toBeVisible();
});

test('progress survives a reload, and the reset button forgets it', async ({ page }) => {
  await open(page, 'left-90');
  await answer(page, 'j');
  await answer(page, '(1 + j)/sqrt(2)');
  await expect(attempts(page)).toHaveText('Attempts: 2 · Solved');
  await page.reload();
  await expect(page.getByRole('button', { name: 'Check' })).toBeVisible();
  await expect(attempts(page)).toHaveText('Attempts: 2 · Solved');
  await expect(page.getByRole('button', { name: 'Show the worked solution' })).toBeVisible();
  await page.getByRole('button', { name: 'Reset progress' }).click();
  await expect(attempts(page)).toHaveText('Attempts: 0 · Not solved yet');
  await page.reload();
  await expect(attempts(page)).toHaveText('Attempts: 0 · Not solved yet');
});

test('corrupted or unavailable storage never breaks the page, and says progress could not be saved', async ({ page }) => {
  await page.addInitScript(() => {
    localStorage.setItem('rotations:exercise:left-90', '{not json');
    Storage.prototype.setItem = () => {
      throw new DOMException('full', 'QuotaExceededError');
    };
  });
  await open(page, 'left-90');
  await expect(page.locator('.exercise-storage-note')).toContainText('could not be saved');
  await answer(page, '(1 + j)/sqrt(2)');
  await expect(status(page)).toHaveText(/^Correct\./);
  await expect(attempts(page)).toHaveText('Attempts: 1 · Solved');
  await expect(page.locator('.exercise-storage-note')).toContainText('storage is full');
});

test('the orientation exercise can be solved with the keyboard alone', async ({ page }) => {
  await open(page, 'match-orientation');
  await expect(page.locator('.exercise-figure canvas')).toBeVisible();
  const turnLeft = page.getByRole('button', { name: 'Y +5°: turn +5° about the Y axis' });
  await turnLeft.focus();
  // 120° to the left about +Y is 24 steps of 5°.
  for (let i = 0; i < 24; i++) await page.keyboard.press('Enter');
  await expect(page.getByTestId('orientation-readout')).toHaveText('Model rotation: x = 0, y = 0.866025, z = 0, w = 0.5');
  // Tab to Check and press it with the keyboard too.
  await page.getByRole('button', { name: 'Check' }).focus();
  await page.keyboard.press('Enter');
  await expect(status(page)).toHaveText(/^Correct\./);
});

test('the orientation view turns about the world axes with the keys: ← left about up, Shift for 30°, the target in four presses', async ({ page }) => {
  await open(page, 'match-orientation');
  const readout = page.getByTestId('orientation-readout');
  const view = page.getByRole('group', { name: /Aircraft to turn/ });
  await expect(page.locator('.exercise-figure canvas')).toBeVisible();
  await view.focus();
  // ← is a turn to the left about world up (+Y): 10°, so y = sin 5°, w = cos 5°, nothing about X or Z.
  await page.keyboard.press('ArrowLeft');
  await expect(readout).toHaveText(/^Model rotation: x = 0, y = 0\.0871\d*, z = 0, w = 0\.9961\d*$/);
  // → turns back.
  await page.keyboard.press('ArrowRight');
  await expect(readout).toHaveText('Model rotation: x = 0, y = 0, z = 0, w = 1');
  // ↑ about world X (the nose up: a negative turn about +X).
  await page.keyboard.press('ArrowUp');
  await expect(readout).toHaveText(/^Model rotation: x = -0\.0871\d*, y = 0, z = 0, w = 0\.9961\d*$/);
  await page.keyboard.press('ArrowDown');
  await expect(readout).toHaveText('Model rotation: x = 0, y = 0, z = 0, w = 1');
  // Shift: 30° a press; the ghost, 120° to the left, is four presses away.
  for (let i = 0; i < 4; i++) await page.keyboard.press('Shift+ArrowLeft');
  await expect(readout).toHaveText('Model rotation: x = 0, y = 0.866025, z = 0, w = 0.5');
  await page.getByRole('button', { name: 'Check' }).click();
  await expect(status(page)).toHaveText(/^Correct\./);
});

test('a wrong turn of the orientation view gets feedback', async ({ page }) => {
  await open(page, 'match-orientation');
  const view = page.getByRole('group', { name: /Aircraft to turn/ });
  await view.focus();
  await page.keyboard.press('ArrowLeft');
  await expect(page.getByTestId('orientation-readout')).not.toHaveText('Model rotation: x = 0, y = 0, z = 0, w = 1');
  await page.getByRole('button', { name: 'Back to the start' }).click();
  for (let i = 0; i < 24; i++) await page.getByRole('button', { name: 'Y −5°: turn −5° about the Y axis' }).click();
  await page.getByRole('button', { name: 'Check' }).click();
  await expect(status(page)).toHaveText(/^Not yet\./);
  await expect(status(page)).toContainText('to the right');
});

test('an exercise embedded in slide 59 loads its widget when visible', async ({ page }) => {
  await openRoute(page, '#/slide/59');
  const embedded = page.locator('rotation-exercise').first();
  await page.locator('details.slide-exercise > summary').first().click();
  await embedded.scrollIntoViewIfNeeded();
  await expect(embedded.getByRole('button', { name: 'Check' })).toBeVisible();
  await expect(embedded.getByRole('textbox', { name: /Answer/ }).first()).toBeVisible();
});

test('leaving an exercise page frees its WebGL contexts', async ({ page }) => {
  await open(page, 'match-orientation');
  await expect(page.locator('.exercise-figure canvas')).toBeVisible();
  await expect.poll(() => page.evaluate(() => window.__demoStats?.liveContexts ?? 0)).toBe(1);
  await openRoute(page, '#/exercises');
  await expect.poll(() => page.evaluate(() => window.__demoStats?.liveContexts ?? -1)).toBe(0);
});

test('a seed in the route picks the variant, and stays after reload', async ({ page }) => {
  await openRoute(page, '#/exercise/left-turn?seed=7');
  await expect(page.locator('.exercise')).toHaveAttribute('data-seed', '7');
  const question = page.locator('.exercise-prompt > p').first();
  const text = (await question.textContent()) ?? '';
  expect(text).toMatch(/\d+°/);
  await page.reload();
  await expect(question).toHaveText(text);
  await expect(page.locator('.exercise')).toHaveAttribute('data-seed', '7');
});

test('on slide 59 a 3D preview holds a WebGL context only while it is on screen', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 700 });
  await openRoute(page, '#/slide/59');
  const first = page.locator('rotation-exercise[name="turnabout"]');
  const title = page.locator('details:has(rotation-exercise[name="turnabout"]) > summary');
  await title.click();
  await first.scrollIntoViewIfNeeded();
  await first.getByRole('textbox', { name: /Answer/ }).fill('j');
  await expect(first.locator('.exercise-figure canvas')).toBeVisible({ timeout: 30_000 });
  const live = () => page.evaluate(() => window.__demoStats?.liveContexts ?? 0);
  await expect.poll(live).toBe(1);
  // Closing the exercise takes the preview off screen, as scrolling away does.
  await title.click();
  await expect.poll(live).toBe(0);
  await title.click();
  await expect(first.locator('.exercise-figure canvas')).toBeVisible();
  await expect.poll(live).toBe(1);
});

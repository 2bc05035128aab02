/**
 * The exercise widget in the browser: every slide-59 exercise answered right (including −q and an
 * unexpanded product), wrong (the feedback that names the mistake is visible), and unreadable (a
 * message, no attempt counted); progress survives a reload; the orientation exercise by keyboard.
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

test.describe('turnabout', () => {
  test('−j is accepted as the same rotation, with a note on the double cover', async ({ page }) => {
    await open(page, 'turnabout');
    await answer(page, '-j');
    await expect(status(page)).toHaveText(/^Correct\./);
    await expect(status(page)).toContainText('double cover');
    await expect(page.getByRole('heading', { name: 'Worked solution' })).toBeVisible();
    await expect(attempts(page)).toHaveText('Attempts: 1 · Solved');
  });

  test('the identity is named as the identity, the full-angle slip as such', async ({ page }) => {
    await open(page, 'turnabout');
    await answer(page, '1');
    await expect(status(page)).toHaveText(/^Not yet\./);
    await expect(status(page)).toContainText('That is the identity rotation');
    await expect(status(page)).toContainText('twice the asked angle');
    await expect(page.getByRole('heading', { name: 'Worked solution' })).toBeHidden();
  });

  test('unreadable input says what and where, and counts no attempt', async ({ page }) => {
    await open(page, 'turnabout');
    await answer(page, '(j + 1');
    await expect(status(page)).toHaveText(/^Could not read Answer: the bracket "\(" at character 1 is never closed\./);
    await expect(status(page)).toContainText('Nothing was counted');
    await expect(attempts(page)).toHaveText('Attempts: 0 · Not solved yet');
    await expect(page.getByRole('textbox', { name: /^Answer/ })).toHaveAttribute('aria-invalid', 'true');
  });
});

test.describe('turnabout-apply', () => {
  test('the unexpanded product j·p·conj(j) is right', async ({ page }) => {
    await open(page, 'turnabout-apply');
    await answer(page, 'j*(x i + y j + z k)*conj(j)');
    await expect(status(page)).toHaveText(/^Correct\./);
  });

  test('q·p instead of q·p·q̄ is named', async ({ page }) => {
    await open(page, 'turnabout-apply');
    await answer(page, 'j*(x i + y j + z k)');
    await expect(status(page)).toHaveText(/^Not yet\./);
    await expect(status(page)).toContainText('That is q·p');
    await expect(status(page)).toContainText('q·p·q̄');
  });

  test('a name the exercise does not know is unreadable', async ({ page }) => {
    await open(page, 'turnabout-apply');
    await answer(page, '(-x, y, -w)');
    await expect(status(page)).toHaveText(/^Could not read Answer: unknown name "w" at character 10/);
    await expect(attempts(page)).toHaveText('Attempts: 0 · Not solved yet');
  });
});

test.describe('identity', () => {
  test('−1 is right too', async ({ page }) => {
    await open(page, 'identity');
    await answer(page, '-1');
    await expect(status(page)).toHaveText(/^Correct\./);
  });

  test("the exercise's own feedback for j", async ({ page }) => {
    await open(page, 'identity');
    await answer(page, 'j');
    await expect(status(page)).toHaveText(/^Not yet\./);
    await expect(status(page)).toContainText('is the turnabout of the first exercise');
  });

  test('unreadable', async ({ page }) => {
    await open(page, 'identity');
    await answer(page, '1 +* 2');
    await expect(status(page)).toHaveText(/^Could not read Answer: unexpected "\*" at character 4/);
    await expect(attempts(page)).toHaveText('Attempts: 0 · Not solved yet');
  });
});

test.describe('identity-other', () => {
  test('three parts right: choice, −1, and the sandwich typed as a product', async ({ page }) => {
    await open(page, 'identity-other');
    await page.getByRole('radio', { name: 'No, there is another one' }).check();
    await page.getByRole('textbox', { name: /^Answer \(b\)/ }).fill('-1');
    await page.getByRole('textbox', { name: /^Answer \(c\)/ }).fill('(-1)*(x i + y j + z k)*conj(-1)');
    await page.getByRole('button', { name: 'Check' }).click();
    await expect(status(page)).toHaveText(/^Correct\. Every part is right\./);
  });

  test('1 gets "that is the one you already found"', async ({ page }) => {
    await open(page, 'identity-other');
    await page.getByRole('radio', { name: 'No, there is another one' }).check();
    await page.getByRole('textbox', { name: /^Answer \(b\)/ }).fill('1');
    await page.getByRole('textbox', { name: /^Answer \(c\)/ }).fill('(x, y, z)');
    await page.getByRole('button', { name: 'Check' }).click();
    await expect(status(page)).toHaveText(/^Not yet\. 2 of 3 parts are right\./);
    await expect(status(page)).toContainText('That is the one you already found');
  });

  test('an empty part is unreadable and counts nothing', async ({ page }) => {
    await open(page, 'identity-other');
    await page.getByRole('radio', { name: 'No, there is another one' }).check();
    await page.getByRole('textbox', { name: /^Answer \(b\)/ }).fill('-1');
    await page.getByRole('button', { name: 'Check' }).click();
    await expect(status(page)).toHaveText(/^Could not read Answer \(c\).*: the answer is empty/);
    await expect(attempts(page)).toHaveText('Attempts: 0 · Not solved yet');
  });
});

test.describe('left-90', () => {
  test('cos(45°) + sin(45°) j is right, and the preview shows it as a labelled quaternion and in 3D', async ({ page }) => {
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
  });

  test('turned right instead of left, and not normalized', async ({ page }) => {
    await open(page, 'left-90');
    await answer(page, '(1 - j)/sqrt(2)');
    await expect(status(page)).toHaveText(/^Not yet\./);
    await expect(status(page)).toContainText('This turns right instead of left');
    await answer(page, '1 + j');
    await expect(status(page)).toContainText('Right direction, but |q| = 1.4142');
    await expect(attempts(page)).toHaveText('Attempts: 2 · Not solved yet');
  });

  test('unreadable input shows its message in the live preview too', async ({ page }) => {
    await open(page, 'left-90');
    await page.getByRole('textbox', { name: /^Answer/ }).fill('sqrt(2 + j');
    await expect(page.locator('.exercise-preview')).toContainText('Cannot read this yet: the bracket "(" at character 5 is never closed.');
    await page.getByRole('button', { name: 'Check' }).click();
    await expect(status(page)).toHaveText(/^Could not read Answer/);
    await expect(attempts(page)).toHaveText('Attempts: 0 · Not solved yet');
  });

  test('hints come one at a time', async ({ page }) => {
    await open(page, 'left-90');
    const hint = page.getByRole('button', { name: /^Show a hint/ });
    await expect(hint).toHaveText('Show a hint (1 of 2)');
    await hint.click();
    await expect(page.locator('.exercise-hint')).toHaveCount(1);
    await expect(hint).toHaveText('Show a hint (2 of 2)');
    await hint.click();
    await expect(page.locator('.exercise-hint')).toHaveCount(2);
    await expect(page.getByRole('button', { name: 'No more hints' })).toBeDisabled();
  });
});

test.describe('left-45', () => {
  test('interpolating and normalizing is right', async ({ page }) => {
    await open(page, 'left-45');
    await answer(page, 'normalize(1 + (1 + j)/sqrt(2))');
    await expect(status(page)).toHaveText(/^Correct\./);
  });

  test('interpolating towards the turnabout gets the exercise feedback; sin(22.5) gets the degrees rule', async ({ page }) => {
    await open(page, 'left-45');
    await answer(page, '(1 + j)/2');
    await expect(status(page)).toHaveText(/^Not yet\./);
    await expect(status(page)).toContainText('is the turnabout');
    await answer(page, 'cos(22.5) + sin(22.5) j');
    await expect(status(page)).toContainText('read their argument in radians');
  });

  test('unreadable', async ({ page }) => {
    await open(page, 'left-45');
    await answer(page, 'cos(22.5°) + sine(22.5°) j');
    await expect(status(page)).toHaveText(/^Could not read Answer: unknown name "sine" at character 14: did you mean sin/);
    await expect(attempts(page)).toHaveText('Attempts: 0 · Not solved yet');
  });
});

test.describe('left-45-nlerp', () => {
  test('the right choice, then the explanation compared with the model answer', async ({ page }) => {
    await open(page, 'left-45-nlerp');
    await page.getByRole('radio', { name: /NLERP is enough, because at/ }).check();
    await page.getByRole('textbox', { name: /^Answer \(b\)/ }).fill('The midpoint is symmetric, so normalizing it gives the arc midpoint.');
    await page.getByRole('button', { name: 'Check' }).click();
    await expect(status(page)).toHaveText(/^Correct\./);
    await expect(page.getByRole('heading', { name: 'Model answer' })).toBeVisible();
    await page.getByRole('button', { name: 'Yes, I had the main point' }).click();
    await expect(page.getByText('Marked as understood.')).toBeVisible();
  });

  test('a wrong choice gets its own feedback', async ({ page }) => {
    await open(page, 'left-45-nlerp');
    await page.getByRole('radio', { name: /always give the same result/ }).check();
    await page.getByRole('button', { name: 'Check' }).click();
    await expect(status(page)).toHaveText(/^Not yet\./);
    await expect(status(page)).toContainText('varying speed');
  });

  test('no choice made is unreadable, not wrong', async ({ page }) => {
    await open(page, 'left-45-nlerp');
    await page.getByRole('button', { name: 'Check' }).click();
    await expect(status(page)).toHaveText(/^Could not read Answer \(a\).*: choose one of the options first/);
    await expect(attempts(page)).toHaveText('Attempts: 0 · Not solved yet');
  });
});

test.describe('left-45-verify', () => {
  test('the three numbers, exact or rounded within the tolerance', async ({ page }) => {
    await open(page, 'left-45-verify');
    await page.getByRole('textbox', { name: /^Answer \(a\)/ }).fill('45/2');
    await page.getByRole('textbox', { name: /^Answer \(b\)/ }).fill('0.92388');
    await page.getByRole('textbox', { name: /^Answer \(c\)/ }).fill('sin(pi/8)');
    await page.getByRole('button', { name: 'Check' }).click();
    await expect(status(page)).toHaveText(/^Correct\. Every part is right\./);
  });

  test('the full angle is named', async ({ page }) => {
    await open(page, 'left-45-verify');
    await page.getByRole('textbox', { name: /^Answer \(a\)/ }).fill('45');
    await page.getByRole('textbox', { name: /^Answer \(b\)/ }).fill('cos(22.5°)');
    await page.getByRole('textbox', { name: /^Answer \(c\)/ }).fill('sin(22.5°)');
    await page.getByRole('button', { name: 'Check' }).click();
    await expect(status(page)).toHaveText(/^Not yet\. 2 of 3 parts are right\./);
    await expect(status(page)).toContainText('uses half the angle');
  });

  test('unreadable', async ({ page }) => {
    await open(page, 'left-45-verify');
    await page.getByRole('textbox', { name: /^Answer \(a\)/ }).fill('22,5');
    await page.getByRole('textbox', { name: /^Answer \(b\)/ }).fill('cos(22.5°)');
    await page.getByRole('textbox', { name: /^Answer \(c\)/ }).fill('sin(22.5°)');
    await page.getByRole('button', { name: 'Check' }).click();
    await expect(status(page)).toHaveText(/^Could not read Answer \(a\).*: unexpected "," at character 3/);
    await expect(attempts(page)).toHaveText('Attempts: 0 · Not solved yet');
  });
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

test('the orientation view turns with the arrow keys and a wrong turn gets feedback', async ({ page }) => {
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

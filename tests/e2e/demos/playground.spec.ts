import { pageSharingTest as test, test as freshPageTest, expect, openRoute, showRoute } from '../fixtures';
import type { Locator, Page } from '@playwright/test';
import { axeViolations } from '../axe';

// The representations playground: one rotation, every field, the model, the URL, the engines.

const S = '0.7071';

function field(page: Page, id: string): Locator {
  return page.locator(`fieldset[data-field="${id}"]`);
}

async function values(page: Page, id: string): Promise<string[]> {
  return field(page, id).locator('input').evaluateAll((inputs) => inputs.map((i) => (i as HTMLInputElement).value));
}

/** The quaternion the 3D model was last drawn with (x, y, z, w), up to sign. */
async function modelQuaternion(page: Page): Promise<number[]> {
  const text = await page.locator('.demo-figure').getAttribute('data-model-quaternion');
  const q = (text ?? '').split(',').map(Number);
  const flip = q[3]! < 0 || (q[3] === 0 && q.find((v) => v !== 0)! < 0) ? -1 : 1;
  return q.map((v) => +(v * flip).toFixed(4) + 0);
}

/** Every field and the model show the 90° left turn (+90° about +Y), except `except` (the one typed in). */
async function expectLeftTurnEverywhere(page: Page, except: string): Promise<void> {
  const expected: Record<string, string[]> = {
    algebraic: [`${S} j + ${S}`],
    components: ['0', S, '0', S],
    axisAngle: ['0', '1', '0', '90'],
    rotationVector: ['0', '1.5708', '0'],
    euler: ['0', '90', '0'],
    matrix: ['0', '0', '1', '0', '1', '0', '-1', '0', '0'],
    rpy: ['90', '0', '0'],
  };
  for (const [id, want] of Object.entries(expected)) {
    if (id === except) continue;
    await expect.poll(() => values(page, id), { message: `field ${id} after typing in ${except}` }).toEqual(want);
  }
  await expect.poll(() => modelQuaternion(page)).toEqual([0, 0.7071, 0, 0.7071]);
}

async function typeInto(page: Page, id: string, texts: string[]): Promise<void> {
  const inputs = field(page, id).locator('input');
  for (let i = 0; i < texts.length; i++) await inputs.nth(i).fill(texts[i]!);
}

test.describe('typing in each field updates every other field and the model', () => {
  const cases: [string, string[]][] = [
    ['algebraic', ['(√2/2)(j + 1)']],
    ['components', ['0', '1', '0', '1']],
    ['axisAngle', ['0', '1', '0', '90']],
    ['rotationVector', ['0', 'pi/2', '0']],
    ['euler', ['0', '90', '0']],
    ['matrix', ['0', '0', '1', '0', '1', '0', '-1', '0', '0']],
    ['rpy', ['90', '0', '0']],
  ];
  for (const [id, texts] of cases) {
    test(`${id}`, async ({ page }) => {
      await showRoute(page, '#/demo/playground?q=0,0,0,1');
      await expect(field(page, 'components').locator('input').nth(3)).toHaveValue('1');
      await typeInto(page, id, texts);
      await expectLeftTurnEverywhere(page, id);
      // The edited field has no error left.
      await expect(field(page, id).locator('[aria-invalid="true"]')).toHaveCount(0);
    });
  }
});

test('invalid input is marked in its field, with a message, and changes nothing else', async ({ page }) => {
  await showRoute(page, '#/demo/playground?q=0,0.70710678,0,0.70710678');
  await expect.poll(() => values(page, 'rpy')).toEqual(['90', '0', '0']);
  const before = await values(page, 'matrix');
  const url = page.url();
  const box = field(page, 'components').locator('input').nth(1);
  await box.fill('abc');
  await expect(box).toHaveAttribute('aria-invalid', 'true');
  const messageId = await box.getAttribute('aria-describedby');
  const message = page.locator(`#${messageId}`);
  await expect(message).toBeVisible();
  await expect(message).toContainText('y (j): "abc" is not a number');
  expect(await values(page, 'matrix')).toEqual(before);
  expect(await modelQuaternion(page)).toEqual([0, 0.7071, 0, 0.7071]);
  expect(page.url()).toBe(url);

  // A reflection in the matrix field: named, its boxes marked, nothing else changes.
  await typeInto(page, 'matrix', ['1', '0', '0', '0', '1', '0', '0', '0', '-1']);
  await expect(field(page, 'matrix')).toContainText('this matrix mirrors (a reflection)');
  await expect(field(page, 'matrix').locator('[aria-invalid="true"]')).toHaveCount(9);
  expect(await values(page, 'rpy')).toEqual(['90', '0', '0']);

  // Fixing the box clears the mark.
  await box.fill('1');
  await expect(box).not.toHaveAttribute('aria-invalid', 'true');
});

freshPageTest('the URL restores the state, and follows edits without adding history entries', async ({ page }) => {
  await openRoute(page, '#/demo/playground?q=0,1,0,0&seq=ZXZ&digits=2');
  await expect.poll(() => values(page, 'components')).toEqual(['0', '1', '0', '0']);
  await expect(field(page, 'euler').locator('select')).toHaveValue('ZXZ');
  await expect(page.locator('.demo-controls select')).toHaveValue('2');
  const length = await page.evaluate(() => history.length);
  await typeInto(page, 'rpy', ['90', '0', '0']);
  await expect(page).toHaveURL(/#\/demo\/playground\?q=0,0\.70710678,0,0\.70710678&seq=ZXZ&digits=2$/);
  await typeInto(page, 'rpy', ['45', '0', '0']);
  await expect(page).toHaveURL(/q=0,0\.38268343,0,0\.92387953/);
  expect(await page.evaluate(() => history.length)).toBe(length);

  // Reload: the same rotation again.
  await page.reload();
  await page.locator('main#main').waitFor();
  await expect.poll(() => values(page, 'rpy')).toEqual(['45', '0', '0']);
});

test('a bad link says what it could not read and shows a rotation anyway', async ({ page }) => {
  await showRoute(page, '#/demo/playground?q=1,2,3');
  await expect(page.getByRole('note').filter({ hasText: 'Ignored in the link' })).toContainText('is not four numbers x,y,z,w');
  await expect(field(page, 'rpy').locator('input').first()).toHaveValue('30');
});

test('at gimbal lock the Euler field shows the family of angles and the one chosen', async ({ page }) => {
  await showRoute(page, '#/demo/playground?q=0,0.70710678,0,0.70710678');
  const note = field(page, 'euler').locator('.pg-gimbal');
  await expect(note).toBeVisible();
  await expect(note).toContainText('A whole family of angles gives this rotation');
  await expect(note).toContainText('toEuler chose (0°, 90°, 0°)');
  // Another member of the family: the same rotation; the typed angles stay and are named.
  await typeInto(page, 'euler', ['30', '90', '-30']);
  await expect(note).toContainText('You typed (30°, 90°, -30°): also a member of the family');
  expect(await values(page, 'components')).toEqual(['0', S, '0', S]);
});

freshPageTest.describe('engine panel', () => {
  freshPageTest.use({ permissions: ['clipboard-read', 'clipboard-write'] });

  freshPageTest('copy buttons put the shown line on the clipboard', async ({ page }) => {
    await openRoute(page, '#/demo/playground?q=0,0.70710678,0,0.70710678');
    const checks: [string, string, string][] = [
      ['unity', 'Quaternion.Euler (degrees; z, then x, then y)', 'transform.rotation = Quaternion.Euler(0, -90, 0);'],
      ['unreal', 'FRotator(Pitch, Yaw, Roll), degrees', 'Actor->SetActorRotation(FRotator(0.0, -90.0, 0.0));'],
      ['opengl', 'glRotatef(angle°, x, y, z) (fixed-function)', 'glRotatef(90.0f, 0.0f, 1.0f, 0.0f);'],
      ['gltf', 'node "rotation": [x, y, z, w]', '"rotation": [0, 0.7071, 0, 0.7071]'],
      ['wfirst', 'Eigen: Quaterniond(w, x, y, z)', 'Eigen::Quaterniond q(0.7071, 0.0, 0.7071, 0.0);'],
      ['three', 'Quaternion', 'object.quaternion.set(0, 0.7071, 0, 0.7071);'],
    ];
    for (const [engine, label, text] of checks) {
      const card = page.locator(`[data-engine="${engine}"]`);
      await card.getByRole('button', { name: `Copy: ${label}`, exact: true }).click();
      await expect(card.getByRole('status')).toHaveText(`Copied: ${label}.`);
      expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(text);
    }
  });

  freshPageTest('a refused clipboard gets a message instead of silence', async ({ page }) => {
    await openRoute(page, '#/demo/playground');
    await page.evaluate(() => {
      navigator.clipboard.writeText = () => Promise.reject(new DOMException('denied', 'NotAllowedError'));
    });
    const card = page.locator('[data-engine="unity"]');
    await card.getByRole('button', { name: /^Copy:/ }).first().click();
    await expect(card.getByRole('status')).toContainText('Could not copy');
  });

  freshPageTest('paste from engine reads a line back into every field', async ({ page }) => {
    await openRoute(page, '#/demo/playground?q=0,0,0,1');
    const area = page.getByLabel('A line of code or printed output');
    await area.fill('transform.rotation = Quaternion.Euler(0, -90, 0);');
    await page.getByRole('button', { name: 'Read', exact: true }).click();
    await expect(page.locator('.pg-paste-box')).toContainText('Read as Unity');
    await expectLeftTurnEverywhere(page, '');

    await area.fill('0, 1, 0, 0');
    await page.getByRole('button', { name: 'Read', exact: true }).click();
    await expect(area).toHaveAttribute('aria-invalid', 'true');
    await expect(page.locator('.pg-paste-box')).toContainText('Bare numbers do not say where they come from');
    expect(await values(page, 'rpy')).toEqual(['90', '0', '0']);

    await page.getByLabel('Read as').selectOption('wfirst');
    await page.getByRole('button', { name: 'Read', exact: true }).click();
    await expect(area).not.toHaveAttribute('aria-invalid', 'true');
    // w first: (w, x, y, z) = (0, 1, 0, 0) is i, a half turn about X.
    await expect.poll(() => values(page, 'components')).toEqual(['1', '0', '0', '0']);
  });
});

test('dragging the model turns the rotation, and the fields follow', async ({ page }) => {
  await showRoute(page, '#/demo/playground?q=0,0,0,1');
  const view = page.locator('.demo-view').first();
  await view.focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => values(page, 'components')).not.toEqual(['0', '0', '0', '1']);
  const q = await modelQuaternion(page);
  const shown = (await values(page, 'components')).map(Number);
  const sign = Math.sign(shown[3]!) || 1;
  expect(shown.map((v) => +(v * sign).toFixed(3))).toEqual(q.map((v) => +v.toFixed(3)));
});

test.describe('accessibility', () => {
  for (const colorScheme of ['light', 'dark'] as const) {
    test(`axe finds no serious problem (${colorScheme}), also with an error shown`, async ({ page }) => {
      await page.emulateMedia({ colorScheme });
      await showRoute(page, '#/demo/playground?q=0,0.70710678,0,0.70710678');
      await expect.poll(() => values(page, 'rpy')).toEqual(['90', '0', '0']);
      await field(page, 'axisAngle').locator('input').first().fill('x');
      expect(await axeViolations(page, `playground (${colorScheme}, an error shown)`)).toEqual([]);
    });
  }
});

test.describe('the guided example', () => {
  const guideOf = (page: Page) => page.getByRole('complementary', { name: 'A first example, step by step' });

  test('opens the playground: 90° about Y in axis + angle, the quaternion, the engines, by keyboard; hidden for good', async ({ page }) => {
    await showRoute(page, '#/demo/playground?q=0,0,0,1');
    const guide = guideOf(page);
    await expect(guide).toBeVisible();
    const steps = guide.getByRole('listitem');
    await expect(steps).toHaveCount(3);
    await expect(steps.nth(0)).toHaveAttribute('aria-current', 'step');
    await expect(steps.nth(0)).toContainText('90° about Y');
    await expect(steps.nth(1)).toContainText('(0, 0.7071, 0, 0.7071)');
    // Step 1: the button takes the keyboard to the angle box; type the turn.
    await guide.getByRole('button', { name: 'Go to axis + angle' }).press('Enter');
    const boxes = field(page, 'axisAngle').locator('input');
    await expect(boxes.nth(3)).toBeFocused();
    await page.keyboard.type('90');
    for (const [i, v] of [[0, '0'], [1, '1'], [2, '0']] as const) {
      await boxes.nth(i).focus();
      await page.keyboard.press('ControlOrMeta+a');
      await page.keyboard.type(v);
    }
    // Step 2: the quaternion shows it, and the guide ticks steps 1 and 2.
    await expect.poll(() => values(page, 'components')).toEqual(['0', S, '0', S]);
    await expect(steps.nth(0)).toHaveClass(/is-done/);
    await expect(steps.nth(1)).toHaveClass(/is-done/);
    await expect(steps.nth(2)).toHaveAttribute('aria-current', 'step');
    // Step 3: the engines' lines.
    await guide.getByRole('button', { name: 'Show the engines' }).press('Enter');
    await expect(page.locator('.pg-engine').first()).toBeInViewport();
    await expect(guide.getByRole('status')).toHaveText(/^Done/);
    // Hidden, and still hidden when the playground opens again.
    await guide.getByRole('button', { name: 'Hide this guide' }).press('Enter');
    await expect(guide).toBeHidden();
    expect(await page.evaluate(() => localStorage.getItem('rotations:playground-guide'))).toBe('hidden');
    await showRoute(page, '#/slide/63');
    await showRoute(page, '#/demo/playground');
    await expect(page.locator('.pg-fields')).toBeVisible();
    await expect(page.locator('.pg-guide')).toBeHidden();
  });

  test('corrupted or forbidden storage shows the guide and breaks nothing', async ({ page }) => {
    await showRoute(page, '#/slide/63');
    await page.evaluate(() => localStorage.setItem('rotations:playground-guide', '{"not json'));
    await showRoute(page, '#/demo/playground');
    await expect(guideOf(page)).toBeVisible();
    // A storage that throws on every call (sandboxed frames, some privacy modes).
    await showRoute(page, '#/slide/63');
    await page.evaluate(() => {
      const w = window as unknown as { __storage: [unknown, unknown] };
      w.__storage = [Storage.prototype.getItem, Storage.prototype.setItem];
      Storage.prototype.getItem = () => {
        throw new DOMException('denied', 'SecurityError');
      };
      Storage.prototype.setItem = () => {
        throw new DOMException('denied', 'SecurityError');
      };
    });
    try {
      await showRoute(page, '#/demo/playground?q=0,0,0,1');
      const guide = guideOf(page);
      await expect(guide).toBeVisible();
      await guide.getByRole('button', { name: 'Hide this guide' }).click();
      await expect(guide).toBeHidden();
      await field(page, 'components').locator('input').nth(1).fill('1');
      await expect.poll(() => values(page, 'axisAngle')).toEqual(['0', '1', '0', '90']);
    } finally {
      await page.evaluate(() => {
        const w = window as unknown as { __storage: [typeof Storage.prototype.getItem, typeof Storage.prototype.setItem] };
        [Storage.prototype.getItem, Storage.prototype.setItem] = w.__storage;
      });
    }
  });
});

/**
 * Issue 31, "demos that say what to try": every demo, alone and in each slide that places it, shows
 * its Try-this line right under the title; a slide shows only its own idea (slide 57 no keys, slide
 * 58's hypersphere no turn α); the playground's 3D view stays on screen while its fields are edited;
 * slide 56's "−q ← different quaternion" line fits a phone.
 */
import type { Locator, Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { demoFolderNames, slidesWithDemo } from '../../../build/demo-folders';
import { expect, showRoute, test } from '../fixtures';
import { demoMetaOf } from '../site-routes';
import { openDemo } from './open-demo';

const PHONE = { width: 390, height: 844 } as const;
const LAPTOP = { width: 1280, height: 800 } as const;

/** The line's text after "Try this: ", checked visible, first in the demo and under `title`. */
async function expectTryLine(root: Locator, title: Locator): Promise<string> {
  const line = root.getByTestId('demo-try');
  await expect(line).toBeVisible();
  await expect(line).toHaveText(/^Try this: \S.{20,}/);
  // The first thing in the demo, above its picture.
  expect(await line.evaluate((el) => el.parentElement?.firstElementChild === el)).toBe(true);
  const [lineBox, titleBox, figureBox] = [await line.boundingBox(), await title.boundingBox(), await root.locator('.demo-figure').boundingBox()];
  expect(lineBox!.y, 'the line is under the title').toBeGreaterThanOrEqual(titleBox!.y + titleBox!.height - 1);
  expect(lineBox!.y + lineBox!.height, 'the line is above the picture').toBeLessThanOrEqual(figureBox!.y + 1);
  return (await line.locator('.demo-try-text').textContent())!;
}

/** The text a student sees in `locator` (innerText: hidden parts left out). */
const shownText = (locator: Locator): Promise<string> => locator.evaluate((el) => (el as HTMLElement).innerText);

/** The slide's own line given with `try="…"` on the nth `<rotation-demo name>` of slide `n`, if any. */
function slideLine(n: number, name: string, nth: number): string | undefined {
  const text = readFileSync(join(process.cwd(), `src/lecture/slides/${n}.md`), 'utf8');
  const tags = [...text.matchAll(new RegExp(`<rotation-demo name="${name}"[^>]*>`, 'g'))].map((m) => m[0]);
  return /\btry="([^"]*)"/.exec(tags[nth] ?? '')?.[1];
}

for (const name of demoFolderNames()) {
  test(`demo ${name}: its page shows the Try-this line of its meta.ts under the title`, async ({ page }) => {
    const meta = await demoMetaOf(name);
    const root = await openDemo(page, name);
    const text = await expectTryLine(root, page.locator('main h1'));
    expect([meta.tryThis, ...Object.values(meta.tryThisBy?.lines ?? {})]).toContain(text);
  });

  for (const slide of slidesWithDemo(name)) {
    test(`demo ${name} in slide ${slide}: the Try-this line, the slide's own where it gives one`, async ({ page }) => {
      const meta = await demoMetaOf(name);
      await showRoute(page, `#/slide/${slide}`);
      const elements = page.locator(`rotation-demo[name="${name}"]`);
      const count = await elements.count();
      for (let i = 0; i < count; i++) {
        const element = elements.nth(i);
        await element.scrollIntoViewIfNeeded();
        await expect(element).toHaveAttribute('data-state', 'mounted');
        const text = await expectTryLine(element.locator('section.demo'), page.locator('main h1'));
        const own = slideLine(slide, name, i);
        if (own) expect(text).toBe(own);
        else expect([meta.tryThis, ...Object.values(meta.tryThisBy?.lines ?? {})]).toContain(text);
      }
    });
  }
}

test('gizmos: the line follows the mode', async ({ page }) => {
  const meta = await demoMetaOf('gizmos');
  const root = await openDemo(page, 'gizmos', 'alone', '?mode=rotate');
  const text = root.getByTestId('demo-try').locator('.demo-try-text');
  await expect(text).toHaveText(meta.tryThisBy!.lines.rotate!);
  await root.getByRole('button', { name: /^Scale/ }).click();
  await expect(text).toHaveText(meta.tryThisBy!.lines.scale!);
  await root.getByRole('button', { name: /^Move|^Translate/ }).click();
  await expect(text).toHaveText(meta.tryThisBy!.lines.translate!);
});

test('slide 57 shows only the turn: no panel of slide 58 (keys, SLERP, NLERP)', async ({ page }) => {
  const root = await openDemo(page, 'hypersphere', 57);
  await expect(root.getByRole('slider', { name: 'Turn α' })).toBeVisible();
  await expect(root.getByText('Between two keys')).toBeHidden();
  await expect(root.locator('fieldset:visible')).toHaveCount(0);
  await expect(root.getByRole('combobox', { name: 'The model shows' })).toBeHidden();
  await expect(root.getByRole('combobox', { name: 'Keys a, b' })).toBeHidden();
  expect(await shownText(root.locator('.demo-panel'))).not.toMatch(/SLERP|NLERP|slide 58/);
  // No jargon on screen: the projection's caption is in words of the slides.
  await expect(root.locator('.demo-view-caption').first()).toHaveText('Every unit quaternion, drawn in 3D');
});

test("slide 58's hypersphere shows only the keys: no turn α, q or −q, and the model shows SLERP", async ({ page }) => {
  await showRoute(page, '#/slide/58');
  const element = page.locator('rotation-demo[name="hypersphere"]');
  await element.scrollIntoViewIfNeeded();
  await expect(element).toHaveAttribute('data-state', 'mounted');
  const root = element.locator('section.demo');
  await expect(root.getByRole('slider', { name: 'Interpolation t' })).toBeVisible();
  await expect(root.getByRole('slider', { name: 'Turn α' })).toBeHidden();
  await expect(root.getByTestId('hypersphere-status')).toBeHidden();
  expect(await shownText(root.locator('.demo-panel'))).not.toMatch(/Turn α|−q =|S³/);
  await expect(root.locator('.hypersphere-badge--model')).toContainText('SLERP');
  await expect(root.getByRole('combobox', { name: 'The model shows' }).locator('option')).toHaveText(['SLERP at t', 'NLERP at t']);
});

/** The playground's canvas shows at least half its height inside the viewport. */
async function expectCanvasInView(page: Page, when: string): Promise<void> {
  const canvas = page.locator('.playground .demo-figure canvas').first();
  await expect
    .poll(
      async () => {
        const box = await canvas.boundingBox();
        const height = page.viewportSize()!.height;
        if (!box) return 0;
        return (Math.min(box.y + box.height, height) - Math.max(box.y, 0)) / box.height;
      },
      { message: `${when}: the share of the 3D view inside the viewport` },
    )
    .toBeGreaterThanOrEqual(0.5);
}

const FIELD_BOXES: readonly (readonly [field: string, box: number])[] = [
  ['algebraic', 0],
  ['components', 2],
  ['axisAngle', 1],
  ['rotationVector', 0],
  ['euler', 2],
  ['matrix', 8],
  ['rpy', 2],
];

/** Types into one box of each field of the playground inside `scope`; the 3D view stays in the viewport each time. */
async function editEachField(page: Page, scope: Page | Locator, where: string): Promise<void> {
  for (const [field, box] of FIELD_BOXES) {
    const input = scope.locator(`fieldset[data-field="${field}"] input`).nth(box);
    await input.focus();
    await expect(input).toBeInViewport();
    await page.keyboard.press('End');
    await page.keyboard.type('1');
    await expectCanvasInView(page, `${where}editing ${field}`);
  }
}

for (const [size, viewport] of [['laptop', LAPTOP], ['phone', PHONE]] as const) {
  test(`playground on a ${size} (${viewport.width}×${viewport.height}): the 3D view stays on screen after "Go to" and while each field is edited`, async ({ page }) => {
    await page.setViewportSize(viewport);
    await showRoute(page, '#/demo/playground?q=0,0,0,1');
    await expect(page.locator('.playground .demo-figure canvas')).toBeVisible();
    await page.getByRole('button', { name: 'Go to axis + angle' }).click();
    const angle = page.locator('fieldset[data-field="axisAngle"] input').nth(3);
    await expect(angle).toBeFocused();
    await expectCanvasInView(page, 'after "Go to axis + angle"');
    await expect(angle).toBeInViewport();
    await page.keyboard.type('90');
    await expectCanvasInView(page, 'typing the angle');
    await editEachField(page, page, '');
  });
}

for (const [size, viewport] of [['laptop', LAPTOP], ['phone', PHONE]] as const) {
  test(`playground in slide 63 on a ${size}: the 3D view stays on screen while each field is edited`, async ({ page }) => {
    await page.setViewportSize(viewport);
    await showRoute(page, '#/slide/63');
    const element = page.locator('rotation-demo[name="playground"]');
    await element.scrollIntoViewIfNeeded();
    await expect(element).toHaveAttribute('data-state', 'mounted');
    await expect(element.locator('.demo-figure canvas')).toBeVisible();
    await editEachField(page, element, 'slide 63, ');
  });
}

test('slide 56 on a 390 px phone: "= −q ← different quaternion" fits the screen', async ({ page }) => {
  await page.setViewportSize(PHONE);
  await showRoute(page, '#/slide/56');
  const punchline = page.locator('.katex-display .katex-html').filter({ hasText: 'different quaternion' });
  await expect(punchline).toHaveCount(1);
  const right = await punchline.evaluate((el) => {
    // The right edge of the rendered formula (the widest of its lines), not of its scroll box.
    let max = 0;
    for (const r of el.querySelectorAll('.base')) max = Math.max(max, r.getBoundingClientRect().right);
    return max;
  });
  expect(right, 'the formula ends inside the screen').toBeLessThanOrEqual(PHONE.width);
  // Nor does its box scroll sideways.
  const display = page.locator('.katex-display').filter({ hasText: 'different quaternion' });
  expect(await display.evaluate((el) => el.scrollWidth - el.clientWidth), 'the formula scrolls sideways by').toBeLessThanOrEqual(0);
});

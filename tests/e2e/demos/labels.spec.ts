/**
 * Labels in the 3D views never overlap each other or the views' captions (from their screen
 * rectangles, as the stage's collision pass places them: `data-label-rects` on each view), on a
 * desktop and on a 375-px phone, for every demo and for slide 54's composition.
 */
import type { Page } from '@playwright/test';
import { demoFolderNames } from '../../../build/demo-folders';
import { pageSharingTest as test, expect, showRoute } from '../fixtures';
import { pictureSettled } from '../demo-pixels';
import { overlappingPairs, type TextBox } from '../layout-checks';

const DEMO_NAMES = demoFolderNames();

type Box = TextBox;

/** Every visible label and caption of every 3D view on the page, in viewport coordinates. */
async function labelBoxes(page: Page): Promise<Box[][]> {
  return page.evaluate(() => [
    // The complex plane is an SVG: its point labels are text elements.
    ...[...document.querySelectorAll<SVGSVGElement>('.demo svg:not(.plot-svg)')].map((drawing) =>
      [...drawing.querySelectorAll<SVGTextElement>('text.cp-label')]
        .filter((t) => t.checkVisibility() && t.textContent?.trim())
        .map((t) => {
          const r = t.getBoundingClientRect();
          return { text: t.textContent ?? '', x: r.left, y: r.top, w: r.width, h: r.height };
        }),
    ),
    ...[...document.querySelectorAll<HTMLElement>('.demo-view')].map((view) => {
      const v = view.getBoundingClientRect();
      const labels = (JSON.parse(view.dataset.labelRects ?? '[]') as Box[]).map((b) => ({ ...b, x: b.x + v.left, y: b.y + v.top }));
      const captions = [...view.querySelectorAll<HTMLElement>('.demo-view-caption')]
        .filter((c) => c.checkVisibility())
        .map((c) => {
          const r = c.getBoundingClientRect();
          return { text: `caption "${c.textContent}"`, x: r.left, y: r.top, w: r.width, h: r.height };
        });
      return [...labels, ...captions];
    }),
  ]);
}

/** Overlapping pairs within each view. */
const collisions = (views: Box[][]): string[] => views.flatMap((boxes) => overlappingPairs(boxes));

/** Waits until every demo on the page has drawn and stopped drawing (its labels placed for that frame). */
async function settled(page: Page): Promise<void> {
  await expect(page.locator('section.demo').first()).toBeVisible();
  for (const demo of await page.locator('section.demo').all()) await pictureSettled(demo);
}

for (const [label, viewport] of [
  ['desktop', { width: 1280, height: 800 }],
  ['phone', { width: 375, height: 812 }],
] as const) {
  test.describe(label, () => {
    test.use({ viewport });

    for (const name of DEMO_NAMES) {
      test(`${name}: no two visible labels overlap, nor a label and a caption`, async ({ page }) => {
        await showRoute(page, `#/demo/${name}`);
        await settled(page);
        const views = await labelBoxes(page);
        expect(views.flat().length, 'the demo has labels or captions to check').toBeGreaterThan(0);
        expect(collisions(views)).toEqual([]);
      });
    }

    test('slide 54 (rotate-point composing two rotations): no labels overlap', async ({ page }) => {
      await showRoute(page, '#/slide/54');
      await page.locator('rotation-demo').scrollIntoViewIfNeeded();
      await expect(page.locator('rotation-demo')).toHaveAttribute('data-state', 'mounted', { timeout: 30_000 });
      await settled(page);
      const views = await labelBoxes(page);
      expect(views.flat().filter((b) => !b.text.startsWith('caption')).length, 'the composition has labels').toBeGreaterThan(2);
      expect(collisions(views)).toEqual([]);
    });
  });
}

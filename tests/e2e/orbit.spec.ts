/**
 * Every 3D view can be turned (src/scene/orbit.ts): on every demo page and every demo slide, each 3D
 * figure's view turns by a mouse drag, a touch drag and the arrow keys, and Reset view puts it back;
 * a view that is itself the control (gimbal-lock's quaternion view, the playground, gizmos) turns its
 * object instead and says so. At the demos' own cameras, on a laptop (1280×800) and a phone (390×844,
 * touch), no 3D label overlaps another label or a chip over the view (caption, badge, Reset view), none had
 * to be pushed off its point or sits on the view's edge, and every label is at least 13 CSS px.
 */
import type { Locator, Page } from '@playwright/test';
import { test, expect, showRoute } from './fixtures';
import { pictureSettled } from './demo-pixels';
import { overlappingPairs, type TextBox } from './layout-checks';
import { picture, touchDrag } from './demos/open-demo';

/** Where a 3D demo is shown: its page, or its place in a slide (the n-th demo of the slide). */
interface Place {
  readonly name: string;
  readonly route: string;
  readonly nth?: number;
}

const DEMO_PAGES: readonly Place[] = ['rotate-point', 'double-cover', 'hypersphere', 'slerp-nlerp', 'gimbal-lock', 'playground', 'gizmos'].map((name) => ({
  name: `#/demo/${name}`,
  route: `#/demo/${name}`,
}));
const DEMO_SLIDES: readonly Place[] = [
  { name: 'slide 53 (rotate-point)', route: '#/slide/53' },
  { name: 'slide 54 (rotate-point composing)', route: '#/slide/54' },
  { name: 'slide 56 (double-cover)', route: '#/slide/56' },
  { name: 'slide 57 (hypersphere, no keys)', route: '#/slide/57' },
  { name: 'slide 58 (slerp-nlerp)', route: '#/slide/58', nth: 0 },
  { name: 'slide 58 (hypersphere, SLERP)', route: '#/slide/58', nth: 1 },
];
const PLACES = [...DEMO_PAGES, ...DEMO_SLIDES];

const LAPTOP = { width: 1280, height: 800 } as const;
const PHONE = { width: 390, height: 844 } as const;
/** The site's smallest text (--text-xs), which the stage keeps 3D labels at or above. */
const MIN_LABEL_PX = 13;

/** Opens a place and returns its demo (section.demo), mounted and drawn. */
async function openPlace(page: Page, place: Place): Promise<Locator> {
  await showRoute(page, place.route);
  let demo: Locator;
  if (place.route.startsWith('#/demo/')) {
    demo = page.locator('main section.demo');
  } else {
    const element = page.locator('rotation-demo').nth(place.nth ?? 0);
    await element.scrollIntoViewIfNeeded();
    await expect(element).toHaveAttribute('data-state', 'mounted', { timeout: 30_000 });
    demo = element.locator('section.demo');
  }
  await expect(demo).toBeVisible();
  await demo.locator('.demo-figure').scrollIntoViewIfNeeded();
  await pictureSettled(demo);
  return demo;
}

interface Box extends TextBox {
  font?: number;
  moved?: number;
}

/** Per view: its size, its placed 3D labels and the chips over it (caption, badges, hints, Reset view). */
function viewBoxes(demo: Locator): Promise<{ w: number; h: number; labels: Box[]; chips: Box[] }[]> {
  return demo.evaluate((root) =>
    [...root.querySelectorAll<HTMLElement>('.demo-view')].map((view) => {
      const v = view.getBoundingClientRect();
      const chips = [...view.querySelectorAll<HTMLElement>('.demo-view-caption, .demo-badge, .demo-gap-badge, .demo-view-chip')]
        .filter((c) => c.checkVisibility())
        .map((c) => {
          const r = c.getBoundingClientRect();
          return { text: `chip "${c.textContent?.trim()}"`, x: r.left - v.left, y: r.top - v.top, w: r.width, h: r.height };
        });
      return { w: v.width, h: v.height, labels: JSON.parse(view.dataset.labelRects ?? '[]') as Box[], chips };
    }),
  );
}

/** What is wrong with the labels of a demo's views: overlaps, pushed off their points, on the edge, too small. */
async function labelProblems(demo: Locator, atHome: boolean): Promise<string[]> {
  const problems: string[] = [];
  for (const [i, view] of (await viewBoxes(demo)).entries()) {
    problems.push(...overlappingPairs([...view.labels, ...view.chips]).map((p) => `view ${i + 1}: ${p}`));
    for (const label of view.labels) {
      if ((label.font ?? 0) < MIN_LABEL_PX - 0.05) problems.push(`view ${i + 1}: "${label.text}" is ${label.font} px`);
      if (!atHome) continue;
      // At the demo's camera each label sits on its point, inside the view with a pixel to spare.
      if ((label.moved ?? 0) > 2) problems.push(`view ${i + 1}: "${label.text}" had to be moved ${label.moved} px off its point`);
      if (label.x < 1 || label.y < 1 || label.x + label.w > view.w - 1 || label.y + label.h > view.h - 1) problems.push(`view ${i + 1}: "${label.text}" touches the edge of the view`);
    }
  }
  return problems;
}

/** The views that orbit, and the one of each figure that has the keys and the Reset button. */
const orbitViews = (demo: Locator): Locator => demo.locator('.demo-view[data-orbit]');
const keyView = (demo: Locator): Locator => demo.locator('.demo-view[data-orbit][tabindex="0"]');
const turnOf = (view: Locator): Promise<string | null> => view.getAttribute('data-orbit-turn');

/** The middle of an element, in page coordinates. */
async function middle(element: Locator): Promise<{ x: number; y: number }> {
  const box = (await element.boundingBox())!;
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

async function mouseDrag(page: Page, from: { x: number; y: number }, dx: number, dy: number): Promise<void> {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + dx, from.y + dy, { steps: 6 });
  await page.mouse.up();
}

/** The placed labels of a view, rounded to a pixel (to compare camera states). */
async function labelSpots(view: Locator): Promise<string> {
  return view.evaluate((el) => (JSON.parse(el.dataset.labelRects ?? '[]') as { text: string; x: number; y: number }[]).map((l) => `${l.text}@${Math.round(l.x)},${Math.round(l.y)}`).join(' '));
}

/** Waits until the stage has drawn the latest change (data-frames stops moving). */
const drawn = (demo: Locator) => pictureSettled(demo);

test.describe('laptop, mouse and keyboard', () => {
  test.use({ viewport: LAPTOP });

  for (const place of PLACES) {
    test(`${place.name}: a drag, the arrow keys and Reset view turn each 3D view and bring it back`, async ({ page }) => {
      const demo = await openPlace(page, place);
      const views = orbitViews(demo);
      const controls = demo.locator('.demo-view[data-drag], .demo-view:has(.demo-control-hint)');
      const orbiting = await views.count();
      expect(orbiting + (await controls.count()), 'every view of the figure either orbits or is a control').toBe(await demo.locator('.demo-view').count());

      if (orbiting > 0) {
        const keys = keyView(demo);
        await expect(keys).toHaveCount(1);
        await expect(keys).toHaveAccessibleName(/drag, or use the arrow keys, to turn the view/);
        const reset = keys.getByRole('button', { name: 'Reset view' });
        await expect(reset).toBeHidden();
        const home = await labelSpots(keys);
        const before = await picture(demo);

        // Mouse: a drag on each orbiting view turns all of them together; the picture changes.
        for (let i = 0; i < orbiting; i++) {
          const view = views.nth(i);
          await view.scrollIntoViewIfNeeded();
          const turn = await turnOf(view);
          await mouseDrag(page, await middle(view), 60, 25);
          await expect.poll(() => turnOf(view), { message: `view ${i + 1} turns when dragged` }).not.toBe(turn);
          await expect(views.and(page.locator('[data-orbit="turned"]'))).toHaveCount(orbiting);
          const turns = new Set(await views.evaluateAll((els) => els.map((el) => el.getAttribute('data-orbit-turn'))));
          expect(turns.size, 'the views of one figure turn together').toBe(1);
        }
        await drawn(demo);
        expect((await picture(demo)).equals(before), 'the picture changed').toBe(false);
        expect(await labelProblems(demo, false), 'labels stay apart while turned').toEqual([]);
        await expect(reset).toBeVisible();

        // Reset view: back to the demo's camera (the same label spots as before any turn).
        await reset.scrollIntoViewIfNeeded();
        await reset.click();
        await expect(keys).toHaveAttribute('data-orbit', 'home');
        await expect(keys).toHaveAttribute('data-orbit-turn', '0.0,0.0');
        await expect(reset).toBeHidden();
        await expect(keys).toBeFocused();
        await drawn(demo);
        expect(await labelSpots(keys)).toBe(home);

        // Keyboard: ← turns 5° (15° with Shift), ↓ raises the camera, Home comes back.
        await keys.focus();
        await page.keyboard.press('ArrowLeft');
        await expect(keys).toHaveAttribute('data-orbit-turn', '5.0,0.0');
        await page.keyboard.press('Shift+ArrowDown');
        await expect(keys).toHaveAttribute('data-orbit-turn', '5.0,15.0');
        await expect(reset).toBeVisible();
        await drawn(demo);
        expect(await labelSpots(keys)).not.toBe(home);
        await page.keyboard.press('Home');
        await expect(keys).toHaveAttribute('data-orbit-turn', '0.0,0.0');
        await drawn(demo);
        expect(await labelSpots(keys)).toBe(home);
      }

      // A view that is the control turns its object when dragged, and says so on it.
      for (let i = 0; i < (await controls.count()); i++) {
        const control = controls.nth(i);
        await control.scrollIntoViewIfNeeded();
        await expect(control).not.toHaveAttribute('data-orbit');
        const says = (await control.locator('.demo-view-caption, .demo-control-hint').allInnerTexts()).join(' ');
        expect(says, 'the control view says that dragging it turns the object').toMatch(/drag/i);
        await drawn(demo);
        const before = await picture(demo);
        const box = (await control.boundingBox())!;
        // Off the middle: gizmos' handles sit on the model; a drag beside it turns the editor's camera.
        await mouseDrag(page, { x: box.x + box.width * 0.3, y: box.y + box.height * 0.7 }, 70, 20);
        await drawn(demo);
        expect((await picture(demo)).equals(before), `dragging control view ${i + 1} changes the picture`).toBe(false);
      }
    });
  }

  for (const place of PLACES) {
    test(`${place.name}: at the demo's camera no label overlaps another or a chip, none is pushed off its point`, async ({ page }) => {
      const demo = await openPlace(page, place);
      const views = await viewBoxes(demo);
      expect(views.flatMap((v) => v.labels).length, 'the figure has 3D labels').toBeGreaterThan(0);
      expect(await labelProblems(demo, true)).toEqual([]);
    });
  }
});

test.describe('phone, touch', () => {
  test.use({ viewport: PHONE, isMobile: true, hasTouch: true });

  for (const place of PLACES) {
    test(`${place.name}: a sideways touch drag turns the view; labels at the demo's camera are apart, on their points and ≥ ${MIN_LABEL_PX} px`, async ({ page }) => {
      const demo = await openPlace(page, place);
      expect(await labelProblems(demo, true)).toEqual([]);
      const views = orbitViews(demo);
      const keys = keyView(demo);
      if ((await views.count()) === 0) return; // the playground and gizmos: the view is the control
      const view = views.last();
      await view.scrollIntoViewIfNeeded();
      const { x, y } = await middle(view);
      const turn = await turnOf(view);
      const before = await picture(demo);
      await touchDrag(page, x - 50, y, 110, 10);
      await expect.poll(() => turnOf(view), { message: 'the touch drag turned the view' }).not.toBe(turn);
      await drawn(demo);
      expect((await picture(demo)).equals(before), 'the picture changed').toBe(false);
      expect(await labelProblems(demo, false), 'labels stay apart and readable while turned').toEqual([]);
      const reset = keys.getByRole('button', { name: 'Reset view' });
      await expect(reset).toBeVisible();
      const box = (await reset.boundingBox())!;
      expect(box.height, 'Reset view is big enough to tap').toBeGreaterThanOrEqual(24);
      await reset.tap();
      await expect(keys).toHaveAttribute('data-orbit-turn', '0.0,0.0');
    });
  }

  test('a vertical swipe over a view scrolls the page and does not turn the view (touch-action: pan-y)', async ({ page }) => {
    const demo = await openPlace(page, DEMO_SLIDES[0]!);
    const view = keyView(demo);
    const { x, y } = await middle(view);
    const scrolled = await page.evaluate(() => scrollY);
    await touchDrag(page, x, y + 60, 0, -160);
    await expect.poll(() => page.evaluate(() => scrollY), { message: 'the page scrolled' }).toBeGreaterThan(scrolled + 40);
    await expect(view).toHaveAttribute('data-orbit', 'home');
  });
});

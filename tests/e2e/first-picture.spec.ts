/**
 * Before a 3D demo's first picture the student sees the demo's title and "drawing…" on the page's
 * background, never a blank or black canvas; the note goes once the first frame is drawn. Checked on
 * every WebGL demo's page and on a slide with two demos, from the moment each figure enters the page
 * (a MutationObserver installed before any page script), at a laptop's and a phone's size.
 */
import { demoFolderNames } from '../../build/demo-folders';
import { test, expect, openRoute } from './fixtures';
import { demoMetaOf } from './site-routes';

/** Records, for each demo figure as it enters the page, whether the note was in it then, and its text and background. */
const RECORD = (): void => {
  const seen: { note: boolean; text: string; background: string; pageBackground: string; framesAtInsert: string | null }[] = [];
  (window as unknown as { __figures: typeof seen }).__figures = seen;
  new MutationObserver((records) => {
    for (const record of records) {
      for (const node of record.addedNodes) {
        if (!(node instanceof HTMLElement)) continue;
        const figures = node.matches('.demo-figure') ? [node] : [...node.querySelectorAll<HTMLElement>('.demo-figure')];
        for (const figure of figures) {
          const note = figure.querySelector<HTMLElement>('.demo-drawing');
          seen.push({
            note: Boolean(note),
            text: note?.textContent ?? '',
            background: note ? getComputedStyle(note).backgroundColor : '',
            pageBackground: getComputedStyle(document.body).backgroundColor,
            framesAtInsert: figure.dataset.frames ?? null,
          });
        }
      }
    }
  }).observe(document, { childList: true, subtree: true });
};

const webglDemos = async (): Promise<{ name: string; title: string }[]> => {
  const metas = await Promise.all(demoFolderNames().map((name) => demoMetaOf(name)));
  return metas.filter((m) => m.draws === 'webgl').map((m) => ({ name: m.name, title: m.title }));
};

for (const viewport of [{ width: 1280, height: 800 }, { width: 390, height: 844 }]) {
  test.describe(`first picture at ${viewport.width} px`, () => {
    test.use({ viewport });

    test('every 3D demo page shows its title and "drawing…" on the page background until its first frame', async ({ page }) => {
      test.slow(); // six demo pages, each a first WebGL picture through SwiftShader
      await page.addInitScript(RECORD);
      for (const { name, title } of await webglDemos()) {
        await openRoute(page, `#/demo/${name}`);
        const figure = page.locator('main section.demo .demo-figure').first();
        await expect(figure, name).toHaveAttribute('data-frames', /^[1-9]/);
        await expect(figure, name).toHaveAttribute('data-picture', 'drawn');
        await expect(figure.locator('.demo-drawing'), `${name}: the note goes after the first frame`).toHaveCount(0);
        const seen = await page.evaluate(() => (window as unknown as { __figures: { note: boolean; text: string; background: string; pageBackground: string; framesAtInsert: string | null }[] }).__figures.splice(0));
        expect(seen.length, `${name}: figures seen entering the page`).toBeGreaterThan(0);
        for (const figureSeen of seen) {
          expect(figureSeen.framesAtInsert, `${name}: no frame before the figure is in the page`).toBeNull();
          expect(figureSeen.note, `${name}: the note is there when the figure enters the page`).toBe(true);
          expect(figureSeen.text).toBe(`${title}drawing…`);
          expect(figureSeen.background, `${name}: the note is on the page's background`).toBe(figureSeen.pageBackground);
        }
      }
    });

    test('a slide with two 3D demos (58): each shows the note until its own first frame', async ({ page }) => {
      await page.addInitScript(RECORD);
      await openRoute(page, '#/slide/58');
      const elements = page.locator('rotation-demo');
      await expect(elements).toHaveCount(2);
      for (let i = 0; i < 2; i++) {
        const element = elements.nth(i);
        await element.scrollIntoViewIfNeeded();
        await expect(element.locator('.demo-figure').first()).toHaveAttribute('data-picture', 'drawn');
      }
      const seen = await page.evaluate(() => (window as unknown as { __figures: { note: boolean; framesAtInsert: string | null }[] }).__figures);
      expect(seen.length).toBeGreaterThanOrEqual(2);
      expect(seen.every((s) => s.note && s.framesAtInsert === null)).toBe(true);
    });
  });
}

test('a demo slide paints its text before it asks for the demo\'s code and three.js', async ({ page }) => {
  await page.addInitScript(() => {
    const seen: { lcp: number[] } = { lcp: [] };
    (window as unknown as { __paints: typeof seen }).__paints = seen;
    new PerformanceObserver((list) => {
      for (const entry of list.getEntries()) if ((entry as PerformanceEntry & { element?: Element }).element?.matches('h1.slide-title')) seen.lcp.push(entry.startTime);
    }).observe({ type: 'largest-contentful-paint', buffered: true });
  });
  await openRoute(page, '#/slide/58');
  await expect(page.locator('rotation-demo').first().locator('.demo-figure')).toHaveAttribute('data-picture', 'drawn');
  const timings = await page.evaluate(() => {
    const resources = performance.getEntriesByType('resource') as PerformanceResourceTiming[];
    const firstOf = (pattern: RegExp) => Math.min(...resources.filter((r) => pattern.test(new URL(r.name).pathname)).map((r) => r.startTime));
    return {
      titlePainted: (window as unknown as { __paints: { lcp: number[] } }).__paints.lcp[0] ?? NaN,
      demoRequested: firstOf(/\/assets\/slerp-nlerp-[^/]+\.js$/),
      threeRequested: firstOf(/\/assets\/model-[^/]+\.js$/),
    };
  });
  expect(timings.titlePainted, 'the slide title is painted (largest contentful paint)').toBeGreaterThan(0);
  expect(timings.demoRequested, "the demo's code is asked for after the slide's title is painted").toBeGreaterThan(timings.titlePainted);
  expect(timings.threeRequested, 'three.js is asked for after the slide\'s title is painted').toBeGreaterThan(timings.titlePainted);
});

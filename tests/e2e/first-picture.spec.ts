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

test.describe('the page’s foot on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 } });

  /** Where the first screen ends, and where the main area ends, in page px (scrolled to the top). */
  const footOfMain = (page: import('@playwright/test').Page) =>
    page.evaluate(() => ({ screen: window.innerHeight, main: document.querySelector('main')!.getBoundingClientRect().bottom + window.scrollY }));

  test('it starts below the first screen while a demo loads and on a short page, so the demo coming in never pushes it', async ({ page }) => {
    // The foot (the "Make the whole course available offline" control, shown where a worker runs) sat
    // on a phone's first screen under a demo page's loading text and was pushed off when the demo came:
    // a layout shift of 0.09–0.10 in Lighthouse. Hold the demo's code back to look at the loading page.
    let release!: () => void;
    const held = new Promise<void>((done) => (release = done));
    await page.route('**/assets/double-cover-*.js', async (route) => {
      await held;
      await route.continue();
    });
    await page.goto('./#/demo/double-cover');
    await expect(page.getByText('Loading the demo…')).toBeVisible();
    const loading = await footOfMain(page);
    expect(loading.main, 'while the demo loads').toBeGreaterThanOrEqual(loading.screen);
    release();
    await expect(page.locator('main section.demo .demo-figure').first()).toHaveAttribute('data-picture', 'drawn');

    await openRoute(page, '#/no-such-page');
    const short = await footOfMain(page);
    expect(short.main, 'on the not-found page').toBeGreaterThanOrEqual(short.screen);
  });
});

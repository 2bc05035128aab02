/**
 * Offline on a real static host. The built site is served by a strict static server
 * (scripts/static-server.mjs: a missing file is a 404, no index.html fallback), at the root (the
 * suite's web server), under a sub-path (GitHub Pages, an institute's web space) and as two
 * deployments on one origin (two SCORM packages in one Moodle).
 * The service worker precaches the shell at install and caches what the student opens; "Make the
 * whole course available offline" fetches the rest. A new build waits until the page's "Reload".
 */
import type { Browser, BrowserContext, Page } from '@playwright/test';
import { cpSync, mkdtempSync, readFileSync, readdirSync, renameSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
// @ts-expect-error plain ES module without types, shared with playwright.config.ts
import { startStaticServer } from '../../scripts/static-server.mjs';
import { readOfflineManifest } from '../../build/offline-precache';
import { test, expect, openRoute } from './fixtures';
// @ts-expect-error plain ES module without types, shared with playwright.config.ts
import { SOFTWARE_COMPOSITOR_MESSAGE } from '../../scripts/browser.mjs';

const DIST = resolve(process.env.E2E_DIST ?? 'dist');
const SUB_PATH = '/courses/geometry/rotations/';
const MANIFEST = readOfflineManifest(readFileSync(join(DIST, 'sw.js'), 'utf8'));

interface Host {
  url: string;
  server: import('node:http').Server;
  close(): Promise<void>;
}

/** Every route kind of the site: a text slide, a demo slide, an exercise, the exercise list, a demo page. */
const ROUTES: { hash: string; shows: (page: Page) => Promise<void> }[] = [
  { hash: '#/slide/47', shows: (page) => expect(page.locator('main#main h1, main#main h2').first()).toBeVisible() },
  { hash: '#/slide/58', shows: (page) => expect(page.locator('main#main .demo-figure').first()).toHaveAttribute('data-frames', /^[1-9]/, { timeout: 30_000 }) },
  { hash: '#/exercise/left-90', shows: (page) => expect(page.getByRole('textbox', { name: /^Answer/ })).toBeVisible() },
  { hash: '#/exercises', shows: (page) => expect(page.locator('main#main a[href^="#/exercise/"]').first()).toBeVisible() },
  { hash: '#/demo/hypersphere', shows: (page) => expect(page.locator('main section.demo .demo-figure').first()).toHaveAttribute('data-frames', /^[1-9]/, { timeout: 30_000 }) },
];

/** Opens `hash` and checks that the view stands and is not the load error. */
async function expectRouteWorks(page: Page, hash: string): Promise<void> {
  await openRoute(page, hash);
  await expect(page.locator('.load-error'), `${hash} loads`).toHaveCount(0);
  await shows(page, hash);
}

/** Checks that the view of `hash` stands (a slide not in ROUTES: its heading). */
function shows(page: Page, hash: string): Promise<void> {
  return (ROUTES.find((r) => r.hash === hash)?.shows ?? ROUTES[0].shows)(page);
}

/**
 * Waits until a service worker controls the page and returns its scope; says so at once when the
 * install failed (a first registration whose install rejects, e.g. on a 404, is removed again).
 */
async function waitForServiceWorker(page: Page): Promise<string> {
  return page.evaluate(async () => {
    let seen = false;
    for (let waited = 0; waited < 90_000; waited += 250) {
      if (navigator.serviceWorker.controller) return (await navigator.serviceWorker.ready).scope;
      const registration = await navigator.serviceWorker.getRegistration();
      if (registration) seen = true;
      else if (seen) return 'no service worker: its install failed (a precached file could not be fetched)';
      await new Promise((done) => setTimeout(done, 250));
    }
    return 'no service worker after 90 s';
  });
}

/** The course control at the page's foot, once the worker answered it. */
const control = (page: Page) => page.locator('footer.offline-course:not([hidden])');

async function makeAvailableOffline(page: Page): Promise<void> {
  await control(page).getByRole('button', { name: /^Make the whole course available offline \(\d+(\.\d)? MB\)$/ }).click();
  await expect(control(page).getByRole('status')).toHaveText('Available offline', { timeout: 120_000 });
}

/** Every cache of the origin with the URLs it holds. */
function cacheContents(page: Page): Promise<Record<string, string[]>> {
  return page.evaluate(async () => {
    const result: Record<string, string[]> = {};
    for (const name of await caches.keys()) result[name] = (await (await caches.open(name)).keys()).map((r) => r.url);
    return result;
  });
}

/** A context that reports console errors and warnings and page errors into `problems`. */
async function watchedContext(browser: Browser, baseURL: string, problems: string[], saveData = false): Promise<BrowserContext> {
  const context = await browser.newContext({ baseURL, serviceWorkers: 'allow' });
  if (saveData) {
    await context.addInitScript(() => Object.defineProperty(navigator, 'connection', { value: { saveData: true, effectiveType: '4g' }, configurable: true }));
  }
  context.on('console', (m) => (m.type() === 'error' || m.type() === 'warning') && !SOFTWARE_COMPOSITOR_MESSAGE.test(m.text()) && problems.push(m.text()));
  context.on('weberror', (e) => problems.push(e.error().message));
  return context;
}

/**
 * A page in a fresh context that lets the worker run, opened at `route` once the site's worker (its
 * scope `url`) controls it: where most tests here start.
 */
async function controlledPage(browser: Browser, url: string, problems: string[], route: string, saveData = false): Promise<{ context: BrowserContext; page: Page }> {
  const context = await watchedContext(browser, url, problems, saveData);
  const page = await context.newPage();
  await openRoute(page, route);
  expect(await waitForServiceWorker(page)).toBe(url);
  return { context, page };
}

async function checkOffline(page: Page, context: BrowserContext, expectedScope: string): Promise<void> {
  await openRoute(page, '#/slide/40');
  // Fails here when a precached file is a 404: the install rejects, the worker never activates.
  expect(await waitForServiceWorker(page)).toBe(expectedScope);
  await makeAvailableOffline(page);
  await context.setOffline(true);
  await expect(page.locator('.offline-note')).toBeVisible();

  await page.reload();
  await expect(page.getByRole('heading', { level: 1 }).first()).toBeVisible();
  await expect(page.locator('main#main')).toContainText(/3D rotations/i);
  await expect(page.locator('.offline-note')).toBeVisible();

  // An exercise, graded offline (its chunk and KaTeX come from the cache), never opened online.
  await openRoute(page, '#/exercise/left-90');
  await page.getByRole('textbox', { name: /^Answer/ }).fill('cos(45°) + sin(45°) j');
  await page.getByRole('button', { name: 'Check' }).click();
  await expect(page.locator('.exercise-status')).toHaveText(/^Correct/);

  // A 3D demo (three.js chunk from the cache) draws frames.
  await openRoute(page, '#/demo/slerp-nlerp');
  await expect(page.locator('main section.demo .demo-figure').first()).toHaveAttribute('data-frames', /^[1-9]/);
  await context.setOffline(false);
  await expect(page.locator('.offline-note')).toBeHidden();
}

/**
 * Build B from build A, as a rebuild after an edit: the files `changed` picks (all by default) get new
 * hashed names, and so does every script or style that names a renamed file (its content changed: the
 * bundler's hashes cascade to importers); every reference is rewritten, index.html's revision and the
 * build's version change. The renamed files of A are gone from B.
 */
function makeBuildB(from: string, to: string, changed: (file: string) => boolean = () => true): void {
  cpSync(from, to, { recursive: true });
  const files = readdirSync(join(to, 'assets'));
  const texts = files.filter((f) => /\.(js|css)$/.test(f));
  const read = (file: string) => readFileSync(join(to, file), 'utf8');
  const renamed = new Map(files.filter(changed).map((f) => [f, f.replace(/(-[A-Za-z0-9_-]{8})(\.[a-z0-9]+)$/, '$1b$2')]));
  const namePattern = (flags: string) =>
    new RegExp([...renamed.keys()].sort((a, b) => b.length - a.length).map((n) => n.replace(/[.*+?^${}()|[\]\\-]/g, '\\$&')).join('|'), flags);
  for (let grew = true; grew; ) {
    grew = false;
    const names = namePattern('');
    for (const f of texts) {
      if (renamed.has(f) || !names.test(read('assets/' + f))) continue;
      renamed.set(f, f.replace(/(-[A-Za-z0-9_-]{8})(\.[a-z0-9]+)$/, '$1b$2'));
      grew = true;
    }
  }
  const names = namePattern('g');
  for (const file of ['index.html', 'sw.js', ...texts.map((f) => 'assets/' + f)]) {
    let text = read(file).replace(names, (name) => renamed.get(name)!);
    if (file === 'sw.js') text = text.replace(/"revision":"([0-9a-f]+)"/g, '"revision":"$1b"').replace(/"version":"([0-9a-z]+)"/, '"version":"$1b"');
    if (file === 'index.html') text = text.replace('</body>', '<!-- build B -->\n</body>');
    writeFileSync(join(to, file), text);
  }
  for (const [old, now] of renamed) renameSync(join(to, 'assets', old), join(to, 'assets', now));
}

test.describe('offline on a strict static host', () => {
  // The one spec that lets the site's service worker register (the others block it: playwright.config.ts).
  test.use({ serviceWorkers: 'allow' });
  // Whole-course downloads and several page loads offline: slower than most tests.
  test.slow();

  test('at the site root: the worker installs, and after "Make available offline" a slide, an exercise and a demo work offline', async ({ page, context, baseURL }) => {
    const missing = await page.request.get('./assets/no-such-file.js');
    expect(missing.status(), 'the suite must run on a strict server (404 for a missing file)').toBe(404);
    await checkOffline(page, context, baseURL!);
  });

  test('under a sub-path: the worker installs with that scope, and offline the site works', async ({ browser }) => {
    const host: Host = await startStaticServer({ dir: DIST, prefix: SUB_PATH });
    try {
      const problems: string[] = [];
      const context = await watchedContext(browser, host.url, problems);
      const page = await context.newPage();
      expect((await page.request.get(new URL('../', host.url).href)).status(), 'nothing is served above the sub-path').toBe(404);
      await checkOffline(page, context, host.url);
      expect(problems).toEqual([]);
      await context.close();
    } finally {
      await host.close();
    }
  });

  test('a visited slide, exercise and demo reload offline without "Make available offline"; nothing else was fetched', async ({ browser, baseURL }) => {
    const problems: string[] = [];
    // The first route loads before the worker controls the page: the page hands its files over.
    const { context, page } = await controlledPage(browser, baseURL!, problems, '#/slide/47', true);
    await expect(control(page)).toHaveAttribute('data-auto', 'save-data');
    await expectRouteWorks(page, '#/exercise/left-90');
    await expectRouteWorks(page, '#/demo/hypersphere');
    await expect(control(page).getByRole('button', { name: /^Make the whole course available offline/ })).toBeVisible();
    await context.setOffline(true);
    for (const hash of ['#/slide/47', '#/exercise/left-90', '#/demo/hypersphere']) {
      await expectRouteWorks(page, hash);
      await page.reload();
      await page.locator('main#main[data-route]:not([aria-busy])').waitFor();
      await expect(page.locator('.load-error'), `${hash} reloads offline`).toHaveCount(0);
      await shows(page, hash);
    }
    // Not visited, not fetched: the exercise list's chunk is not in any cache.
    await openRoute(page, '#/exercises');
    await expect(page.locator('.load-error')).toBeVisible();
    problems.length = 0; // the failed chunk above is the expected error
    await context.close();
  });

  test('after "Make available offline", every route kind loads offline, none visited before', async ({ browser, baseURL }) => {
    const problems: string[] = [];
    const { context, page } = await controlledPage(browser, baseURL!, problems, '#/slide/40', true);
    await makeAvailableOffline(page);
    // Workbox keys an unhashed precached file by its revision (index.html?__WB_REVISION__=…).
    const cached = Object.values(await cacheContents(page))
      .flat()
      .map((url) => url.replace(/\?__WB_REVISION__=.*$/, ''));
    for (const entry of MANIFEST.course) expect(cached, entry.url).toContain(new URL(entry.url, baseURL).href);
    expect(cached.filter((url) => /\.(woff|ttf)$/.test(url)), 'no font that a woff2 browser never uses').toEqual([]);
    await context.setOffline(true);
    for (const { hash } of ROUTES) await expectRouteWorks(page, hash);
    expect(problems).toEqual([]);
    await context.close();
  });

  test('a saveData browser precaches the shell only; elsewhere the course follows by itself after the first step', async ({ browser, baseURL }) => {
    const problems: string[] = [];
    const { context: saving, page } = await controlledPage(browser, baseURL!, problems, '#/slide/47', true);
    await expect(control(page)).toHaveAttribute('data-auto', 'save-data');
    await expectRouteWorks(page, '#/slide/48'); // a first step: would start the download elsewhere
    const caches = await cacheContents(page);
    const precache = Object.entries(caches).find(([name]) => name.startsWith('rotations-precache-'))!;
    expect(precache[1].map((url) => new URL(url).pathname.slice(1)).sort(), 'the precache holds the shell').toEqual(MANIFEST.shell.map((e) => e.url).sort());
    const loaded = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name.split('?')[0]));
    const course = Object.entries(caches).find(([name]) => name.startsWith('rotations-course-'))![1];
    expect(course.filter((url) => !loaded.includes(url)), 'nothing cached that the page did not load').toEqual([]);
    expect(course.length).toBeLessThan(MANIFEST.course.length / 4);
    await saving.close();

    const normal = await watchedContext(browser, baseURL!, problems);
    const other = await normal.newPage();
    await openRoute(other, '#/slide/47');
    expect(await waitForServiceWorker(other)).toBe(baseURL);
    await expect(control(other)).toHaveAttribute('data-auto', 'first-step');
    await expectRouteWorks(other, '#/slide/48');
    await expect(control(other).getByRole('status')).toHaveText('Available offline', { timeout: 120_000 });
    expect(problems).toEqual([]);
    await normal.close();
  });

  test('the first visit to a text slide transfers at most 300 KB (gzipped), the worker installed', async ({ browser }) => {
    const host: Host = await startStaticServer({ dir: DIST });
    let bytes = 0;
    const files: string[] = [];
    // Counted as the server writes them (before its own handler runs: prependListener).
    host.server.prependListener('request', (req, res) => {
      let sent = 0;
      const { write, end } = res;
      const count = (chunk: unknown) => (sent += typeof chunk === 'string' ? Buffer.byteLength(chunk) : chunk instanceof Uint8Array ? chunk.length : 0);
      res.write = ((chunk: unknown, ...rest: unknown[]) => (count(chunk), (write as (...a: unknown[]) => boolean).call(res, chunk, ...rest))) as typeof res.write;
      res.end = ((chunk?: unknown, ...rest: unknown[]) => (count(chunk), (end as (...a: unknown[]) => typeof res).call(res, chunk, ...rest))) as typeof res.end;
      res.on('finish', () => {
        bytes += sent;
        files.push(`${sent}\t${req.url}`);
      });
    });
    try {
      const problems: string[] = [];
      const { context, page } = await controlledPage(browser, host.url, problems, '#/slide/47');
      // The control shows once the worker has cached what the page loaded before it took over.
      await expect(control(page)).toHaveAttribute('data-auto', 'first-step');
      await page.waitForLoadState('networkidle');
      console.log(`[offline] first visit of #/slide/47: ${files.length} responses, ${(bytes / 1000).toFixed(1)} KB\n  ${files.join('\n  ')}`);
      expect(bytes).toBeLessThanOrEqual(300_000);
      expect(problems).toEqual([]);
      await context.close();
    } finally {
      await host.close();
    }
  });

  test('two deployments on one origin both work offline after visiting both', async ({ browser }) => {
    const root = mkdtempSync(join(tmpdir(), 'two-deployments-'));
    symlinkSync(DIST, join(root, 'a'));
    symlinkSync(DIST, join(root, 'b'));
    const host: Host = await startStaticServer({ dir: root });
    try {
      const problems: string[] = [];
      const context = await watchedContext(browser, host.url, problems, true);
      const page = await context.newPage();
      for (const site of ['a/', 'b/']) {
        await page.goto(`${host.url}${site}#/slide/47`);
        await page.locator('main#main[data-route]:not([aria-busy])').waitFor();
        expect(await waitForServiceWorker(page)).toBe(host.url + site);
        await expect(control(page)).toBeVisible();
      }
      const names = Object.keys(await cacheContents(page));
      for (const site of ['a/', 'b/']) expect(names.filter((n) => n.endsWith('-' + host.url + site))).toHaveLength(2);
      await context.setOffline(true);
      for (const site of ['a/', 'b/']) {
        await page.goto(`${host.url}${site}#/slide/47`);
        await page.locator('main#main[data-route]:not([aria-busy])').waitFor();
        await expect(page.locator('.load-error'), `/${site} offline`).toHaveCount(0);
        await expect(page.locator('main#main h1, main#main h2').first()).toBeVisible();
      }
      expect(problems).toEqual([]);
      await context.close();
    } finally {
      await host.close();
      rmSync(root, { recursive: true, force: true });
    }
  });

  test.describe('a tab opened before an update', () => {
    let root = '';
    let host: Host;
    test.beforeEach(async ({}, testInfo) => {
      root = mkdtempSync(join(tmpdir(), 'update-'));
      // One test edits one slide (its chunk and the chunks that name it change); the others change every file.
      makeBuildB(DIST, join(root, 'B'), testInfo.title.includes('unchanged') ? (f) => /^47-[A-Za-z0-9_-]{8}\.js$/.test(f) : undefined);
      symlinkSync(DIST, join(root, 'site'));
      host = await startStaticServer({ dir: join(root, 'site') });
    });
    test.afterEach(async () => {
      await host.close();
      rmSync(root, { recursive: true, force: true });
    });
    const swapToB = () => {
      rmSync(join(root, 'site'));
      symlinkSync(join(root, 'B'), join(root, 'site'));
    };
    const entryScript = (page: Page) => page.evaluate(() => document.querySelector<HTMLScriptElement>('script[type=module][src*="/index-"]')!.src);

    test('keeps every route working after "Make available offline", shows the reload note, and Reload gets the new version', async ({ browser }) => {
      const problems: string[] = [];
      const { context, page } = await controlledPage(browser, host.url, problems, '#/slide/40', true);
      await makeAvailableOffline(page);
      const scriptA = await entryScript(page);
      swapToB();
      expect((await page.request.get(scriptA)).status(), "build A's files are gone from the host").toBe(404);
      await page.evaluate(async () => (await navigator.serviceWorker.getRegistration())!.update());
      const note = page.locator('.update-note');
      await expect(note).toBeVisible({ timeout: 30_000 });
      await expect(note).toHaveText(/A new version of the course is ready/);
      // Routes the tab has never shown, in the same page (hash navigation: the old version's code).
      for (const { hash, shows } of ROUTES) {
        await page.evaluate((h) => (location.hash = h), hash);
        await page.waitForFunction((h) => document.querySelector('main#main')?.getAttribute('data-route') === h, hash);
        await expect(page.locator('.load-error'), `${hash} in the old tab`).toHaveCount(0);
        await shows(page);
      }
      expect(await entryScript(page)).toBe(scriptA);
      await note.getByRole('button', { name: 'Reload' }).click();
      await page.waitForFunction((a) => document.querySelector<HTMLScriptElement>('script[type=module][src*="/index-"]')?.src !== a, scriptA, { timeout: 30_000 });
      expect(await entryScript(page)).toMatch(/index-[A-Za-z0-9_-]{8}b\.js$/);
      await page.locator('main#main[data-route]:not([aria-busy])').waitFor();
      await expect(page.locator('.update-note')).toBeHidden();
      await expect(page.locator('.load-error')).toHaveCount(0);
      expect(problems).toEqual([]);
      await context.close();
    });

    test('offers the new version instead of an error for a route whose files the host no longer has', async ({ browser }) => {
      const problems: string[] = [];
      const { context, page } = await controlledPage(browser, host.url, problems, '#/slide/47', true);
      await expect(control(page)).toBeVisible();
      swapToB();
      await page.evaluate(() => (location.hash = '#/exercise/left-90'));
      const offer = page.getByRole('alert').filter({ hasText: 'A new version of the course is ready' });
      await expect(offer).toBeVisible({ timeout: 30_000 });
      await expect(page.locator('.update-note')).toBeVisible();
      await offer.getByRole('button', { name: 'Reload' }).click();
      await expect(page.getByRole('textbox', { name: /^Answer/ })).toBeVisible({ timeout: 30_000 });
      expect(await entryScript(page)).toMatch(/index-[A-Za-z0-9_-]{8}b\.js$/);
      // The failed chunk of build A is the one expected message.
      expect(problems.filter((p) => !/Failed to fetch dynamically imported module|404/.test(p))).toEqual([]);
      await context.close();
    });

    test('a second tab of the old version keeps every route after Reload in the first', async ({ browser }) => {
      const problems: string[] = [];
      const context = await watchedContext(browser, host.url, problems, true);
      const first = await context.newPage();
      await openRoute(first, '#/slide/40');
      expect(await waitForServiceWorker(first)).toBe(host.url);
      await makeAvailableOffline(first);
      const second = await context.newPage();
      await openRoute(second, '#/slide/47');
      await expect(control(second)).toBeVisible();
      const scriptA = await entryScript(second);
      swapToB();
      await first.evaluate(async () => (await navigator.serviceWorker.getRegistration())!.update());
      await expect(first.locator('.update-note')).toBeVisible({ timeout: 30_000 });
      await first.locator('.update-note').getByRole('button', { name: 'Reload' }).click();
      await first.waitForFunction((a) => document.querySelector<HTMLScriptElement>('script[type=module][src*="/index-"]')?.src !== a, scriptA, { timeout: 30_000 });
      // The new worker controls the second tab too now: it offers the reload and still finds build A's files.
      await expect(second.locator('.update-note')).toBeVisible({ timeout: 30_000 });
      for (const { hash, shows } of ROUTES) {
        await second.evaluate((h) => (location.hash = h), hash);
        await second.waitForFunction((h) => document.querySelector('main#main')?.getAttribute('data-route') === h, hash);
        await expect(second.locator('.load-error'), `${hash} in the second tab`).toHaveCount(0);
        await shows(second);
      }
      expect(await entryScript(second)).toBe(scriptA);
      expect(problems).toEqual([]);
      await context.close();
    });

    test('the new version copies the unchanged files from the old one instead of downloading them', async ({ browser }) => {
      let bytes = 0;
      host.server.prependListener('request', (_req: unknown, res: import('node:http').ServerResponse) => {
        const { end } = res;
        res.end = ((chunk?: unknown, ...rest: unknown[]) => {
          if (chunk instanceof Uint8Array) bytes += chunk.length;
          return (end as (...a: unknown[]) => typeof res).call(res, chunk, ...rest);
        }) as typeof res.end;
        res.on('pipe', () => (bytes += Number(res.getHeader('content-length') ?? 0)));
      });
      const problems: string[] = [];
      const { context, page } = await controlledPage(browser, host.url, problems, '#/slide/40', true);
      await makeAvailableOffline(page);
      swapToB();
      bytes = 0;
      await page.evaluate(async () => (await navigator.serviceWorker.getRegistration())!.update());
      await page.locator('.update-note').getByRole('button', { name: 'Reload' }).click();
      await page.waitForFunction(() => /index-[A-Za-z0-9_-]{8}b\.js$/.test(document.querySelector<HTMLScriptElement>('script[type=module][src*="/index-"]')?.src ?? ''), undefined, { timeout: 30_000 });
      await expect(control(page)).toBeVisible({ timeout: 30_000 });
      await makeAvailableOffline(page);
      const course = MANIFEST.course.reduce((sum, e) => sum + e.bytes, 0);
      console.log(`[offline] update to a build with one slide edited: ${(bytes / 1000).toFixed(1)} KB downloaded (whole course ${(course / 1000).toFixed(0)} KB)`);
      // An edited slide renames its chunk and, by the hash cascade, the chunks that import it and theirs (the
      // entry among them): about 30 % of the course here; without the copy it would be all of it again.
      expect(bytes).toBeLessThan(course / 2);
      const names = Object.keys(await cacheContents(page)).filter((n) => n.startsWith('rotations-course-'));
      expect(names, "the old build's course cache is gone once the new one is complete").toHaveLength(1);
      await context.setOffline(true);
      for (const { hash } of ROUTES) await expectRouteWorks(page, hash);
      expect(problems).toEqual([]);
      await context.close();
    });
  });
});

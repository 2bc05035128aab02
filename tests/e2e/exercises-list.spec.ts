/**
 * The exercise list, a fixture exercise added as a file, seeded variants and the printable sheet.
 *
 * An instructor adds an exercise by adding a file; to prove that end to end this spec builds its own
 * copy of the site with one more exercise directory (EXERCISES_EXTRA_DIR, read by the exercises
 * plugin) holding tests/fixtures/exercises/extra/fixture-spin.md, and serves that copy itself.
 */
import { execFileSync } from 'node:child_process';
import { createReadStream, existsSync, mkdtempSync, rmSync, statSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { tmpdir } from 'node:os';
import { dirname, extname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { axeViolations } from './axe';
import type { Page } from '@playwright/test';
import { discoverExercises } from '../../build/exercises/discover';
import { test, expect } from './fixtures';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const FIXTURE_DIR = join(ROOT, 'tests/fixtures/exercises/extra');
let outDir = '';
let server: Server | undefined;
let base = '';

const TYPES: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.woff2': 'font/woff2',
  '.json': 'application/json',
  '.webmanifest': 'application/manifest+json',
};

test.describe.configure({ mode: 'serial' });

test.beforeAll(async () => {
  test.setTimeout(180_000);
  outDir = mkdtempSync(join(tmpdir(), 'exercises-e2e-'));
  execFileSync('npx', ['vite', 'build', '--outDir', outDir, '--emptyOutDir', '--logLevel', 'error'], {
    cwd: ROOT,
    env: { ...process.env, EXERCISES_EXTRA_DIR: FIXTURE_DIR, VITE_CONFIG_NATIVE_IGNORE_WARNING: 'true' },
    stdio: 'pipe',
  });
  // A plain static server, as a static host would serve the site.
  server = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    let file = join(outDir, path);
    if (!file.startsWith(outDir) || !existsSync(file)) return void res.writeHead(404).end();
    if (statSync(file).isDirectory()) file = join(file, 'index.html');
    res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' });
    createReadStream(file).pipe(res);
  });
  await new Promise<void>((done) => server!.listen(0, '127.0.0.1', done));
  const address = server.address();
  base = `http://127.0.0.1:${typeof address === 'object' && address ? address.port : 0}/`;
});

test.afterAll(async () => {
  await new Promise<void>((done) => (server ? server.close(() => done()) : done()));
  if (outDir) rmSync(outDir, { recursive: true, force: true });
});

async function open(page: Page, hash: string): Promise<void> {
  await page.goto(`${base}${hash}`);
  await page.locator('main#main').waitFor();
  await expect(page.locator('main#main > .loading')).toHaveCount(0);
}

test('a fixture exercise added as a file appears in the list, under its slide, and opens at its route', async ({ page }) => {
  await open(page, '#/exercises');
  await expect(page.getByRole('heading', { level: 1, name: 'Exercises' })).toBeVisible();
  const link = page.getByRole('link', { name: 'Fixture spin about the up axis' });
  await expect(link).toHaveAttribute('href', '#/exercise/fixture-spin');
  const item = page.locator('.exercise-item[data-exercise="fixture-spin"]');
  await expect(item).toContainText('hard · about 2 min · quaternion · 12 variants');
  await expect(item).toContainText('Not started');
  // Grouped with the other slide-55 exercises.
  const group = page.locator('.exercise-group', { has: page.getByRole('heading', { name: /Slide 55/ }) });
  await expect(group.locator('[data-exercise="fixture-spin"]')).toHaveCount(1);
  await link.click();
  await expect(page).toHaveURL(/#\/exercise\/fixture-spin$/);
  await expect(page.getByRole('heading', { level: 1, name: 'Fixture spin about the up axis' })).toBeVisible();
  await expect(page.getByText(/Spin the model by \d+° about the up axis/)).toBeVisible();
});

test('the slide and tag filters narrow the list and live in the URL', async ({ page }) => {
  await open(page, '#/exercises');
  const total = await page.locator('.exercise-item').count();
  expect(total).toBeGreaterThanOrEqual(14);
  await page.getByLabel('Slide').selectOption('59');
  await expect(page).toHaveURL(/#\/exercises\?slide=59$/);
  await expect(page.locator('.exercise-group h2')).toHaveText([/Slide 59/]);
  await expect(page.locator('[data-exercise="left-90"]')).toHaveCount(1);
  await expect(page.locator('[data-exercise="fixture-spin"]')).toHaveCount(0);
  await page.getByLabel('Slide').selectOption('');
  const tag = page.getByRole('group', { name: 'Tags' }).getByRole('button', { name: 'fixture-tag' });
  await tag.click();
  await expect(page).toHaveURL(/tag=fixture-tag/);
  await expect(page.getByRole('group', { name: 'Tags' }).getByRole('button', { name: 'fixture-tag' })).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('.exercise-item')).toHaveCount(1);
  await expect(page.getByRole('status').filter({ hasText: 'Showing 1 of' })).toBeVisible();
  await page.reload();
  await expect(page.locator('.exercise-item')).toHaveCount(1);
  await page.getByRole('button', { name: 'Show all' }).click();
  await expect(page.locator('.exercise-item')).toHaveCount(total);
});

test('progress saved by the widget shows in the list; corrupted storage reads as not started', async ({ page }) => {
  await open(page, '#/exercises');
  await page.evaluate(() => {
    localStorage.setItem('rotations:exercise:left-90', JSON.stringify({ attempts: 3, solved: true }));
    localStorage.setItem('rotations:exercise:turnabout', JSON.stringify({ attempts: 2, solved: false }));
    localStorage.setItem('rotations:exercise:identity', '{not json');
  });
  await page.reload();
  await expect(page.locator('[data-exercise="left-90"] .progress')).toHaveText('✓ Solved · 3 attempts');
  await expect(page.locator('[data-exercise="turnabout"] .progress')).toHaveText('Not solved yet · 2 attempts');
  await expect(page.locator('[data-exercise="identity"] .progress')).toHaveText('Not started');
  await expect(page.getByRole('status').filter({ hasText: 'You have solved 1' })).toBeVisible();
  await page.getByLabel('Status').selectOption('solved');
  await expect(page.locator('.exercise-item')).toHaveCount(1);
});

test('a seeded variant shows the same numbers after a reload, and another seed other numbers', async ({ page }) => {
  const angleOf = async () => {
    const text = await page.getByText(/Spin the model by \d+° about the up axis/).textContent();
    return Number(/by (\d+)°/.exec(text ?? '')?.[1]);
  };
  await open(page, '#/exercise/fixture-spin?seed=7');
  const first = await angleOf();
  expect(first).toBeGreaterThanOrEqual(10);
  await page.reload();
  await expect(page.getByText(/Spin the model by \d+°/)).toBeVisible();
  expect(await angleOf()).toBe(first);
  await open(page, '#/exercise/fixture-spin?seed=8');
  expect(await angleOf()).not.toBe(first);

  // The randomized shipped exercise too: left-turn's angle is in the prompt.
  await open(page, '#/exercise/left-turn?seed=3');
  const prompt = await page.getByText(/a turn of \d+° to the left/).textContent();
  await page.reload();
  await expect(page.getByText(/a turn of \d+° to the left/)).toHaveText(prompt ?? '');
});

test('the printable sheet renders prompts only, or prompts with solutions, and prints without the site chrome', async ({ page }) => {
  await open(page, '#/exercises?print=prompts&slide=59');
  await expect(page.getByRole('heading', { level: 1, name: 'Exercises' })).toBeVisible();
  const items = page.locator('.sheet-item');
  await expect(items.first()).toBeVisible();
  const count = await items.count();
  expect(count).toBeGreaterThanOrEqual(9);
  await expect(page.getByRole('heading', { level: 2, name: '1. The turnabout quaternion' })).toBeVisible();
  await expect(page.locator('.sheet-item .katex').first()).toBeVisible();
  await expect(page.getByRole('heading', { name: 'Solution' })).toHaveCount(0);
  await expect(page.getByRole('button', { name: 'Print' })).toBeVisible();

  await page.getByRole('link', { name: 'With solutions' }).click();
  await expect(page).toHaveURL(/print=solutions/);
  await expect(page.getByRole('heading', { level: 1, name: 'Exercises with solutions' })).toBeVisible();
  await expect(page.getByRole('heading', { level: 3, name: 'Solution' })).toHaveCount(count);
  await expect(page.locator('[data-exercise="left-90"] .sheet-answer')).toContainText('(sqrt(2)/2)(j + 1)');

  await page.emulateMedia({ media: 'print' });
  await expect(page.locator('.site-header')).toBeHidden();
  await expect(page.getByRole('button', { name: 'Print' })).toBeHidden();
  await expect(page.getByRole('heading', { level: 2, name: '1. The turnabout quaternion' })).toBeVisible();
  const pdf = await page.pdf({ format: 'A4' });
  expect(pdf.byteLength).toBeGreaterThan(10_000);
});

test('a randomized exercise on the sheet names its variant, and ?seed picks it', async ({ page }) => {
  await open(page, '#/exercises?print=solutions&seed=4&tag=fixture-tag');
  const item = page.locator('.sheet-item[data-exercise="fixture-spin"]');
  await expect(item.locator('.sheet-where')).toContainText('variant 4 of 12 (#/exercise/fixture-spin?seed=4)');
  const sheetAngle = /by (\d+)°/.exec((await item.locator('.sheet-prompt').textContent()) ?? '')?.[1];
  await open(page, '#/exercise/fixture-spin?seed=4');
  await expect(page.getByText(`Spin the model by ${sheetAngle}° about the up axis`)).toBeVisible();
});

for (const colorScheme of ['light', 'dark'] as const) {
  test(`the filtered list and the sheet with solutions pass axe (${colorScheme} theme)`, async ({ page }) => {
    test.setTimeout(120_000);
    await page.emulateMedia({ colorScheme });
    // The sheet with solutions holds everything the prompts-only sheet does, and more.
    for (const hash of ['#/exercises?tag=quaternions', '#/exercises?print=solutions&slide=59']) {
      await open(page, hash);
      await expect(page.locator('.exercise-item, .sheet-item').first()).toBeVisible();
      expect(await axeViolations(page, hash)).toEqual([]);
    }
  });
}

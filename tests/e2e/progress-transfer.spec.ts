/**
 * Progress export and import on the exercise list: a student solves one exercise and tries another,
 * downloads the progress file, storage is cleared (another device), the file is imported and every
 * exercise's state is back. A file that is not ours is refused with a clear message, losing nothing.
 */
import { readFileSync, writeFileSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from '@playwright/test';
import { test, expect, openRoute } from './fixtures';

async function answer(page: Page, id: string, text: string): Promise<void> {
  await openRoute(page, `#/exercise/${id}`);
  await page.getByRole('textbox', { name: /^Answer/ }).first().fill(text);
  await page.getByRole('button', { name: 'Check' }).click();
  await expect(page.locator('.exercise-status')).not.toHaveAttribute('data-state', 'idle');
}

const states = (page: Page) => page.locator('.exercise-item[data-exercise]').evaluateAll((items) => items.map((i) => `${(i as HTMLElement).dataset.exercise}: ${i.querySelector('.progress')?.textContent}`));

test('export → clear storage → import restores every exercise; a foreign file is refused and changes nothing', async ({ page }) => {
  test.slow();
  await answer(page, 'left-90', '(1 - j)/sqrt(2)');
  await answer(page, 'left-90', 'cos(45°) + sin(45°) j');
  await expect(page.locator('.exercise-status')).toHaveText(/^Correct/);
  await answer(page, 'complex-i-squared', '1');

  await openRoute(page, '#/exercises');
  const before = await states(page);
  expect(before.filter((s) => !s.endsWith('Not started')).length).toBe(2);
  const downloading = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Download my progress' }).click();
  const file = await (await downloading).path();
  const json = JSON.parse(readFileSync(file, 'utf8'));
  expect(json.format).toBe('rotations-lecture-progress');
  expect(json.exercises.find((e: { id: string }) => e.id === 'left-90')).toMatchObject({ status: 'solved', attempts: 2, lastAnswers: { answer: 'cos(45°) + sin(45°) j' } });

  // Another device: nothing stored.
  await page.evaluate(() => localStorage.clear());
  await page.reload();
  await expect(page.locator('.exercise-item .progress.new').first()).toBeVisible();
  expect((await states(page)).every((s) => s.endsWith('Not started'))).toBe(true);

  // A file that is not ours: refused, nothing changes.
  const dir = mkdtempSync(join(tmpdir(), 'progress-'));
  writeFileSync(join(dir, 'notes.json'), '{"name":"my notes"}');
  await page.locator('#progress-import').setInputFiles(join(dir, 'notes.json'));
  await expect(page.locator('.transfer-status')).toContainText('"notes.json": This file is not a progress file of this lecture');
  await expect(page.locator('.transfer-status')).toContainText('Nothing was changed');
  expect((await states(page)).every((s) => s.endsWith('Not started'))).toBe(true);

  await page.locator('#progress-import').setInputFiles(file);
  await expect(page.locator('.transfer-status')).toContainText('Imported the progress of 2 exercises');
  expect(await states(page)).toEqual(before);

  // The printable summary shows the same.
  await page.getByRole('link', { name: 'Printable summary' }).click();
  const row = page.locator('tr[data-exercise="left-90"]');
  await expect(row).toContainText('Solved');
  await expect(row).toContainText('100 %');
  await expect(row).toContainText('cos(45°) + sin(45°) j');
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.screenshot({ path: '/tmp/olms/summary-desktop.png', fullPage: false });
  await openRoute(page, '#/exercises');
  await page.setViewportSize({ width: 375, height: 812 });
  await page.locator('.progress-transfer').scrollIntoViewIfNeeded();
  await page.screenshot({ path: '/tmp/olms/transfer-phone.png' });
});

/**
 * The demo contract, for every registered demo (the folders of src/demos): it renders something that
 * is not blank, its first control works from the keyboard, it fits a 375 px phone, it is embedded in
 * its slide, and a bad deep link is ignored with a message instead of an error.
 */
import { demoFolderNames, slidesWithDemo } from '../../../build/demo-folders';
import { test, expect, openRoute } from '../fixtures';
import { pixelStats } from '../demo-pixels';

for (const name of demoFolderNames()) {
  test.describe(`demo ${name}`, () => {
    test('renders a picture that is not blank', async ({ page }) => {
      await openRoute(page, `#/demo/${name}`);
      const demo = page.locator('main section.demo');
      await expect(demo).toBeVisible();
      await expect(demo.locator('.demo-description')).not.toBeEmpty();
      const canvas = demo.locator('.demo-figure canvas');
      if ((await canvas.count()) > 0) await expect(demo.locator('.demo-figure')).toHaveAttribute('data-frames', /^[1-9]/);
      const stats = await pixelStats(page, demo.locator('.demo-figure'));
      expect(stats.distinct).toBeGreaterThan(20);
      expect(stats.dominant).toBeLessThan(0.97);
    });

    test('its first control works from the keyboard', async ({ page }) => {
      await openRoute(page, `#/demo/${name}`);
      const demo = page.locator('main section.demo');
      const control = demo.locator('input, select, button').first();
      await control.focus();
      await expect(control).toBeFocused();
      const describe = async () => (await demo.locator('.demo-panel').innerText()).trim();
      const before = await describe();
      const tag = await control.evaluate((el) => `${el.tagName}:${(el as HTMLInputElement).type ?? ''}`);
      if (tag === 'INPUT:range') {
        // Step away from the end the slider starts at (double-cover's α starts at its minimum, 0°).
        const atMax = await control.evaluate((el) => Number((el as HTMLInputElement).value) >= Number((el as HTMLInputElement).max));
        for (let i = 0; i < 5; i++) await page.keyboard.press(atMax ? 'ArrowLeft' : 'ArrowRight');
      } else if (tag.startsWith('SELECT')) await page.keyboard.press('ArrowDown');
      else await page.keyboard.press(tag === 'INPUT:text' ? 'End' : 'Enter');
      if (tag === 'INPUT:range' || tag.startsWith('SELECT') || tag.startsWith('BUTTON')) await expect.poll(describe).not.toBe(before);
    });

    test('fits a 375 px phone without sideways scrolling', async ({ page }) => {
      await page.setViewportSize({ width: 375, height: 812 });
      await openRoute(page, `#/demo/${name}`);
      await expect(page.locator('main section.demo')).toBeVisible();
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
      expect(overflow).toBeLessThanOrEqual(0);
    });

    test('is embedded in its slide', async ({ page }) => {
      const slides = slidesWithDemo(name);
      expect(slides.length, `a slide places <rotation-demo name="${name}">`).toBeGreaterThan(0);
      await openRoute(page, `#/slide/${slides[0]}`);
      const element = page.locator(`rotation-demo[name="${name}"]`).first();
      await element.scrollIntoViewIfNeeded();
      await expect(element).toHaveAttribute('data-state', 'mounted');
      await expect(element.locator('section.demo')).toBeVisible();
    });

    test('a bad deep link is ignored with a message', async ({ page }) => {
      // Every demo documents at least one key; "%%" is no value any of them accepts.
      await openRoute(page, `#/demo/${name}?${await firstKey(name)}=%25%25`);
      const demo = page.locator('main section.demo');
      await expect(demo.getByRole('note').filter({ hasText: 'Ignored in the link' })).toBeVisible();
      await expect(demo.locator('.demo-description')).toContainText('Ignored in the link');
    });
  });
}

/** The first documented deep-link key of a demo, read from its meta.ts text. */
async function firstKey(name: string): Promise<string> {
  const { readFileSync } = await import('node:fs');
  const source = readFileSync(new URL(`../../../src/demos/${name}/meta.ts`, import.meta.url), 'utf8');
  return /key: '([^']+)'/.exec(source)![1]!;
}

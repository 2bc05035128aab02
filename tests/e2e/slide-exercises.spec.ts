import { test, expect, openRoute } from './fixtures';

test('an exercise file that names a slide appears on that slide, gradable there', async ({ page }) => {
  await openRoute(page, '#/slide/54');
  const section = page.getByRole('region', { name: 'Exercises on this slide' });
  await expect(section).toBeVisible();
  await section.scrollIntoViewIfNeeded();
  await expect(section.getByRole('button', { name: 'Check' }).first()).toBeVisible({ timeout: 15_000 });
});

test('slide 59 places its own exercises in the text and lists only the others after it', async ({ page }) => {
  await openRoute(page, '#/slide/59');
  const section = page.getByRole('region', { name: 'Exercises on this slide' });
  // match-orientation names slide 59 but is not written into the slide's text.
  await expect(section.locator('rotation-exercise')).toHaveCount(1);
  await expect(section.locator('rotation-exercise')).toHaveAttribute('name', 'match-orientation');
});

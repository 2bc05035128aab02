import { test, expect, openRoute } from './fixtures';

test('the home page opens the first slide with the lecture title in the header', async ({ page }) => {
  await openRoute(page, '#/');
  await expect(page.locator('.site-title')).toHaveText('Representations of 3D rotations');
  await expect(page.getByRole('heading', { level: 1 })).toBeVisible();
  await expect(page).toHaveTitle(/Representations of 3D rotations/);
});

test('every route kind renders a page with a heading', async ({ page }) => {
  for (const hash of ['#/slide/40', '#/demo/complex-plane', '#/exercises']) {
    await openRoute(page, hash);
    await expect(page.getByRole('heading', { level: 1 }).first()).toBeVisible();
    await expect(page.locator('.not-found')).toHaveCount(0);
  }
});

test('an unknown route shows the not-found view naming the route, with a link home', async ({ page }) => {
  for (const [hash, words] of [
    ['#/nowhere', '"nowhere" is not a page'],
    ['#/slide/abc', '"abc" is not a slide number'],
    ['#/slide/999', 'there is no slide 999'],
    ['#/demo/teapot', 'no demo named "teapot"'],
    ['#/exercise/no-such-exercise', 'no exercise'],
  ] as const) {
    await openRoute(page, hash);
    const view = page.locator('.not-found');
    await expect(view).toContainText(words);
    await expect(view.getByRole('link', { name: /first slide/ })).toHaveAttribute('href', '#/');
  }
});

test('back and forward keep the place, and reload stays on the page', async ({ page }) => {
  await openRoute(page, '#/slide/40');
  await page.getByRole('navigation', { name: 'Site' }).getByRole('link', { name: 'Exercises' }).click();
  await expect(page).toHaveURL(/#\/exercises$/);
  await page.goBack();
  await expect(page).toHaveURL(/#\/slide\/40$/);
  await page.goForward();
  await expect(page).toHaveURL(/#\/exercises$/);
  await expect(page.getByRole('heading', { level: 1 })).toHaveText(/Exercises/);
  await page.reload();
  await expect(page.getByRole('heading', { level: 1 })).toHaveText(/Exercises/);
});

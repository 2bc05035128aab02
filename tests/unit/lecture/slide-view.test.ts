// @vitest-environment happy-dom
import slideIndex from 'virtual:slides-index';
import { afterEach, describe, expect, test, vi } from 'vitest';
import { mountView } from '../../../src/lecture/slide-view';
import type { AppContext, PageRoute, ViewHandle } from '../../../src/ui/view';

const slide = (n: number, query: Record<string, string> = {}): PageRoute => ({ kind: 'slide', slide: n, query });

function fakeApp() {
  const app = { navigate: vi.fn(), setTitle: vi.fn(), announce: vi.fn(), showNotFound: vi.fn() } satisfies AppContext;
  return app;
}

let handle: ViewHandle | undefined;
afterEach(() => {
  handle?.dispose();
  handle = undefined;
});

async function mounted(n: number, query: Record<string, string> = {}) {
  const host = document.createElement('main');
  document.body.replaceChildren(host);
  const app = fakeApp();
  handle = await mountView(host, slide(n, query), app);
  await vi.waitFor(() => expect(host.querySelector('article.slide h1')).not.toBeNull());
  return { host, app };
}

const press = (key: string, target: EventTarget = document.body, init: KeyboardEventInit = {}) =>
  target.dispatchEvent(new KeyboardEvent('keydown', { key, bubbles: true, cancelable: true, ...init }));

describe('the deck view', () => {
  test('shows the slide with its one h1 and sets the document title', async () => {
    const { host, app } = await mounted(47);
    expect(host.querySelectorAll('h1')).toHaveLength(1);
    expect(host.querySelector('h1')!.textContent).toBe('Quaternions: operations how-to');
    expect(app.setTitle).toHaveBeenCalledWith('47. Quaternions: operations how-to');
    expect(host.querySelector('.deck-status')!.textContent).toBe(`Slide 47 · ${slideIndex.findIndex((s) => s.n === 47) + 1} of ${slideIndex.length}`);
  });

  test('keys navigate through the app contract; Home/End go to the ends', async () => {
    const { app } = await mounted(47);
    press('ArrowRight');
    expect(app.navigate).toHaveBeenLastCalledWith('#/slide/48');
    press('PageUp');
    expect(app.navigate).toHaveBeenLastCalledWith('#/slide/46');
    press(' ');
    expect(app.navigate).toHaveBeenLastCalledWith('#/slide/48');
    press('End');
    expect(app.navigate).toHaveBeenLastCalledWith('#/slide/74');
    press('Home');
    expect(app.navigate).toHaveBeenLastCalledWith('#/slide/40');
  });

  test('keys typed in a text field do not turn the slide', async () => {
    const { host, app } = await mounted(52);
    const input = document.createElement('input');
    host.querySelector('.slide-body')!.append(input);
    press('ArrowRight', input);
    press(' ', input);
    press('End', input);
    expect(app.navigate).not.toHaveBeenCalled();
  });

  test('update() shows the next slide in place, settles once it stands, and announces it', async () => {
    const { host, app } = await mounted(40);
    const deck = host.querySelector('.deck');
    expect(await handle!.update!(slide(41))).toBe(true);
    // No waiting: the promise settles only once the new slide is in the page (the shell's ready mark).
    expect(host.querySelector('h1')!.textContent).toBe('A flashback: Complex Numbers in a nutshell 1/3');
    expect(host.querySelector('.deck')).toBe(deck);
    expect(app.announce).toHaveBeenCalledWith(expect.stringContaining('Slide 41'));
    expect(host.querySelectorAll('article.slide')).toHaveLength(1);
  });

  test('the overview lists every slide with number and title', async () => {
    const { host } = await mounted(40);
    const links = [...host.querySelectorAll<HTMLAnchorElement>('.overview-list a')];
    expect(links.map((a) => Number(a.dataset.n))).toEqual(slideIndex.map((s) => s.n));
    expect(links[0].textContent).toContain('40');
    expect(links[0].textContent).toContain('Representations of 3D rotations');
    expect(links[0].getAttribute('aria-current')).toBe('page');
  });

  test('presenter view shows the speaker notes; the student view does not have them at all', async () => {
    const student = await mounted(43);
    expect(student.host.querySelector('.presenter-notes')).toBeNull();
    handle!.dispose();
    const presenter = await mounted(43, { presenter: '' });
    expect(presenter.host.querySelector('.presenter-notes')!.textContent).toContain('Use the demo');
    expect(presenter.host.querySelector('.presenter-next')!.textContent).toContain('Next: 44.');
  });

  test('the print view renders every slide, with demos described instead of mounted', async () => {
    const host = document.createElement('main');
    document.body.replaceChildren(host);
    handle = await mountView(host, slide(40, { print: '' }), fakeApp());
    await vi.waitFor(() => expect(host.querySelectorAll('article.slide')).toHaveLength(slideIndex.length), { timeout: 10_000 });
    expect(host.querySelectorAll('rotation-demo')).toHaveLength(0);
    expect(host.querySelectorAll('.demo-print').length).toBeGreaterThanOrEqual(12);
    expect(host.querySelectorAll('rotation-exercise')).toHaveLength(0);
  });
});

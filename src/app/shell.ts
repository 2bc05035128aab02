/**
 * The app shell: header with the lecture title and navigation, one main outlet, hash routing.
 * Each route kind's view is imported lazily, so a text slide loads neither three.js nor the exercise engine.
 */
import slideIndex from 'virtual:slides-index';
import { DEMO_NAMES, DEMO_TITLES } from '../demos/names';
import { h } from '../ui/dom';
import { ALL_MATH_FONTS, preloadMathFonts } from './math-fonts';
import { renderNotFound } from './not-found';
import { newVersionReady, reloadToNewVersion } from './offline';
import { parseRoute } from './router';
import type { AppContext, MountView, PageRoute, Route, ViewHandle } from '../ui/view';

/** The lecture's title, shown in the header and in every document title. */
export const SITE_TITLE = 'Representations of 3D rotations';

const VIEW_MODULES: Record<PageRoute['kind'], () => Promise<{ mountView: MountView }>> = {
  slide: () => import('../lecture/slide-view'),
  demo: () => import('../demos/demo-view'),
  exercise: () => import('../exercises/exercise-view'),
  exercises: () => import('../exercises/list-view'),
  practice: () => import('../exercises/practice-view'),
  class: () => import('../exercises/class-view'),
};

/** Starts the app in `root`: builds the shell, shows the current route and follows hash changes. */
export function startApp(root: HTMLElement): void {
  const live = h('div', { class: 'visually-hidden', 'aria-live': 'polite', 'aria-atomic': 'true', id: 'announcer' });
  const main = h('main', { id: 'main', tabindex: '-1' });
  root.replaceChildren(
    h('a', { class: 'skip-link', href: '#main', 'data-skip': 'true' }, 'Skip to content'),
    renderHeader(),
    main,
    live,
  );
  // The skip link targets an element id, not a route: focus the main element instead of routing.
  root.querySelector('.skip-link')?.addEventListener('click', (event) => {
    event.preventDefault();
    main.focus();
  });

  let current: { kind: Route['kind']; handle: ViewHandle } | undefined;
  let generation = 0;

  const app: AppContext = {
    navigate(hash, options) {
      if (options?.replace) history.replaceState(null, '', hash);
      else history.pushState(null, '', hash);
      void show();
    },
    setTitle(title) {
      document.title = `${title} · ${SITE_TITLE}`;
    },
    announce(text) {
      live.textContent = '';
      // A fresh text node after clearing makes screen readers announce repeated messages too.
      requestAnimationFrame(() => (live.textContent = text));
    },
    showNotFound(path, reason) {
      current?.handle.dispose();
      current = undefined;
      renderNotFound(main, path, reason);
      app.setTitle('Page not found');
    },
  };

  async function show(): Promise<void> {
    const hash = location.hash;
    const route = parseRoute(hash, { slides: slideIndex.map((s) => s.n), demos: DEMO_NAMES });
    const mine = ++generation;
    // aria-busy while a view loads (screen readers wait for it); data-route names the view shown once
    // it is in place, so a script or test that changed the hash knows when the new page stands.
    main.setAttribute('aria-busy', 'true');
    const settled = (): void => {
      if (mine !== generation) return;
      main.dataset.route = hash;
      main.removeAttribute('aria-busy');
    };
    markCurrentNav(route);
    // The math fonts are asked for before the view's code, so that they are in by its first layout.
    if (route.kind === 'slide') preloadMathFonts(slideIndex.find((s) => s.n === route.slide)?.mathFonts ?? []);
    else if (route.kind === 'exercise') preloadMathFonts(ALL_MATH_FONTS);
    // The view's kind is known before its code arrives: main takes that view's width at once (the page
    // does not shift sideways when the view replaces "Loading…"), and a not-found page drops the deck's.
    main.dataset.view = route.kind;
    if (route.kind === 'notFound') {
      app.showNotFound(route.path, route.reason);
      settled();
      return;
    }
    if (current?.kind === route.kind && current.handle.update) {
      const shownInPlace = await current.handle.update(route);
      if (mine !== generation) return; // a newer navigation won the race
      if (shownInPlace) {
        settled();
        return;
      }
    }
    current?.handle.dispose();
    current = undefined;
    main.replaceChildren(h('p', { class: 'loading', role: 'status' }, 'Loading…'));
    try {
      const module = await VIEW_MODULES[route.kind]();
      if (mine !== generation) return; // a newer navigation won the race
      main.replaceChildren();
      const handle = await module.mountView(main, route, app);
      if (mine !== generation) {
        handle.dispose();
        return;
      }
      current = { kind: route.kind, handle };
      settled();
    } catch (error) {
      if (mine !== generation) return;
      // A tab opened before an update may ask for a file the new build no longer has: offer the new
      // version instead of an error.
      if (await newVersionReady()) {
        if (mine !== generation) return;
        main.replaceChildren(
          h(
            'section',
            { class: 'load-error', role: 'alert' },
            h('h1', {}, 'A new version of the course is ready'),
            h('p', {}, 'This page changed in the new version. Reload to open it.'),
            h('p', {}, h('button', { type: 'button', class: 'primary', 'data-reload': 'true' }, 'Reload')),
          ),
        );
        main.querySelector('[data-reload]')!.addEventListener('click', () => void reloadToNewVersion());
        settled();
        return;
      }
      if (mine !== generation) return;
      main.replaceChildren(
        h(
          'section',
          { class: 'load-error', role: 'alert' },
          h('h1', {}, 'This page could not be loaded'),
          h('p', {}, navigator.onLine ? 'Something went wrong while loading it. Reload the page to try again.' : 'You are offline and this page was not saved for offline use yet.'),
          h('p', {}, h('a', { href: '#/' }, 'Go to the first slide')),
        ),
      );
      console.warn('view failed to load', error);
      settled();
    }
  }

  window.addEventListener('hashchange', () => void show());
  void show();
}

function renderHeader(): HTMLElement {
  const demoLinks = DEMO_NAMES.map((name) => h('li', {}, h('a', { href: `#/demo/${name}`, 'data-nav': `demo:${name}` }, DEMO_TITLES[name])));
  const menu = h('details', { class: 'nav-menu' }, h('summary', { 'data-nav': 'demo' }, 'Demos'), h('ul', {}, ...demoLinks));
  // Close the demo menu once a demo is picked, and when clicking elsewhere.
  menu.addEventListener('click', (event) => {
    if ((event.target as Element).closest('a')) menu.open = false;
  });
  document.addEventListener('click', (event) => {
    if (!menu.contains(event.target as Node)) menu.open = false;
  });
  // Escape closes it, as any popup; focus goes back to its button if it was inside the menu.
  document.addEventListener('keydown', (event) => {
    if (event.key !== 'Escape' || !menu.open) return;
    menu.open = false;
    event.preventDefault();
    if (menu.contains(document.activeElement)) menu.querySelector('summary')?.focus();
  });
  const first = slideIndex[0]?.n ?? 40;
  return h(
    'header',
    { class: 'site-header' },
    h('a', { class: 'site-title', href: '#/' }, SITE_TITLE),
    h(
      'nav',
      { 'aria-label': 'Site' },
      h('a', { href: `#/slide/${first}`, 'data-nav': 'slide' }, 'Slides'),
      menu,
      h('a', { href: '#/exercises', 'data-nav': 'exercises' }, 'Exercises'),
      h('a', { href: '#/practice', 'data-nav': 'practice' }, 'Practice'),
    ),
  );
}

function markCurrentNav(route: Route): void {
  const section = route.kind === 'exercise' ? 'exercises' : route.kind;
  for (const link of document.querySelectorAll<HTMLElement>('.site-header [data-nav]')) {
    const on = link.dataset.nav === section;
    if (on) link.setAttribute('aria-current', 'page');
    else link.removeAttribute('aria-current');
  }
}

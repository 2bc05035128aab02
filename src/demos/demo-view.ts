/**
 * The `#/demo/<name>` page: the demo alone, full size, with its state from the route's query
 * (e.g. `#/demo/gimbal-lock?seq=ZXZ&b=0`; the keys each demo reads are in src/demos/README.md).
 */
import { DEMO_TITLES, demoMeta, isDemoName } from './names';
import { loadDemo } from './registry';
import { h } from '../ui/dom';
import { afterPainted } from '../ui/next-task';
import type { MountView } from '../ui/view';

/** Shows one demo alone. A new query re-mounts the demo with the new state. */
export const mountView: MountView = async (host, route, app) => {
  if (route.kind !== 'demo' || !isDemoName(route.name)) {
    app.showNotFound(route.kind === 'demo' ? `/demo/${route.name}` : '/demo', 'there is no such demo');
    return { dispose() {} };
  }
  const name = route.name;
  app.setTitle(DEMO_TITLES[name]);
  // Until the demo's code has come (seconds on a slow phone network), the page says what it will show.
  const description = h('p', { elementtiming: 'demo-loading' }, demoMeta(name).description);
  const loading = h('div', { class: 'demo-page-loading', role: 'status' }, h('p', {}, 'Loading the demo…'), description);
  const stage = h('div', { class: 'demo-page-stage' }, loading);
  const page = h('article', { class: 'demo-page' }, h('h1', {}, DEMO_TITLES[name]), stage);
  host.replaceChildren(page);
  let handle: { dispose(): void } | null = null;
  let disposed = false;
  try {
    // The page's title and this text are on the screen before the demo's code (three.js, 145 KB
    // gzipped) is asked for, so their paint does not share a slow network with that download
    // (Lighthouse's mobile preset counts requests that start before a paint towards it). It costs a
    // frame or two.
    await afterPainted(description);
    const mount = await loadDemo(name);
    // The loading text goes in the task that puts the demo's layout in its place (onLayout), so that no
    // frame shows both, even while an async build goes on. (Building it off the page and swapping it
    // in, as an embedded demo is, left its first frames to settle in view: Lighthouse's layout shift
    // went from 0 to 0.09–0.10 on the demo pages.)
    if (!disposed) handle = await mount(stage, { embedded: false, state: route.query, onLayout: () => loading.remove() });
    // Left while it was being built: nothing disposes it later.
    if (disposed) handle?.dispose();
  } catch (error) {
    stage.replaceChildren(h('p', { role: 'alert' }, 'This demo could not be loaded. Reload the page to try again.'));
    console.warn('demo failed to load', error);
  }
  return {
    dispose() {
      disposed = true;
      handle?.dispose();
      handle = null;
    },
  };
};

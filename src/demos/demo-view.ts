import { DEMO_TITLES, isDemoName } from './names';
import { h } from '../ui/dom';
import type { MountView } from '../ui/view';

/** Shows one demo alone (placeholder until the demo stage lands). */
export const mountView: MountView = (host, route, app) => {
  const name = route.kind === 'demo' && isDemoName(route.name) ? route.name : 'complex-plane';
  host.replaceChildren(h('h1', {}, DEMO_TITLES[name]));
  app.setTitle(DEMO_TITLES[name]);
  return { dispose() {} };
};

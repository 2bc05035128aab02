import slideIndex from 'virtual:slides-index';
import { h } from '../ui/dom';
import type { MountView } from '../ui/view';

/** Shows one slide (placeholder until the lecture renderer lands). */
export const mountView: MountView = (host, route, app) => {
  const show = (n: number) => {
    const info = slideIndex.find((s) => s.n === n);
    host.replaceChildren(h('article', {}, h('h1', {}, info?.title ?? `Slide ${n}`)));
    app.setTitle(`${n}. ${info?.title ?? ''}`);
  };
  if (route.kind === 'slide') show(route.slide);
  return {
    update(next) {
      if (next.kind !== 'slide') return false;
      show(next.slide);
      return true;
    },
    dispose() {},
  };
};

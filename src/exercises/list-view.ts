import exercises from 'virtual:exercises-index';
import { h } from '../ui/dom';
import type { MountView } from '../ui/view';

/** The exercise list (placeholder until the list page lands). */
export const mountView: MountView = (host, _route, app) => {
  host.replaceChildren(h('h1', {}, 'Exercises'), h('ul', {}, ...exercises.map((e) => h('li', {}, h('a', { href: `#/exercise/${e.id}` }, e.title)))));
  app.setTitle('Exercises');
  return { dispose() {} };
};

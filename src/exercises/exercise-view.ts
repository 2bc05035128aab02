import exercises from 'virtual:exercises-index';
import { h } from '../ui/dom';
import type { MountView } from '../ui/view';

/** Shows one exercise (placeholder until the exercise widget lands). */
export const mountView: MountView = (host, route, app) => {
  const info = route.kind === 'exercise' ? exercises.find((e) => e.id === route.id) : undefined;
  if (!info) {
    app.showNotFound(`/exercise/${route.kind === 'exercise' ? route.id : ''}`, 'there is no exercise with this id');
    return { dispose() {} };
  }
  host.replaceChildren(h('h1', {}, info.title));
  app.setTitle(info.title);
  return { dispose() {} };
};

/**
 * The `#/exercise/<id>` page: loads the exercise's full data (its own chunk) and mounts the widget,
 * with the variant from `?seed=N`. An unknown id gets the not-found page; a file that fails to load
 * gets a message in words, not a blank page.
 */
import exercises from 'virtual:exercises-index';
import { h } from '../ui/dom';
import type { MountView, PageRoute } from '../ui/view';
import { loadFull } from './widget/load';

/** The seed a route asks for (`?seed=7`), or undefined when absent or not a positive integer. */
export function seedOf(route: PageRoute): number | undefined {
  const raw = route.query.seed;
  if (raw === undefined || !/^\d{1,9}$/.test(raw)) return undefined;
  return Number(raw);
}

export const mountView: MountView = async (host, route, app) => {
  const id = route.kind === 'exercise' ? route.id : '';
  const info = exercises.find((e) => e.id === id);
  if (!info) {
    app.showNotFound(`/exercise/${id}`, 'there is no exercise with this id');
    return { dispose() {} };
  }
  app.setTitle(info.title);
  let loaded;
  try {
    loaded = await loadFull(id);
  } catch (error) {
    host.replaceChildren(
      h(
        'section',
        { class: 'load-error', role: 'alert' },
        h('h1', {}, info.title),
        h('p', {}, `This exercise could not be loaded: ${error instanceof Error ? error.message : String(error)}`),
        h('p', {}, h('a', { href: '#/exercises' }, 'Back to the exercise list')),
      ),
    );
    return { dispose() {} };
  }
  if (!loaded) {
    app.showNotFound(`/exercise/${id}`, 'there is no exercise with this id');
    return { dispose() {} };
  }
  const { mountExerciseWidget } = await import('./widget/widget');
  const widget = mountExerciseWidget(host, loaded.exercise, { seed: seedOf(route), embedded: false, grader: loaded.grader });
  return {
    dispose: () => widget.dispose(),
  };
};

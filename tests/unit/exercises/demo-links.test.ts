/**
 * Every "verify it in the demo" link of every variant of every shipped exercise names a demo and
 * only settings that demo understands: the route reader and the demo's own deep-link reader (the
 * pure state.ts the page uses) find no problem. The e2e spec opens one link per demo in the browser.
 */
import { describe, expect, test } from 'vitest';
import { discoverExercises } from '../../../build/exercises/discover';
import { demoFolderNames } from '../../../build/demo-folders';
import { parseRoute } from '../../../src/app/router';
import type { DemoStateModule } from '../../../src/demos/types';

const STATE_FILES = import.meta.glob<Record<string, unknown>>('../../../src/demos/*/state.ts', { eager: true });

/** The demo's deep-link reader: the one export of its state.ts that has `parse` and `defaults`. */
function stateModule(name: string): DemoStateModule<unknown> {
  const exports = STATE_FILES[`../../../src/demos/${name}/state.ts`];
  const found = Object.values(exports ?? {}).filter(
    (v): v is DemoStateModule<unknown> => typeof v === 'object' && v !== null && 'parse' in v && 'defaults' in v,
  );
  expect(found, `src/demos/${name}/state.ts exports one DemoStateModule`).toHaveLength(1);
  return found[0]!;
}

const DEMOS = demoFolderNames();
const links = discoverExercises().flatMap((e) =>
  (e.parsed?.exercise.variants ?? []).flatMap((v, i) => (v.verifyDemo ? [{ id: e.id, variant: i + 1, link: v.verifyDemo }] : [])),
);

describe('exercise links to demos', () => {
  test('there are links to check (every variant of every exercise with a demo: field)', () => {
    expect(links.length).toBeGreaterThanOrEqual(20);
  });

  test.each(links)('$id, variant $variant: $link', ({ link }) => {
    const route = parseRoute(link, { slides: [], demos: DEMOS });
    expect(route.kind, `${link} opens a demo page`).toBe('demo');
    if (route.kind !== 'demo') return;
    expect(stateModule(route.name).parse(route.query).problems).toEqual([]);
  });
});

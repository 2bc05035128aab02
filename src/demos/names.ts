/**
 * The demos of this site, derived from the folders: every `src/demos/<name>/meta.ts` is a demo.
 * Only the metadata is loaded here (light: the router, the menu and the print view import it), so
 * knowing a name never downloads three.js. Adding a demo means adding its folder, nothing else.
 */
import type { DemoMeta } from './meta-types';

const metaModules = import.meta.glob<DemoMeta>('./*/meta.ts', { eager: true, import: 'meta' });

/** The folder name of a glob key such as `./gimbal-lock/meta.ts`. */
function folderOf(path: string): string {
  return path.split('/')[1] ?? path;
}

/** Every demo's metadata, in the order of the menu: lecture order (by slide, then name). */
export const DEMO_METAS: readonly DemoMeta[] = Object.entries(metaModules)
  .map(([path, meta]) => {
    if (meta.name !== folderOf(path)) throw new Error(`src/demos/${folderOf(path)}/meta.ts names itself "${meta.name}": the name must be the folder's`);
    return meta;
  })
  .sort((a, b) => a.slide - b.slide || a.name.localeCompare(b.name));

/** A demo's name, as in `#/demo/<name>` and `<rotation-demo name="…">`. */
export type DemoName = string & { readonly __demoName: unique symbol };

/** The names of the demos, for the router and the navigation. */
export const DEMO_NAMES: readonly DemoName[] = DEMO_METAS.map((m) => m.name as DemoName);

const byName = new Map<string, DemoMeta>(DEMO_METAS.map((m) => [m.name, m]));

/** True if `name` is a demo of this site. */
export function isDemoName(name: string): name is DemoName {
  return byName.has(name);
}

/** The metadata of a demo. */
export function demoMeta(name: DemoName): DemoMeta {
  return byName.get(name)!;
}

/** Human titles for the navigation menu and the demo page heading. */
export const DEMO_TITLES: Readonly<Record<string, string>> = Object.fromEntries(DEMO_METAS.map((m) => [m.name, m.title]));

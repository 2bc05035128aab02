/**
 * The lazily loaded demo modules, one per folder (`src/demos/<name>/view.ts`). Loading a module is
 * what downloads three.js, so nothing imports a demo's view directly.
 */
import type { DemoName } from './names';
import type { MountDemo } from './types';

type DemoModule = { mount: MountDemo };

const viewModules = import.meta.glob<DemoModule>('./*/view.ts');

/** Loads a demo's module (downloading three.js the first time) and returns its `mount`. */
export async function loadDemo(name: DemoName): Promise<MountDemo> {
  const load = viewModules[`./${name}/view.ts`];
  if (!load) throw new Error(`The demo "${name}" has no view.ts in its folder`);
  const module = await load();
  return module.mount;
}

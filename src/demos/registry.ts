/**
 * The lazily loaded demo modules, one per folder (`src/demos/<name>/view.ts`). Loading a module is
 * what downloads three.js, so nothing imports a demo's view directly.
 */
import { warmUpGpu } from '../scene/gpu-warmup';
import { nextTask } from '../ui/next-task';
import { demoMeta, type DemoName } from './names';
import type { MountDemo } from './types';

type DemoModule = { mount: MountDemo };

const viewModules = import.meta.glob<DemoModule>('./*/view.ts');

/**
 * Loads a demo's module (downloading three.js the first time) and returns its `mount`. While the code
 * downloads, a WebGL demo's page connects to the GPU off the main thread (gpu-warmup.ts), so the
 * demo's first context does not block the page; an SVG demo neither starts nor waits for that.
 */
export async function loadDemo(name: DemoName): Promise<MountDemo> {
  const load = viewModules[`./${name}/view.ts`];
  if (!load) throw new Error(`The demo "${name}" has no view.ts in its folder`);
  const loading = load();
  // The warm-up's worker starts in a task after the one that asks for the code (asking for a chunk puts
  // a link in the page for each file it imports: 12–22 ms, and the worker another 7–11 ms at a phone's size).
  const warming = demoMeta(name).draws === 'webgl' ? nextTask().then(warmUpGpu) : undefined;
  const [module] = await Promise.all([loading, warming]);
  // Running three.js's modules is one task; building the demo starts a new one, so neither blocks long.
  await nextTask();
  return module.mount;
}

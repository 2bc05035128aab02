/**
 * The one list of demos (like three.js's examples/files.json): name → lazily loaded module.
 * Loading a module is what downloads three.js, so nothing imports a demo module directly.
 */
import type { DemoName } from './names';
import type { MountDemo } from './types';

type DemoModule = { mount: MountDemo };

export const DEMO_MODULES: Readonly<Record<DemoName, () => Promise<DemoModule>>> = {
  'complex-plane': () => import('./complex-plane'),
  'rotate-point': () => import('./rotate-point'),
  'gimbal-lock': () => import('./gimbal-lock'),
  'double-cover': () => import('./double-cover'),
  'slerp-nlerp': () => import('./slerp-nlerp'),
  gizmos: () => import('./gizmos'),
  playground: () => import('./playground'),
};

/** Loads a demo's module (downloading three.js the first time) and returns its `mount`. */
export async function loadDemo(name: DemoName): Promise<MountDemo> {
  const module = await DEMO_MODULES[name]();
  return module.mount;
}

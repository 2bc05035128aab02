/**
 * The one list of demos (like three.js's examples/files.json): name → lazily loaded module.
 * Loading a module is what downloads three.js, so nothing imports a demo module directly.
 */
import type { DemoName } from './names';
import type { MountDemo } from './types';

type DemoModule = { mount: MountDemo };

export const DEMO_MODULES: Readonly<Record<DemoName, () => Promise<DemoModule>>> = {
  'complex-plane': () => import('./complex-plane/view'),
  'rotate-point': () => import('./rotate-point/view'),
  'gimbal-lock': () => import('./gimbal-lock/view'),
  'double-cover': () => import('./double-cover/view'),
  'slerp-nlerp': () => import('./slerp-nlerp/view'),
  gizmos: () => import('./gizmos/view'),
  playground: () => import('./playground/view'),
};

/** Loads a demo's module (downloading three.js the first time) and returns its `mount`. */
export async function loadDemo(name: DemoName): Promise<MountDemo> {
  const module = await DEMO_MODULES[name]();
  return module.mount;
}

/**
 * The names of the demos, for the router and the navigation. Kept apart from the demo registry so
 * that knowing a name never downloads three.js.
 */
export const DEMO_NAMES = [
  'complex-plane',
  'rotate-point',
  'gimbal-lock',
  'double-cover',
  'slerp-nlerp',
  'gizmos',
  'playground',
] as const;

/** A demo's name, as in `#/demo/<name>` and `<rotation-demo name="…">`. */
export type DemoName = (typeof DEMO_NAMES)[number];

/** Human titles for the navigation menu and the demo page heading. */
export const DEMO_TITLES: Readonly<Record<DemoName, string>> = {
  'complex-plane': 'Complex plane: multiplying rotates',
  'rotate-point': 'Rotating a point: q·p·q̄',
  'gimbal-lock': 'Gimbal lock',
  'double-cover': 'Double cover: q and −q',
  'slerp-nlerp': 'LERP, NLERP and SLERP',
  gizmos: 'Gizmos: rotate, translate, scale',
  playground: 'Representations playground',
};

/** True if `name` is a demo of this site. */
export function isDemoName(name: string): name is DemoName {
  return (DEMO_NAMES as readonly string[]).includes(name);
}

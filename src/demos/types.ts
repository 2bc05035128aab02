/**
 * The shape every demo module has (STYLE.md, "Demos"): `mount` draws the demo into `host` and returns
 * a handle whose `dispose()` frees everything it made (WebGL context, geometries, listeners, timers).
 */

/** How a demo is shown, and the state a deep link asks for. */
export interface DemoOptions {
  /** True inside a slide (compact layout), false at `#/demo/<name>` (full size). */
  readonly embedded: boolean;
  /**
   * Initial state from the route's query or the element's attributes, e.g. `{ seq: 'ZXZ', b: '90' }`
   * for "verify it in the demo" links. Each demo documents the keys it reads and ignores the rest.
   */
  readonly state: Readonly<Record<string, string>>;
}

/** A mounted demo. */
export interface DemoHandle {
  dispose(): void;
}

/** What each demo module exports as `mount`. */
export type MountDemo = (host: HTMLElement, options: DemoOptions) => DemoHandle | Promise<DemoHandle>;

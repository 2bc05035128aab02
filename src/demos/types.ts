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
  /**
   * Called once the demo's layout is in `host`, in the same task (before the rest of an async build):
   * the demo page takes its loading text away there, so that no frame shows both.
   */
  readonly onLayout?: () => void;
}

/** A mounted demo. */
export interface DemoHandle {
  dispose(): void;
}

/** What each demo module exports as `mount`. */
export type MountDemo = (host: HTMLElement, options: DemoOptions) => DemoHandle | Promise<DemoHandle>;

/** A read deep link: the state to show, and what could not be read (one short phrase each). */
export interface ParsedState<S> {
  readonly state: S;
  readonly problems: readonly string[];
}

/** What a demo's pure `state.ts` offers the contract: the defaults and the deep-link reader. */
export interface DemoStateModule<S> {
  /** The state with no deep link. */
  defaults(): S;
  /** Reads a deep link (`#/demo/<name>?…` query or element attributes); never throws. */
  parse(query: Readonly<Record<string, string>>): ParsedState<S>;
}

/**
 * What a demo says about itself in its `meta.ts`: light data only (no three.js, no DOM), so the
 * router, the menu, the print view and the slide placeholders can read it without loading the demo.
 */

/** One documented deep-link key (`#/demo/<name>?key=value`, or an attribute of `<rotation-demo>`). */
export interface DeepLinkKey {
  readonly key: string;
  /** What the key sets and which values it accepts (Markdown, one line). */
  readonly doc: string;
}

/**
 * The height (rem) the demo has once mounted in a slide, per container width: `wide` beside the
 * panel (desktop), `medium` up to 60rem (tablet), `narrow` up to 40rem (phone). The placeholder takes
 * it, so the text around a demo does not move when the demo arrives.
 */
export interface PlaceholderHeights {
  readonly wide: number;
  readonly medium: number;
  readonly narrow: number;
}

/** The metadata of one demo. */
export interface DemoMeta {
  /** The folder name, as in `#/demo/<name>` and `<rotation-demo name="…">`. */
  readonly name: string;
  /** The slide the demo first belongs to: the menu lists demos in lecture order. */
  readonly slide: number;
  /** Human title for the menu and the demo page heading. */
  readonly title: string;
  /** Accessible name of the demo's region (`section[aria-label]`). */
  readonly label: string;
  /** What the demo shows, in words: printed in place of the demo and read by screen readers. */
  readonly description: string;
  readonly placeholder: PlaceholderHeights;
  /** The deep-link keys the demo reads (its `state.ts` parses them); everything else is ignored. */
  readonly keys: readonly DeepLinkKey[];
  /** A note after the keys in the README table (examples, what the demo page adds). */
  readonly keysNote?: string;
}

/** A demo's `meta.ts` exports `meta`; this checks the shape at compile time and returns it unchanged. */
export function defineMeta<const M extends DemoMeta>(meta: M): M {
  return meta;
}

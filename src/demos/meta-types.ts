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

/** A demo's Try-this lines for the values of one of its state keys. */
export interface TryThisBy {
  /** The state field (and deep-link key) whose value picks the line, e.g. `mode`. */
  readonly key: string;
  /** The line for each value; a value without one gets the demo's `tryThis`. */
  readonly lines: Readonly<Record<string, string>>;
}

/** The longest a Try-this line may be: one line on a laptop, two or three on a phone. */
export const TRY_THIS_MAX = 160;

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
  /**
   * The one-line suggestion shown under the demo's title ("Try this: …"): what to do and what to
   * notice, in the words of the slides up to the demo's own. At most `TRY_THIS_MAX` characters.
   */
  readonly tryThis: string;
  /** Lines in place of `tryThis` for the values of one state key (gizmos: one per mode). */
  readonly tryThisBy?: TryThisBy;
  readonly placeholder: PlaceholderHeights;
  /**
   * How the demo draws: `webgl` (a three.js stage) or `svg`. A WebGL demo's page connects to the GPU
   * while its code downloads (src/scene/gpu-warmup.ts); an SVG demo does not wait for that.
   */
  readonly draws: 'webgl' | 'svg';
  /** The deep-link keys the demo reads (its `state.ts` parses them); everything else is ignored. */
  readonly keys: readonly DeepLinkKey[];
  /** A note after the keys in the README table (examples, what the demo page adds). */
  readonly keysNote?: string;
}

/** What a `meta.ts` writes: only what differs from one demo to the next (see `defineMeta`). */
export interface MetaSpec {
  readonly slide: number;
  readonly title: string;
  /** Defaults to the title with " demo" after its first phrase: "Gimbal lock" → "Gimbal lock demo". */
  readonly label?: string;
  readonly description: string;
  /** What to try, one line (see `DemoMeta.tryThis`). */
  readonly tryThis: string;
  readonly tryThisBy?: TryThisBy;
  /** `[wide, medium, narrow]` in rem, measured on the demo's slide. */
  readonly placeholder: readonly [wide: number, medium: number, narrow: number];
  /** Defaults to `webgl`. */
  readonly draws?: 'webgl' | 'svg';
  /** Each deep-link key and what it accepts (Markdown, one line), in the order of the README table. */
  readonly keys: Readonly<Record<string, string>>;
  readonly keysNote?: string;
}

/** "Double cover: q and −q" → "Double cover demo: q and −q"; "Gimbal lock" → "Gimbal lock demo". */
export function defaultLabel(title: string): string {
  const colon = title.indexOf(':');
  return colon < 0 ? `${title} demo` : `${title.slice(0, colon)} demo${title.slice(colon)}`;
}

/** A demo's `meta.ts` exports `meta = defineMeta('<folder name>', { … })`: the spec with the label and the key list filled in. */
export function defineMeta(name: string, spec: MetaSpec): DemoMeta {
  const [wide, medium, narrow] = spec.placeholder;
  return {
    name,
    slide: spec.slide,
    title: spec.title,
    label: spec.label ?? defaultLabel(spec.title),
    description: spec.description,
    tryThis: spec.tryThis,
    ...(spec.tryThisBy === undefined ? {} : { tryThisBy: spec.tryThisBy }),
    placeholder: { wide, medium, narrow },
    draws: spec.draws ?? 'webgl',
    keys: Object.entries(spec.keys).map(([key, doc]) => ({ key, doc })),
    ...(spec.keysNote === undefined ? {} : { keysNote: spec.keysNote }),
  };
}

/**
 * The Try-this line a demo shows for `value` of its `tryThisBy` key (e.g. gizmos in `scale` mode), or
 * its general line.
 */
export function tryThisFor(meta: DemoMeta, value?: string): string {
  return (value !== undefined && meta.tryThisBy?.lines[value]) || meta.tryThis;
}

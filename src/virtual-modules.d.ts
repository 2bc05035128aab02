/** Modules generated at build time by the plugins in build/. */

declare module 'virtual:slides-index' {
  /** One entry per slide content file, in deck order. */
  export interface SlideInfo {
    /** The deck's own slide number (40–74). */
    readonly n: number;
    /** The slide title, as in the seed. */
    readonly title: string;
    /** True for the bridging slides this site added to the deck. */
    readonly added: boolean;
  }
  const slides: readonly SlideInfo[];
  export default slides;
}

declare module 'virtual:exercises-index' {
  /** Light metadata of one exercise, enough for lists and slide links. */
  export interface ExerciseInfo {
    readonly id: string;
    readonly title: string;
    readonly slide?: number;
    readonly tags: readonly string[];
    readonly difficulty: string;
    readonly minutes?: number;
  }
  const exercises: readonly ExerciseInfo[];
  export default exercises;
}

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
    /** True for an added slide that replaces an original whose content was lost (badge "reconstructed"). */
    readonly reconstructed: boolean;
    /** The KaTeX fonts its title and body use, of `main` (digits, operators) and `math-italic` (variables). */
    readonly mathFonts: readonly ('main' | 'math-italic')[];
  }
  const slides: readonly SlideInfo[];
  export default slides;
}

declare module 'virtual:exercises-index' {
  import type { CustomGrader, Exercise } from './exercises/types';

  /** Light metadata of one exercise, enough for lists and slide links (no prompts, no answers). */
  export interface ExerciseInfo {
    readonly id: string;
    readonly title: string;
    readonly slide?: number;
    readonly tags: readonly string[];
    readonly difficulty: string;
    readonly minutes?: number;
    /** The source file, relative to the repository (`exercises/quaternions/left-90.md`). */
    readonly file: string;
    /** How many variants (seeds 1..variants); 1 unless the exercise has parameters. */
    readonly variants: number;
    /** The answer kinds of its parts, in order; `complex` for a quaternion part whose answer is a complex number. */
    readonly kinds: readonly string[];
    /** The mistakes it lets a student practise (src/exercises/concepts.ts). */
    readonly concepts?: readonly string[];
    /**
     * Only in development: the file is malformed and this says why (`answer.kind must be …`).
     * Such an entry has no loadable data; a production build fails instead of shipping one.
     */
    readonly error?: string;
  }

  /** What `loadExercise` resolves to: the exercise data and its custom grader, if it has one. */
  export interface LoadedExercise {
    readonly exercise: Exercise;
    /** From `exercises/<id>.grader.ts`; grade with `gradeAnswer` from src/exercises/custom-grader.ts. */
    readonly grader?: CustomGrader;
  }

  const exercises: readonly ExerciseInfo[];
  export default exercises;

  /**
   * Loads one exercise's full data (its own lazy chunk). Resolves `undefined` for an unknown id;
   * rejects with the file's error message for a malformed file (development only).
   */
  export function loadExercise(id: string): Promise<LoadedExercise | undefined>;
}

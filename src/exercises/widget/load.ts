/**
 * Loads an exercise's full data through the format's virtual module (its own lazy chunk), so that
 * the list and the slides carry only the light index.
 */
import { loadExercise, type LoadedExercise } from 'virtual:exercises-index';

/** The exercise and its custom grader, `undefined` for an unknown id; rejects for a malformed file (development). */
export function loadFull(id: string): Promise<LoadedExercise | undefined> {
  return loadExercise(id);
}

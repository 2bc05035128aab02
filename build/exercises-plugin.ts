/**
 * Vite plugin for the exercises in `exercises/`: `virtual:exercises-index` lists them.
 */
import type { Plugin } from 'vite';

const INDEX_ID = 'virtual:exercises-index';

export function exercisesPlugin(): Plugin {
  return {
    name: 'rotations-exercises',
    resolveId(id) {
      return id === INDEX_ID ? '\0' + INDEX_ID : undefined;
    },
    load(id) {
      if (id !== '\0' + INDEX_ID) return undefined;
      return `export default [];`;
    },
  };
}

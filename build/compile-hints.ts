/**
 * V8's explicit compile hint for the chunks a page loads after its entry: a first line
 * `//# allFunctionsCalledOnLoad` makes Chromium compile every function of the file while it streams
 * the file in, on a background thread, instead of on the main thread at each function's first call.
 *
 * Why: on a demo page the first picture calls hundreds of three.js functions for the first time, and
 * each lazy compile ran on the main thread inside the demo's build and first frames. Measured in
 * headless Chromium 156 at a phone's size (serviceWorkers blocked, a first visit): main-thread
 * `V8.CompileCode` fell from 95–97 to 51 ms on #/demo/playground and from 147 to 25 ms on #/slide/58
 * with every chunk hinted, against 65 and 104 ms with three.js's chunk alone.
 *
 * The entry keeps V8's lazy default: it paints the first screen, and a page needs few of its
 * functions at once. Other engines read the line as a comment.
 */
import type { Plugin, Rolldown } from 'vite';

/** The hint, as V8 reads it: a magic comment on the file's first line. */
export const COMPILE_HINT = '//# allFunctionsCalledOnLoad';

/** Whether a chunk of the bundle gets the hint: every JavaScript chunk but an entry. */
export function wantsCompileHint(chunk: Pick<Rolldown.OutputChunk, 'isEntry' | 'fileName'>): boolean {
  return !chunk.isEntry && chunk.fileName.endsWith('.js');
}

/** `code` with the hint as its first line (once). */
export function withCompileHint(code: string): string {
  return code.startsWith(COMPILE_HINT) ? code : `${COMPILE_HINT}\n${code}`;
}

/**
 * The plugin: adds the hint in `generateBundle`, after minification (which would drop the comment) and
 * after Vite's own additions,
 * before the files are written, so that the service worker's precache revisions are of the files served.
 */
export function compileHintsPlugin(): Plugin {
  return {
    name: 'rotations-compile-hints',
    apply: 'build',
    generateBundle: {
      // After Vite's own generateBundle, which puts its `__vite__mapDeps` line before a chunk's code.
      order: 'post',
      handler(_options, bundle) {
        for (const item of Object.values(bundle)) {
          if (item.type === 'chunk' && wantsCompileHint(item)) item.code = withCompileHint(item.code);
        }
      },
    },
  };
}

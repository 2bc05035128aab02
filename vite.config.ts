import { defineConfig } from 'vitest/config';
import { lecturePlugin } from './build/lecture-plugin.ts';
import { exercisesPlugin } from './build/exercises-plugin.ts';
import { offlinePlugin } from './build/offline-plugin.ts';
import { compileHintsPlugin } from './build/compile-hints.ts';
import { ISOLATED_TESTS } from './tests/unit/isolated-tests.ts';

// Relative base: the built site works from any static host and any sub-path (e.g. GitHub Pages).
export default defineConfig({
  base: './',
  plugins: [lecturePlugin(), exercisesPlugin(), compileHintsPlugin(), offlinePlugin()],
  build: {
    target: 'es2022',
    outDir: 'dist',
    assetsInlineLimit: 0,
    chunkSizeWarningLimit: 800,
    rolldownOptions: {
      // Each demo's chunk is named after its folder (src/demos/<name>/view.ts → <name>-<hash>.js), not "view".
      output: {
        chunkFileNames: (chunk) => {
          const demo = /[\\/]src[\\/]demos[\\/]([^\\/]+)[\\/]view\.ts$/.exec(chunk.facadeModuleId ?? '');
          return demo ? `assets/${demo[1]}-[hash].js` : 'assets/[name]-[hash].js';
        },
      },
    },
  },
  server: { port: 5173, strictPort: false },
  preview: { port: 4173, strictPort: false },
  test: {
    setupFiles: ['tests/unit/setup.ts'],
    environment: 'node',
    benchmark: { include: ['tests/bench/**/*.bench.ts'] },
    testTimeout: 20000,
    // Worker threads, and test files that share their worker's module cache: starting a fresh module
    // graph for each of the 81 files was most of the run (70 s → 36 s on 2 cores, tests themselves
    // about 29 s). The files that mock modules, stub globals or define custom elements get their own.
    // `npm run bench` runs the benchmarks once, in the shared project.
    pool: 'threads',
    projects: [
      { extends: true, test: { name: 'isolated', include: ISOLATED_TESTS } },
      { extends: true, test: { name: 'shared', include: ['tests/unit/**/*.test.ts'], exclude: ISOLATED_TESTS, isolate: false } },
    ],
  },
});

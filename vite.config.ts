import { defineConfig } from 'vitest/config';
import { lecturePlugin } from './build/lecture-plugin.ts';
import { exercisesPlugin } from './build/exercises-plugin.ts';
import { offlinePlugin } from './build/offline-plugin.ts';

// Relative base: the built site works from any static host and any sub-path (e.g. GitHub Pages).
export default defineConfig({
  base: './',
  plugins: [lecturePlugin(), exercisesPlugin(), offlinePlugin()],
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
    include: ['tests/unit/**/*.test.ts'],
    setupFiles: ['tests/unit/setup.ts'],
    environment: 'node',
    benchmark: { include: ['tests/bench/**/*.bench.ts'] },
    testTimeout: 20000,
  },
});

/**
 * Offline and hosting hardening for the built site:
 * - emits `sw.js`, the Workbox service worker of src/app/sw/worker.ts, bundled here and given the
 *   build's lists: the shell it precaches at install, and the whole course the page can make
 *   available offline (build/offline-precache.ts), so the lecture keeps working in a hall without Wi-Fi;
 * - adds a Content Security Policy without `unsafe-eval` and without inline scripts.
 * Both only in `vite build`: the dev server needs neither.
 */
import { existsSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { build, type Plugin, type Rolldown } from 'vite';
import { missingPrecachedFiles, offlineSummary, writeServiceWorker } from './offline-precache.ts';

/** The worker's source, bundled into one classic script (every browser that has service workers runs it). */
export const WORKER_ENTRY = 'src/app/sw/worker.ts';

/** Bundles the worker with Vite's own build (rolldown): Workbox's modules in, its dev-only logging out. */
export async function bundleWorker(root: string): Promise<string> {
  const output = await build({
    configFile: false,
    root,
    logLevel: 'warn',
    define: { 'process.env.NODE_ENV': JSON.stringify('production') },
    build: {
      write: false,
      target: 'es2022',
      minify: true,
      lib: { entry: resolve(root, WORKER_ENTRY), formats: ['iife'], name: 'rotationsServiceWorker', fileName: () => 'sw.js' },
    },
  });
  const outputs = (Array.isArray(output) ? output : [output]) as Rolldown.RolldownOutput[];
  const chunk = outputs.flatMap((o) => o.output).find((item) => item.type === 'chunk');
  if (!chunk || chunk.type !== 'chunk') throw new Error(`bundling ${WORKER_ENTRY} gave no script`);
  return chunk.code;
}

/** The policy the built site runs under (tested in tests/e2e/hardening.spec.ts). */
export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self'",
  // KaTeX positions glyphs with inline style attributes; styles cannot run code.
  "style-src 'self' 'unsafe-inline'",
  "img-src 'self' data: blob:",
  "font-src 'self'",
  "connect-src 'self'",
  "worker-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'none'",
].join('; ');

/**
 * The plugin. The lists are made in `closeBundle`, after every plugin has written or removed
 * its files, from the output folder itself: a list made earlier (e.g. from `generateBundle`'s bundle)
 * once named chunks that the build later dropped, so `cache.addAll` failed on every real host.
 * The build then fails if `sw.js` names a file that is not in the folder.
 */
export function offlinePlugin(): Plugin {
  let outDir = '';
  let root = '';
  return {
    name: 'rotations-offline',
    apply: 'build',
    configResolved(config) {
      root = config.root;
      outDir = resolve(config.root, config.build.outDir);
    },
    transformIndexHtml() {
      return [{ tag: 'meta', attrs: { 'http-equiv': 'Content-Security-Policy', content: CONTENT_SECURITY_POLICY }, injectTo: 'head-prepend' }];
    },
    closeBundle: {
      order: 'post',
      sequential: true,
      async handler() {
        // A build that wrote nothing (an earlier error) has nothing to precache.
        if (!existsSync(join(outDir, 'index.html'))) return;
        const manifest = await writeServiceWorker(outDir, await bundleWorker(root));
        const missing = missingPrecachedFiles(outDir);
        if (missing.length) throw new Error(`sw.js precaches files that are not in ${outDir}: ${missing.join(', ')}`);
        const s = offlineSummary(manifest);
        const kb = (bytes: number) => `${Math.round(bytes / 1000)} KB`;
        this.environment.logger.info(
          `[offline] sw.js precaches ${s.shellFiles} files (${kb(s.shellBytes)} gzipped) at install; the whole course is ${s.courseFiles} files (${kb(s.courseBytes)} gzipped)`,
        );
      },
    },
  };
}

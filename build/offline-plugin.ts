/**
 * Offline and hosting hardening for the built site:
 * - emits `sw.js`, a service worker that precaches every file of the build (app shell, slides,
 *   fonts, demos), so the lecture keeps working in a hall without Wi-Fi after the first visit;
 * - adds a Content Security Policy without `unsafe-eval` and without inline scripts.
 * Both only in `vite build`: the dev server needs neither.
 */
import { existsSync } from 'node:fs';
import { join, resolve } from 'node:path';
import type { Plugin } from 'vite';
import { missingPrecachedFiles, writeServiceWorker } from './offline-precache.ts';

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
 * The plugin. The precache list is made in `closeBundle`, after every plugin has written or removed
 * its files, from the output folder itself: a list made earlier (e.g. from `generateBundle`'s bundle)
 * once named chunks that the build later dropped, so `cache.addAll` failed on every real host.
 * The build then fails if `sw.js` names a file that is not in the folder.
 */
export function offlinePlugin(): Plugin {
  let outDir = '';
  return {
    name: 'rotations-offline',
    apply: 'build',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
    },
    transformIndexHtml() {
      return [{ tag: 'meta', attrs: { 'http-equiv': 'Content-Security-Policy', content: CONTENT_SECURITY_POLICY }, injectTo: 'head-prepend' }];
    },
    closeBundle: {
      order: 'post',
      sequential: true,
      handler() {
        // A build that wrote nothing (an earlier error) has nothing to precache.
        if (!existsSync(join(outDir, 'index.html'))) return;
        writeServiceWorker(outDir);
        const missing = missingPrecachedFiles(outDir);
        if (missing.length) throw new Error(`sw.js precaches files that are not in ${outDir}: ${missing.join(', ')}`);
      },
    },
  };
}

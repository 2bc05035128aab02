/**
 * The service worker's lists, made from the files that are really in the output folder: the shell
 * that workbox-build's injectManifest precaches at install, and the whole course that the page may
 * make available offline. Also the check that every file `sw.js` names exists. Plain Node (no Vite),
 * so the build plugin, the SCORM packager and the unit tests share it.
 */
import { createHash } from 'node:crypto';
import { mkdtempSync, readFileSync, readdirSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { extname, join, posix, relative } from 'node:path';
import { gzipSync } from 'node:zlib';
import { injectManifest } from 'workbox-build';
import { HASHED_FOLDER, type CourseEntry, type OfflineManifest } from '../src/app/sw/manifest.ts';

/** The service worker's file name, at the root of the site. */
export const SERVICE_WORKER_FILE = 'sw.js';

/** The global that sw.js's first line sets (read by src/app/sw/worker.ts). */
export const MANIFEST_GLOBAL = 'self.__ROTATIONS_OFFLINE';

/** The types a static host sends gzipped (as scripts/static-server.mjs does): their cost is the gzip size. */
const COMPRESSIBLE = new Set(['.html', '.js', '.mjs', '.css', '.json', '.webmanifest', '.xml', '.xsd', '.txt', '.svg']);

/** Every file under `dir`, as `/`-separated paths relative to it, sorted. */
export function listFiles(dir: string): string[] {
  const walk = (folder: string): string[] =>
    readdirSync(folder).flatMap((name) => {
      const path = join(folder, name);
      return statSync(path).isDirectory() ? walk(path) : [relative(dir, path).split('\\').join('/')];
    });
  return walk(dir).sort();
}

/** A font file's face without its hash and format: `assets/KaTeX_Main-Regular-Dr94JaBh.woff` → `assets/KaTeX_Main-Regular`. */
function fontFace(file: string): string | undefined {
  return /^(.*)-[A-Za-z0-9_-]{8}\.(?:woff2?|ttf)$/.exec(file)?.[1];
}

/**
 * The files of the whole course: every file but source maps, the worker itself, and the .woff/.ttf of a
 * face that also comes as woff2 (every browser that runs this site takes the woff2, KaTeX's CSS lists
 * the older formats only as fallbacks).
 */
export function courseFiles(files: readonly string[]): string[] {
  const woff2Faces = new Set(files.filter((f) => f.endsWith('.woff2')).map(fontFace));
  return files.filter((f) => {
    if (f.endsWith('.map') || f === SERVICE_WORKER_FILE) return false;
    if (/\.(woff|ttf)$/.test(f) && woff2Faces.has(fontFace(f))) return false;
    return true;
  });
}

/**
 * The shell: what the first paint of every route needs before its view's code arrives. index.html,
 * the files it links (the entry script, its style, the icon) and the woff2 fonts those styles name.
 * Each route's own chunks are cached when used, or with the whole course.
 */
export function shellFiles(readText: (file: string) => string): string[] {
  const html = readText('index.html');
  const linked = [...html.matchAll(/\s(?:src|href)="\.\/([^"#?]+)"/g)].map((m) => m[1]);
  const fonts = linked
    .filter((f) => f.endsWith('.css'))
    .flatMap((css) =>
      [...readText(css).matchAll(/url\(["']?([^"')]+\.woff2)["']?\)/g)].map((m) => posix.normalize(posix.join(posix.dirname(css), m[1]))),
    );
  return [...new Set(['index.html', ...linked, ...fonts])].sort();
}

/** What a file costs to download from a gzipping static host. */
export function transferBytes(dir: string, file: string): number {
  const body = readFileSync(join(dir, file));
  return COMPRESSIBLE.has(extname(file).toLowerCase()) ? gzipSync(body).length : body.length;
}

/** A version that changes whenever a course file's name or content does. */
export function buildVersion(dir: string, files: readonly string[]): string {
  const hash = createHash('sha256');
  for (const f of files) hash.update(f).update('\0').update(readFileSync(join(dir, f))).update('\0');
  return hash.digest('hex').slice(0, 12);
}

/**
 * Writes `sw.js` into the built site at `outDir`: the first line sets the build's lists (the shell's
 * precache manifest by workbox-build's injectManifest, with revisions; the course with download
 * sizes), then the bundled worker `workerCode`. Returns the lists.
 */
export async function writeServiceWorker(outDir: string, workerCode: string): Promise<OfflineManifest> {
  const files = listFiles(outDir).filter((f) => f !== SERVICE_WORKER_FILE);
  const course = courseFiles(files);
  const shell = shellFiles((f) => readFileSync(join(outDir, f), 'utf8'));
  const entries: CourseEntry[] = course.map((url) => ({ url, bytes: transferBytes(outDir, url) }));
  const version = buildVersion(outDir, course);
  const temp = mkdtempSync(join(tmpdir(), 'rotations-sw-'));
  try {
    const swSrc = join(temp, SERVICE_WORKER_FILE);
    writeFileSync(swSrc, `${MANIFEST_GLOBAL} = {"version":${JSON.stringify(version)},"shell":self.__WB_MANIFEST,"course":${JSON.stringify(entries)}};\n${workerCode}`);
    const result = await injectManifest({
      swSrc,
      swDest: join(outDir, SERVICE_WORKER_FILE),
      globDirectory: outDir,
      globPatterns: shell,
      globIgnores: [SERVICE_WORKER_FILE],
      // Hashed names need no revision: the URL changes with the content.
      dontCacheBustURLsMatching: new RegExp('^' + HASHED_FOLDER),
      maximumFileSizeToCacheInBytes: 10 * 1024 * 1024,
    });
    if (result.warnings.length) throw new Error(`injectManifest: ${result.warnings.join('; ')}`);
  } finally {
    rmSync(temp, { recursive: true, force: true });
  }
  return readOfflineManifest(readFileSync(join(outDir, SERVICE_WORKER_FILE), 'utf8'));
}

/** The lists of a `sw.js` written by `writeServiceWorker` (its first line). */
export function readOfflineManifest(serviceWorker: string): OfflineManifest {
  const match = /^self\.__ROTATIONS_OFFLINE = (\{.*\});$/m.exec(serviceWorker);
  if (!match) throw new Error(`sw.js has no precache list (a line "${MANIFEST_GLOBAL} = {...};")`);
  return JSON.parse(match[1]) as OfflineManifest;
}

/** The URLs that `sw.js` precaches at install (the shell). */
export function precachedUrls(serviceWorker: string): string[] {
  return readOfflineManifest(serviceWorker).shell.map((entry) => entry.url);
}

/**
 * The URLs that `outDir/sw.js` precaches or offers with the course but that name no file in
 * `outDir`: on a static host each is a 404, and one 404 in the shell makes the install fail, so the
 * worker never activates. A URL ending in `/` (or empty) stands for its index.html.
 */
export function missingPrecachedFiles(outDir: string): string[] {
  const files = new Set(listFiles(outDir));
  const { shell, course } = readOfflineManifest(readFileSync(join(outDir, SERVICE_WORKER_FILE), 'utf8'));
  const urls = [...new Set([...shell.map((e) => e.url), ...course.map((e) => e.url)])];
  return urls.filter((url) => {
    const path = url.replace(/^\.\//, '');
    return !files.has(path === '' || path.endsWith('/') ? path + 'index.html' : path);
  });
}

/** What the install precaches and what the whole course costs, for the build's log and the tests. */
export function offlineSummary(manifest: OfflineManifest): { shellFiles: number; shellBytes: number; courseFiles: number; courseBytes: number } {
  const bytes = new Map(manifest.course.map((e) => [e.url, e.bytes]));
  return {
    shellFiles: manifest.shell.length,
    shellBytes: manifest.shell.reduce((sum, e) => sum + (bytes.get(e.url) ?? 0), 0),
    courseFiles: manifest.course.length,
    courseBytes: manifest.course.reduce((sum, e) => sum + e.bytes, 0),
  };
}

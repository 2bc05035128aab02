import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import {
  courseFiles,
  listFiles,
  missingPrecachedFiles,
  offlineSummary,
  precachedUrls,
  readOfflineManifest,
  shellFiles,
  transferBytes,
  writeServiceWorker,
} from '../../../build/offline-precache';

let dir = '';

function write(path: string, text = 'x'): void {
  mkdirSync(join(dir, path, '..'), { recursive: true });
  writeFileSync(join(dir, path), text);
}

const WORKER = 'console.log(self.__ROTATIONS_OFFLINE.version);';
const INDEX = '<!doctype html><link rel="icon" href="./favicon.svg"><script type="module" src="./assets/index-AAAAAAAA.js"></script><link rel="stylesheet" href="./assets/index-BBBBBBBB.css">';

beforeEach(() => {
  dir = mkdtempSync(join(tmpdir(), 'precache-'));
  write('index.html', INDEX);
  write('favicon.svg', '<svg/>');
  write('assets/index-AAAAAAAA.js', 'import("./slide-view-CCCCCCCC.js")');
  write('assets/index-AAAAAAAA.js.map', '{}');
  write('assets/index-BBBBBBBB.css', '@font-face{src:url(./serif-latin-DDDDDDDD.woff2) format("woff2")}');
  write('assets/serif-latin-DDDDDDDD.woff2', 'font');
  write('assets/slide-view-CCCCCCCC.js', 'export {}');
  write('assets/KaTeX_Main-Regular-EEEE-EEE.woff2', 'w2');
  write('assets/KaTeX_Main-Regular-FFFFFFFF.woff', 'w1');
  write('assets/KaTeX_Main-Regular-GGGGGGGG.ttf', 'tt');
  write('assets/Only_Ttf-HHHHHHHH.ttf', 'tt');
});

afterEach(() => rmSync(dir, { recursive: true, force: true }));

describe('the course list', () => {
  it('names every file, in sub-folders too, but no source map, not the worker, and no .woff/.ttf of a face that has a woff2', () => {
    write('sw.js', 'old worker');
    expect(courseFiles(listFiles(dir))).toEqual([
      'assets/KaTeX_Main-Regular-EEEE-EEE.woff2',
      'assets/Only_Ttf-HHHHHHHH.ttf',
      'assets/index-AAAAAAAA.js',
      'assets/index-BBBBBBBB.css',
      'assets/serif-latin-DDDDDDDD.woff2',
      'assets/slide-view-CCCCCCCC.js',
      'favicon.svg',
      'index.html',
    ]);
  });

  it('counts text files at their gzip size and fonts as they are', () => {
    const css = readFileSync(join(dir, 'assets/index-BBBBBBBB.css'));
    expect(transferBytes(dir, 'assets/index-BBBBBBBB.css')).toBe(gzipSync(css).length);
    expect(transferBytes(dir, 'assets/serif-latin-DDDDDDDD.woff2')).toBe(4);
  });
});

describe('the shell', () => {
  it('is index.html, what it links and the woff2 fonts its styles name: no lazy chunk', () => {
    expect(shellFiles((f) => readFileSync(join(dir, f), 'utf8'))).toEqual([
      'assets/index-AAAAAAAA.js',
      'assets/index-BBBBBBBB.css',
      'assets/serif-latin-DDDDDDDD.woff2',
      'favicon.svg',
      'index.html',
    ]);
  });
});

describe('sw.js', () => {
  it('carries the shell as injectManifest wrote it (revisions for unhashed names only) and the course with sizes', async () => {
    const manifest = await writeServiceWorker(dir, WORKER);
    const sw = readFileSync(join(dir, 'sw.js'), 'utf8');
    expect(sw).toContain(WORKER);
    expect(readOfflineManifest(sw)).toEqual(manifest);
    expect(precachedUrls(sw)).toEqual(['assets/index-AAAAAAAA.js', 'assets/index-BBBBBBBB.css', 'assets/serif-latin-DDDDDDDD.woff2', 'favicon.svg', 'index.html']);
    const revisions = Object.fromEntries(manifest.shell.map((e) => [e.url, e.revision]));
    expect(revisions['assets/index-AAAAAAAA.js']).toBeNull();
    expect(revisions['index.html']).toMatch(/^[0-9a-f]{32}$/);
    expect(manifest.course.map((e) => e.url)).toContain('assets/slide-view-CCCCCCCC.js');
    const summary = offlineSummary(manifest);
    expect(summary).toMatchObject({ shellFiles: 5, courseFiles: 8 });
    expect(summary.courseBytes).toBeGreaterThan(summary.shellBytes);
  });

  it('changes its version when a file does, and keeps it when none does', async () => {
    const first = (await writeServiceWorker(dir, WORKER)).version;
    expect((await writeServiceWorker(dir, WORKER)).version).toBe(first);
    write('assets/slide-view-CCCCCCCC.js', 'export const changed = 1');
    expect((await writeServiceWorker(dir, WORKER)).version).not.toBe(first);
  });
});

describe('the missing-file check', () => {
  it('finds nothing missing in a worker written from the folder', async () => {
    await writeServiceWorker(dir, WORKER);
    expect(missingPrecachedFiles(dir)).toEqual([]);
  });

  it('names each listed file that the folder does not have (a chunk removed after listing), shell or course', async () => {
    await writeServiceWorker(dir, WORKER);
    rmSync(join(dir, 'assets/index-AAAAAAAA.js'));
    rmSync(join(dir, 'assets/slide-view-CCCCCCCC.js'));
    expect(missingPrecachedFiles(dir)).toEqual(['assets/index-AAAAAAAA.js', 'assets/slide-view-CCCCCCCC.js']);
  });

  it('counts ./ as index.html', () => {
    writeFileSync(join(dir, 'sw.js'), 'self.__ROTATIONS_OFFLINE = {"version":"v","shell":[{"url":"./","revision":"r"}],"course":[]};\n');
    expect(missingPrecachedFiles(dir)).toEqual([]);
    rmSync(join(dir, 'index.html'));
    expect(missingPrecachedFiles(dir)).toEqual(['./']);
  });

  it('refuses a worker without a precache list instead of passing it', () => {
    writeFileSync(join(dir, 'sw.js'), '// nothing here');
    expect(() => missingPrecachedFiles(dir)).toThrow(/no precache list/);
  });
});

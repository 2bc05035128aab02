import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { listFiles, missingPrecachedFiles, precacheUrls, precachedUrls, serviceWorkerSource, writeServiceWorker } from '../../../build/offline-precache';

let dir = '';

function write(path: string, text = 'x'): void {
  mkdirSync(join(dir, path, '..'), { recursive: true });
  writeFileSync(join(dir, path), text);
}

beforeEach(() => {
  dir = mkdtempSync(join(tmpdir(), 'precache-'));
  write('index.html', '<!doctype html>');
  write('favicon.svg');
  write('assets/app-abc.js');
  write('assets/app-abc.js.map');
  write('assets/fonts/KaTeX_Main-Regular-x.woff2');
});

afterEach(() => rmSync(dir, { recursive: true, force: true }));

describe('the precache list', () => {
  it('names every file written, in sub-folders too, but no source map and not the worker itself', () => {
    write('sw.js', 'old worker');
    expect(precacheUrls(listFiles(dir))).toEqual(['./', './assets/app-abc.js', './assets/fonts/KaTeX_Main-Regular-x.woff2', './favicon.svg', './index.html']);
  });

  it('is what the written sw.js precaches, and the version changes when the files do', () => {
    const urls = writeServiceWorker(dir);
    const first = readFileSync(join(dir, 'sw.js'), 'utf8');
    expect(precachedUrls(first)).toEqual(urls);
    write('assets/demo-new.js');
    writeServiceWorker(dir);
    const second = readFileSync(join(dir, 'sw.js'), 'utf8');
    expect(precachedUrls(second)).toContain('./assets/demo-new.js');
    expect(/const CACHE = '(.*)'/.exec(second)![1]).not.toBe(/const CACHE = '(.*)'/.exec(first)![1]);
  });
});

describe('the missing-file check', () => {
  it('finds nothing missing in a worker written from the folder', () => {
    writeServiceWorker(dir);
    expect(missingPrecachedFiles(dir)).toEqual([]);
  });

  it('names each precached file that the folder does not have (a chunk removed after listing)', () => {
    writeServiceWorker(dir);
    rmSync(join(dir, 'assets/app-abc.js'));
    expect(missingPrecachedFiles(dir)).toEqual(['./assets/app-abc.js']);
  });

  it('counts ./ as index.html', () => {
    writeFileSync(join(dir, 'sw.js'), serviceWorkerSource(['./'], 'v'));
    expect(missingPrecachedFiles(dir)).toEqual([]);
    rmSync(join(dir, 'index.html'));
    expect(missingPrecachedFiles(dir)).toEqual(['./']);
  });

  it('refuses a worker without a precache list instead of passing it', () => {
    writeFileSync(join(dir, 'sw.js'), '// nothing here');
    expect(() => missingPrecachedFiles(dir)).toThrow(/no precache list/);
  });
});

/**
 * Which browser the e2e tests and the benchmarks pick: the tests prefer Chromium's headless shell,
 * the benchmarks the full browser a student runs; $CHROMIUM_PATH overrides both.
 */
import { chmodSync, mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterEach, beforeEach, describe, expect, test } from 'vitest';
// @ts-expect-error plain ES module without types
import { findChromium, findTestBrowser } from '../../../scripts/browser.mjs';

let root = '';
const saved = { PATH: process.env.PATH, CHROMIUM_PATH: process.env.CHROMIUM_PATH };

/** A folder holding executables (shell scripts) with these names. */
function binDir(name: string, executables: string[]): string {
  const dir = join(root, name);
  mkdirSync(dir);
  for (const exe of executables) {
    writeFileSync(join(dir, exe), '#!/bin/sh\n');
    chmodSync(join(dir, exe), 0o755);
  }
  return dir;
}

beforeEach(() => {
  root = mkdtempSync(join(tmpdir(), 'browser-find-'));
  delete process.env.CHROMIUM_PATH;
});
afterEach(() => {
  process.env.PATH = saved.PATH;
  if (saved.CHROMIUM_PATH === undefined) delete process.env.CHROMIUM_PATH;
  else process.env.CHROMIUM_PATH = saved.CHROMIUM_PATH;
  rmSync(root, { recursive: true, force: true });
});

describe('findTestBrowser', () => {
  test('prefers the headless shell on the PATH, even in a later folder than the full browser', () => {
    const full = binDir('a', ['chromium']);
    const shell = binDir('b', ['chromium-headless-shell']);
    process.env.PATH = `${full}:${shell}`;
    expect(findTestBrowser()).toEqual({ path: join(shell, 'chromium-headless-shell'), source: 'PATH', headlessShell: true });
  });

  test('falls back to the full browser, and says it is not the shell', () => {
    const full = binDir('a', ['google-chrome']);
    process.env.PATH = full;
    expect(findTestBrowser()).toMatchObject({ path: join(full, 'google-chrome'), headlessShell: false });
  });

  test('a file that is not executable is not a browser', () => {
    const dir = binDir('a', ['chromium']);
    writeFileSync(join(dir, 'chromium-headless-shell'), 'not a program');
    process.env.PATH = dir;
    expect(findTestBrowser()).toMatchObject({ path: join(dir, 'chromium'), headlessShell: false });
  });

  test('$CHROMIUM_PATH wins, and a wrong one is an error naming it', () => {
    const dir = binDir('a', ['chromium-headless-shell', 'chromium']);
    process.env.PATH = dir;
    process.env.CHROMIUM_PATH = join(dir, 'chromium');
    expect(findTestBrowser()).toMatchObject({ path: join(dir, 'chromium'), source: 'CHROMIUM_PATH', headlessShell: false });
    process.env.CHROMIUM_PATH = join(dir, 'chromium-headless-shell');
    expect(findTestBrowser()).toMatchObject({ source: 'CHROMIUM_PATH', headlessShell: true });
    process.env.CHROMIUM_PATH = join(dir, 'missing');
    expect(() => findTestBrowser()).toThrow(/CHROMIUM_PATH is set to ".*missing", but no executable is there/);
  });
});

describe('findChromium (the benchmarks)', () => {
  test('takes the full browser and never the headless shell', () => {
    const dir = binDir('a', ['chromium-headless-shell', 'chromium']);
    process.env.PATH = dir;
    expect(findChromium()).toEqual({ path: join(dir, 'chromium'), source: 'PATH' });
  });
});

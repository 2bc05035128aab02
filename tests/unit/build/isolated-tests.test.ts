/** Every unit test file that mocks modules or stubs globals runs in the isolated Vitest project. */
import { readdirSync, readFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, test } from 'vitest';
import { ISOLATED_TESTS, NEEDS_ISOLATION } from '../isolated-tests';

const ROOT = fileURLToPath(new URL('../../../', import.meta.url));

function testFiles(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) return testFiles(path);
    return entry.name.endsWith('.test.ts') ? [relative(ROOT, path).split('\\').join('/')] : [];
  });
}

describe('the isolated unit tests', () => {
  test('are exactly the files that mock modules, reset the module cache, stub globals or define custom elements', () => {
    const self = relative(ROOT, fileURLToPath(import.meta.url)).split('\\').join('/'); // its examples below are strings, not calls
    const needing = testFiles(join(ROOT, 'tests/unit')).filter((file) => file !== self && NEEDS_ISOLATION.test(readFileSync(join(ROOT, file), 'utf8')));
    expect(needing.sort()).toEqual([...ISOLATED_TESTS].sort());
  });

  test('the pattern sees what it is for', () => {
    expect(NEEDS_ISOLATION.test("vi.mock('../x', () => ({}))")).toBe(true);
    expect(NEEDS_ISOLATION.test("vi.stubGlobal('Worker', W)")).toBe(true);
    expect(NEEDS_ISOLATION.test("customElements.define('x-y', C)")).toBe(true);
    expect(NEEDS_ISOLATION.test('vi.fn()')).toBe(false);
  });
});

import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { describe, expect, test } from 'vitest';
import { exerciseModuleCode, exercisesPlugin } from '../../../../build/exercises-plugin';
import { REPO_ROOT } from '../../../../build/exercises/discover';

const BROKEN = join(REPO_ROOT, 'tests/fixtures/exercises/broken');
const EXTRA = join(REPO_ROOT, 'tests/fixtures/exercises/extra');

type Hook = (this: unknown, ...args: unknown[]) => unknown;
const call = (plugin: ReturnType<typeof exercisesPlugin>, name: string, ctx: unknown, ...args: unknown[]) =>
  (plugin as unknown as Record<string, Hook>)[name].call(ctx, ...args);

function setUp(dirs: string[], command: 'build' | 'serve') {
  const plugin = exercisesPlugin({ dirs });
  const logged: string[] = [];
  call(plugin, 'configResolved', undefined, { command, logger: { error: (m: string) => logged.push(m) } });
  const ctx = {
    addWatchFile() {},
    error(message: string): never {
      throw new Error(message);
    },
  };
  return { plugin, ctx, logged };
}

describe('the exercises Vite plugin', () => {
  test('a production build with a malformed file fails with the file, field and expectation', () => {
    const { plugin, ctx } = setUp([BROKEN], 'build');
    expect(() => call(plugin, 'buildStart', ctx)).toThrow(
      /tests\/fixtures\/exercises\/broken\/bad-equivalence\.md: answer\.equivalence must be "exact" or "rotation", got "rot"/,
    );
  });

  test('in development a malformed file is logged and listed as broken, the others still load', async () => {
    const { plugin, ctx, logged } = setUp([BROKEN, EXTRA], 'serve');
    call(plugin, 'buildStart', ctx);
    expect(logged.join('\n')).toContain('[exercises] tests/fixtures/exercises/broken/typo-field.md: answer.tolerence is not a known field');
    const code = call(plugin, 'load', ctx, '\0virtual:exercises-index') as string;
    expect(code).toContain('"error":"tests/fixtures/exercises/broken/typo-field.md: answer.tolerence is not a known field');
    expect(code).toContain('console.warn(');
    expect(code).toContain('"fixture-spin": () => import("virtual:exercise/fixture-spin")');
    const broken = call(plugin, 'load', ctx, '\0virtual:exercise/typo-field') as string;
    expect(broken).toMatch(/^throw new Error\(/);
  });

  test('resolves the index and per-exercise modules', () => {
    const { plugin } = setUp([EXTRA], 'build');
    expect(call(plugin, 'resolveId', undefined, 'virtual:exercises-index')).toBe('\0virtual:exercises-index');
    expect(call(plugin, 'resolveId', undefined, 'virtual:exercise/fixture-spin')).toBe('\0virtual:exercise/fixture-spin');
    expect(call(plugin, 'resolveId', undefined, './other')).toBeUndefined();
  });

  test('an exercise module stores repeated strings once and loads back as the same exercise', async () => {
    const { plugin, ctx } = setUp([EXTRA], 'build');
    call(plugin, 'buildStart', ctx);
    const code = call(plugin, 'load', ctx, '\0virtual:exercise/fixture-spin') as string;
    const dir = mkdtempSync(join(tmpdir(), 'exercise-module-'));
    const file = join(dir, 'fixture-spin.mjs');
    writeFileSync(file, code);
    const module = (await import(pathToFileURL(file).href)) as { default: { id: string; variants: unknown[] }; grader?: unknown };
    expect(module.default.id).toBe('fixture-spin');
    expect(module.default.variants).toHaveLength(12);
    expect(module.grader).toBeUndefined();
    const pooled = exerciseModuleCode({ id: 'x', title: 't', tags: [], difficulty: 'easy', file: 'f', variants: [] });
    expect(pooled).toContain('export default {"id":"x"');
  });
});

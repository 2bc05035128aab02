import { describe, expect, it } from 'vitest';
import type { Rolldown } from 'vite';
import { COMPILE_HINT, compileHintsPlugin, wantsCompileHint, withCompileHint } from '../../../build/compile-hints';

/** Runs the plugin's generateBundle on `bundle` as the build would. */
function runPlugin(bundle: Record<string, Partial<Rolldown.OutputChunk> | Partial<Rolldown.OutputAsset>>): void {
  const hook = compileHintsPlugin().generateBundle as { order: string; handler: (options: unknown, bundle: unknown) => void };
  expect(hook.order).toBe('post');
  hook.handler({}, bundle);
}

describe('compile hints', () => {
  it('puts the hint on the first line, once', () => {
    expect(withCompileHint('import{a}from"./a.js";a();')).toBe(`${COMPILE_HINT}\nimport{a}from"./a.js";a();`);
    expect(withCompileHint(withCompileHint('x()'))).toBe(`${COMPILE_HINT}\nx()`);
    expect(COMPILE_HINT).toBe('//# allFunctionsCalledOnLoad');
  });

  it('hints every JavaScript chunk but an entry', () => {
    expect(wantsCompileHint({ isEntry: false, fileName: 'assets/model-abc.js' })).toBe(true);
    expect(wantsCompileHint({ isEntry: true, fileName: 'assets/index-abc.js' })).toBe(false);
    expect(wantsCompileHint({ isEntry: false, fileName: 'assets/model-abc.js.map' })).toBe(false);
  });

  it('changes the chunks of a bundle after Vite has added its own first line, and leaves assets and the entry alone', () => {
    const bundle = {
      'assets/index.js': { type: 'chunk' as const, isEntry: true, fileName: 'assets/index.js', code: 'const __vite__mapDeps=1;main()' },
      'assets/registry.js': { type: 'chunk' as const, isEntry: false, fileName: 'assets/registry.js', code: 'const __vite__mapDeps=2;load()' },
      'assets/style.css': { type: 'asset' as const, fileName: 'assets/style.css', source: 'body{}' },
    };
    runPlugin(bundle);
    expect(bundle['assets/index.js'].code).toBe('const __vite__mapDeps=1;main()');
    expect(bundle['assets/registry.js'].code).toBe(`${COMPILE_HINT}\nconst __vite__mapDeps=2;load()`);
    expect(bundle['assets/style.css'].source).toBe('body{}');
  });
});

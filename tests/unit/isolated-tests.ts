/**
 * The unit test files that need a module graph of their own (vite.config.ts runs them in the
 * `isolated` project): they mock modules, reset the module cache, stub globals or define custom
 * elements, which would leak into or miss the other files of a shared worker. A test
 * (tests/unit/build/isolated-tests.test.ts) finds every such file and fails if it is not listed.
 */
export const ISOLATED_TESTS = [
  'tests/unit/demos/element.test.ts',
  'tests/unit/demos/playground/view.test.ts',
  'tests/unit/lecture/fit-math-layout.test.ts',
  'tests/unit/scene/gpu-warmup.test.ts',
  'tests/unit/scene/stage.test.ts',
  'tests/unit/ui/next-task.test.ts',
];

/** What makes a test file need its own module graph. */
export const NEEDS_ISOLATION = /\bvi\.(mock|doMock|resetModules|stubGlobal)\(|customElements\.define\(/;

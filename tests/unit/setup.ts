// Vitest setup: custom matchers shared by the unit tests (see tests/unit/matchers.ts).
import './matchers';

// Property tests explore new random cases on every local run; in CI they use one fixed seed so a
// run is reproducible (a failure found locally prints its seed and counterexample to replay).
import fc from 'fast-check';
if (process.env.CI) fc.configureGlobal({ seed: 20261213 });

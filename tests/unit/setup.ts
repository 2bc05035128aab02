// Vitest setup: custom matchers shared by the unit tests (see tests/unit/matchers.ts).
import './matchers';

// Property tests explore new random cases on every local run; in CI they use one fixed seed so a
// run is reproducible (a failure found locally prints its seed and counterexample to replay).
import fc from 'fast-check';
if (process.env.CI) fc.configureGlobal({ seed: 20261213 });

// The site's pages are in standards mode (<!DOCTYPE html>), and KaTeX warns on stderr when it is
// loaded into a document that does not say so. happy-dom's document has no compatMode at all; give it
// the real page's.
if (typeof document !== 'undefined' && document.compatMode === undefined) {
  Object.defineProperty(document, 'compatMode', { value: 'CSS1Compat', configurable: true });
}

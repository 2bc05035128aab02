// Vitest setup: custom matchers shared by the unit tests (see tests/unit/matchers.ts).
import './matchers';

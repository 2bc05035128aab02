/**
 * What each live demo shows, in words: printed in place of the demo (a PDF cannot run WebGL), so a
 * printed lecture still says what the student would see and where to open it. The words live in each
 * demo's meta.ts, beside the demo they describe.
 */
import { DEMO_METAS } from '../demos/names';

/** One or two sentences per demo, describing the picture and what to try. */
export const DEMO_DESCRIPTIONS: Readonly<Record<string, string>> = Object.fromEntries(DEMO_METAS.map((m) => [m.name, m.description]));

/**
 * The "Deep-link state keys" table of src/demos/README.md, made from the demos' meta.ts (a unit test
 * checks that the README holds exactly this table, so the README cannot drift from the demos).
 */
import type { DemoMeta } from './meta-types';

/** The Markdown table: one row per demo, its keys and their values. */
export function deepLinkKeysTable(metas: readonly DemoMeta[]): string {
  const rows = metas.map((m) => {
    const keys = m.keys.map((k) => `\`${k.key}\`: ${k.doc}`).join('; ');
    return `| \`${m.name}\` | ${keys}${m.keysNote ? `. ${m.keysNote}` : ''} |`;
  });
  return ['| Demo | Keys |', '| --- | --- |', ...rows].join('\n');
}

/**
 * A demo is one folder: the names, titles, print descriptions, placeholder sizes and the README's
 * key table all come from the folders' meta.ts files.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { demoFolderNames } from '../../../build/demo-folders';
import { deepLinkKeysTable } from '../../../src/demos/keys-table';
import { TRY_THIS_MAX, defaultLabel, defineMeta, tryThisFor } from '../../../src/demos/meta-types';
import { DEMO_METAS, DEMO_NAMES, DEMO_TITLES, isDemoName } from '../../../src/demos/names';
import { DEMO_DESCRIPTIONS } from '../../../src/lecture/demo-descriptions';

describe('the demo registry', () => {
  test('the browser (import.meta.glob) and Node tooling (the folders) find the same demos', () => {
    expect([...DEMO_NAMES].sort()).toEqual(demoFolderNames());
    expect(DEMO_NAMES.length).toBeGreaterThanOrEqual(7);
  });

  test('every meta.ts names its folder and says what the demo shows', () => {
    for (const meta of DEMO_METAS) {
      expect(isDemoName(meta.name)).toBe(true);
      expect(DEMO_TITLES[meta.name as (typeof DEMO_NAMES)[number]]).toBe(meta.title);
      expect(DEMO_DESCRIPTIONS[meta.name as (typeof DEMO_NAMES)[number]]).toBe(meta.description);
      expect(meta.description.length, meta.name).toBeGreaterThan(60);
      expect(meta.keys.length, `${meta.name} documents its deep-link keys`).toBeGreaterThan(0);
      for (const h of Object.values(meta.placeholder)) expect(h, `${meta.name} placeholder`).toBeGreaterThan(10);
    }
    expect(isDemoName('no-such-demo')).toBe(false);
  });

  test('a demo draws with WebGL exactly when its folder makes a three.js stage (it then warms the GPU up while loading)', () => {
    for (const meta of DEMO_METAS) {
      const folder = new URL(`../../../src/demos/${meta.name}/`, import.meta.url);
      const code = readdirSync(folder).filter((f) => f.endsWith('.ts')).map((f) => readFileSync(new URL(f, folder), 'utf8')).join('\n');
      expect(meta.draws, meta.name).toBe(/\bcreateStage\(/.test(code) ? 'webgl' : 'svg');
    }
    expect(DEMO_METAS.filter((m) => m.draws === 'svg').map((m) => m.name)).toEqual(['complex-plane']);
  });

  test('the menu lists the demos in lecture order', () => {
    const slides = DEMO_METAS.map((m) => m.slide);
    expect(slides).toEqual([...slides].sort((a, b) => a - b));
  });

  test("src/demos/README.md's key table is the one made from meta.ts", () => {
    const readme = readFileSync(new URL('../../../src/demos/README.md', import.meta.url), 'utf8');
    const table = deepLinkKeysTable(DEMO_METAS);
    expect(readme.includes(table), `README table out of date; it should read:\n${table}`).toBe(true);
  });

  test('defineMeta fills in the label, the drawing (WebGL unless said) and the keys in their order', () => {
    expect(defaultLabel('Gimbal lock')).toBe('Gimbal lock demo');
    expect(defaultLabel('Double cover: q and −q')).toBe('Double cover demo: q and −q');
    const meta = defineMeta('fixture', { slide: 40, title: 'Fixture', description: 'd', tryThis: 't', placeholder: [30, 40, 50], keys: { b: 'second', a: 'first' } });
    expect(meta).toEqual({
      name: 'fixture', slide: 40, title: 'Fixture', label: 'Fixture demo', description: 'd', tryThis: 't',
      placeholder: { wide: 30, medium: 40, narrow: 50 }, draws: 'webgl',
      keys: [{ key: 'b', doc: 'second' }, { key: 'a', doc: 'first' }],
    });
    expect(defineMeta('fixture', { slide: 40, title: 'Fixture', description: 'd', tryThis: 't', placeholder: [30, 40, 50], keys: {}, draws: 'svg' }).draws).toBe('svg');
  });

  test('every demo has a Try-this line: one short line, and a line for each value of its tryThisBy key', () => {
    for (const meta of DEMO_METAS) {
      const lines = [meta.tryThis, ...Object.values(meta.tryThisBy?.lines ?? {})];
      for (const line of lines) {
        expect(line.trim().length, `${meta.name}: a Try-this line`).toBeGreaterThan(20);
        expect(line.length, `${meta.name}: "${line}" is at most ${TRY_THIS_MAX} characters`).toBeLessThanOrEqual(TRY_THIS_MAX);
        expect(line, `${meta.name}: one line`).not.toMatch(/\n/);
        // Words of the slides, not of the site's source or of the projection's jargon.
        expect(line, `${meta.name}: no jargon`).not.toMatch(/src\/|stereographic|S³|∞/);
      }
    }
    const gizmos = DEMO_METAS.find((m) => m.name === 'gizmos')!;
    expect(Object.keys(gizmos.tryThisBy!.lines).sort()).toEqual(['rotate', 'scale', 'translate']);
  });

  test('tryThisFor picks the line for a value, else the general line', () => {
    const meta = defineMeta('fixture', { slide: 40, title: 'F', description: 'd', tryThis: 'general', tryThisBy: { key: 'mode', lines: { a: 'line a' } }, placeholder: [1, 1, 1], keys: {} });
    expect(tryThisFor(meta, 'a')).toBe('line a');
    expect(tryThisFor(meta, 'b')).toBe('general');
    expect(tryThisFor(meta)).toBe('general');
  });
});

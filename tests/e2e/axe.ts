/**
 * axe-core in the page, injected once per document (a walk through the site by hash navigation keeps
 * the same document, so later audits skip the 0.5 MB script: an audit of one exercise page takes about
 * 0.2 s instead of 1 s with a fresh injection each time, as @axe-core/playwright does).
 */
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import type { Page } from '@playwright/test';
import type { AxeResults, ImpactValue } from 'axe-core';

const AXE_SOURCE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

/** The WCAG 2.1 A and AA rules, the site's target. */
export const WCAG_TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'];

/** What one audit looks at. */
export interface AxeScope {
  /** Only these rules (default: every rule with one of `tags`). */
  readonly rules?: readonly string[];
  readonly tags?: readonly string[];
  /** Only inside this selector (default: the whole document), leaving out these. */
  readonly include?: string;
  readonly exclude?: readonly string[];
  /** Which impacts count (default: serious and critical). */
  readonly impacts?: readonly ImpactValue[];
}

/** The violations on the open page, one readable line each (empty when the page passes). */
export async function axeViolations(page: Page, label: string, scope: AxeScope = {}): Promise<string[]> {
  if (!(await page.evaluate(() => 'axe' in window))) await page.evaluate(AXE_SOURCE);
  const results = await page.evaluate(
    async ({ rules, tags, include, exclude }) => {
      const axe = (window as unknown as { axe: { run(context: unknown, options: unknown): Promise<AxeResults> } }).axe;
      const context = include || exclude.length > 0 ? { include: include ? [include] : [document.documentElement], exclude } : document;
      const runOnly = rules ? { type: 'rule', values: rules } : { type: 'tag', values: tags };
      const { violations } = await axe.run(context, { runOnly, resultTypes: ['violations'] });
      return violations.map((v) => ({ id: v.id, impact: v.impact, help: v.help, targets: v.nodes.slice(0, 3).map((n) => n.target.join(' ')) }));
    },
    { rules: scope.rules ? [...scope.rules] : null, tags: [...(scope.tags ?? WCAG_TAGS)], include: scope.include ?? null, exclude: [...(scope.exclude ?? [])] },
  );
  const impacts = scope.impacts ?? ['serious', 'critical'];
  return results
    .filter((v) => v.impact != null && impacts.includes(v.impact))
    .map((v) => `${label}: ${v.id} (${v.impact}): ${v.help} — ${v.targets.join(' | ')}`);
}

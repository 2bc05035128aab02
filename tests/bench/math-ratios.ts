// Collects the results of tests/bench/math.bench.ts and prints one table of ops/ms and ratios to the
// faster peer (three.js or gl-matrix). Vitest prints its own hz tables per group; this is the summary.
// Benchmark tasks run one after another, so by the time the last ("summary") bench starts, every
// other task has its result.

/** Inputs per benchmark iteration: each iteration does the operation N times on N different inputs. */
export const N = 1000;

export type Variant = 'value' | 'into' | 'three' | 'gl';
export const VARIANT_LABEL: Record<Variant, string> = {
  value: 'this module (value style)',
  into: 'this module (*Into, no allocation)',
  three: 'three.js 0.187',
  gl: 'gl-matrix 3.4.4',
};

interface TinybenchTask {
  name: string;
  result?: { hz: number; min: number; p75: number; rme: number; error?: unknown };
}

const tasks = new Map<string, Map<Variant, TinybenchTask>>();

/** Bench options that remember the tinybench task of (op, variant) for the summary. */
export function track(op: string, variant: Variant, time = 500): { time: number; warmupTime: number; setup: (task: unknown, mode: string) => void } {
  return {
    time,
    warmupTime: 150,
    setup(task, mode) {
      if (mode !== 'run') return;
      if (!tasks.has(op)) tasks.set(op, new Map());
      tasks.get(op)!.set(variant, task as TinybenchTask);
    },
  };
}

/** ops/ms from the best sample (least disturbed by other processes) and from the 75th percentile sample. */
function rates(t: TinybenchTask | undefined): { best: number; p75: number } {
  if (!t?.result || t.result.error) return { best: NaN, p75: NaN };
  return { best: N / t.result.min, p75: N / t.result.p75 };
}

const pad = (s: string, n: number): string => (s.length >= n ? s : s + ' '.repeat(n - s.length));
const lpad = (s: string, n: number): string => (s.length >= n ? s : ' '.repeat(n - s.length) + s);
const num = (v: number): string => (Number.isFinite(v) ? v.toFixed(0) : 'n/a');
const ratio = (v: number): string => (Number.isFinite(v) ? `${v.toFixed(2)}×` : 'n/a');

export interface SummaryRow {
  op: string;
  value: number; into: number; three: number; gl: number;
  peer: string;
  valueRatio: number; intoRatio: number;
  valueRatioP75: number;
}

/** One row per operation, from the best samples; `valueRatioP75` uses the 75th percentiles instead. */
export function summaryRows(): SummaryRow[] {
  const rows: SummaryRow[] = [];
  for (const [op, m] of tasks) {
    const [value, into, three, gl] = (['value', 'into', 'three', 'gl'] as const).map((v) => rates(m.get(v)));
    const peerIsThree = three.best >= gl.best;
    const best = peerIsThree ? three.best : gl.best;
    const bestP75 = Math.max(three.p75, gl.p75);
    rows.push({
      op, value: value.best, into: into.best, three: three.best, gl: gl.best,
      peer: peerIsThree ? 'three.js' : 'gl-matrix',
      valueRatio: value.best / best, intoRatio: into.best / best, valueRatioP75: value.p75 / bestP75,
    });
  }
  return rows;
}

/** Prints the ratio table to stdout. */
export function printSummary(): void {
  const rows = summaryRows();
  const head = ['operation', 'value', '*Into', 'three.js', 'gl-matrix', 'faster peer', 'value/peer', '*Into/peer', 'value/peer (p75)'];
  const w = [14, 8, 8, 9, 9, 11, 10, 10, 16];
  const line = (cells: string[]): string => cells.map((c, n) => (n === 0 || n === 5 ? pad(c, w[n]) : lpad(c, w[n]))).join('  ');
  const out = [
    '',
    `Rotation math, ops per millisecond (higher is better). Each sample runs the operation on ${N} different inputs;`,
    'ops/ms come from the best sample of each benchmark (least disturbed by other processes); the last column compares 75th-percentile samples.',
    'value = this module\'s value-style API (a new object per call); *Into = its allocation-free twins; peers write into a preallocated output.',
    'Ratio = this module / the faster of three.js and gl-matrix; ≥ 1.00× meets the goal (at least as fast as the faster peer).',
    '',
    line(head),
    line(w.map((n) => '-'.repeat(n))),
    ...rows.map((r) => line([r.op, num(r.value), num(r.into), num(r.three), num(r.gl), r.peer, ratio(r.valueRatio), ratio(r.intoRatio), ratio(r.valueRatioP75)])),
    '',
    `Value style ≥ 1.0× the faster peer on ${rows.filter((r) => r.valueRatio >= 1).length} of ${rows.length} operations (best samples).`,
    '',
  ];
  console.log(out.join('\n'));
}

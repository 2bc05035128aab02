import type { FullConfig, FullResult, Reporter, TestCase, TestResult } from '@playwright/test/reporter';
import { basename } from 'node:path';
// @ts-expect-error plain ES module without types, shared with the benchmarks
import { cpuLoopMs, describeMachineSpeed, readCpuTimes } from '../../scripts/machine-speed.mjs';

interface Timing {
  file: string;
  title: string;
  ms: number;
}

type CpuTimes = { total: number; steal: number } | undefined;

/**
 * Prints the suite's wall time, how fast the machine was (a reference loop before and after, and the
 * host's share of CPU time: the same suite takes 2.5 times as long on a slow phase of a shared
 * machine), and then one plain closing line, `e2e: N passed, N failed, N skipped`,
 * that any CI can read. With `E2E_TIMINGS=1` it also prints where the time went: each spec file's
 * summed test time and the slowest tests (to find what to speed up).
 */
export default class SummaryReporter implements Reporter {
  private passed = 0;
  private failed = 0;
  private skipped = 0;
  private workers = 0;
  private readonly timings: Timing[] = [];
  private loopMsBefore = 0;
  private cpuBefore: CpuTimes;

  onBegin(config: FullConfig): void {
    this.workers = config.workers;
    this.loopMsBefore = cpuLoopMs() as number;
    this.cpuBefore = readCpuTimes() as CpuTimes;
  }

  onTestEnd(test: TestCase, result: TestResult): void {
    this.timings.push({ file: basename(test.location.file), title: titleInFile(test), ms: result.duration });
    // Count a test once, by its final outcome (retries included).
    if (result.retry < test.retries && result.status !== 'passed' && result.status !== 'skipped') return;
    if (result.status === 'passed') this.passed++;
    else if (result.status === 'skipped') this.skipped++;
    else this.failed++;
  }

  onEnd(result: FullResult): void {
    if (process.env.E2E_TIMINGS) console.log(timingTable(this.timings));
    console.log(`\ne2e wall time: ${formatDuration(result.duration)} on ${this.workers} worker${this.workers === 1 ? '' : 's'}`);
    const after = readCpuTimes() as CpuTimes;
    console.log(describeMachineSpeed({ loopMsBefore: this.loopMsBefore, loopMsAfter: cpuLoopMs(), before: this.cpuBefore, after }));
    console.log(`e2e: ${this.passed} passed, ${this.failed} failed, ${this.skipped} skipped`);
  }

  printsToStdio(): boolean {
    return true;
  }
}

/** The describe blocks and title of a test, without the root, project and file names. */
function titleInFile(test: TestCase): string {
  const path = test.titlePath();
  const file = path.findIndex((part) => /\.[cm]?[jt]s$/.test(part));
  return path.slice(file + 1).join(' › ');
}

/** `3m 07.2s` or `41.0s`. */
export function formatDuration(ms: number): string {
  const s = ms / 1000;
  if (s < 60) return `${s.toFixed(1)}s`;
  return `${Math.floor(s / 60)}m ${(s % 60).toFixed(1).padStart(4, '0')}s`;
}

/** Per spec file: tests, summed time, slowest test; then the ten slowest tests overall. */
export function timingTable(timings: readonly Timing[]): string {
  const files = new Map<string, Timing[]>();
  for (const t of timings) files.set(t.file, [...(files.get(t.file) ?? []), t]);
  const sum = (ts: readonly Timing[]) => ts.reduce((a, t) => a + t.ms, 0);
  const rows = [...files].sort((a, b) => sum(b[1]) - sum(a[1]));
  const lines = ['\nspec file                         tests   summed test time   slowest test'];
  for (const [file, ts] of rows) {
    const slowest = ts.reduce((a, b) => (b.ms > a.ms ? b : a));
    lines.push(`${file.padEnd(32)} ${String(ts.length).padStart(5)}   ${formatDuration(sum(ts)).padStart(16)}   ${formatDuration(slowest.ms)}`);
  }
  lines.push('\nslowest tests');
  for (const t of [...timings].sort((a, b) => b.ms - a.ms).slice(0, 10)) lines.push(`${formatDuration(t.ms).padStart(9)}  ${t.file}: ${t.title}`);
  return lines.join('\n');
}

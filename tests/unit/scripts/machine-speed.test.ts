/**
 * The machine-speed line of the e2e report: the reference loop, the /proc/stat counters and the
 * sentence made of them.
 */
import { describe, expect, test } from 'vitest';
// @ts-expect-error plain ES module without types
import { cpuLoopMs, describeMachineSpeed, parseCpuTimes } from '../../../scripts/machine-speed.mjs';

// A /proc/stat as Linux 6 writes it (two CPUs): user nice system idle iowait irq softirq steal guest guest_nice.
const STAT = `cpu  3481386 132359 765202 2205416 4664 0 6745 408550 0 0
cpu0 1740000 66000 382000 1102000 2300 0 3300 204000 0 0
cpu1 1741386 66359 383202 1103416 2364 0 3445 204550 0 0
intr 123456 0 0
ctxt 987654
`;

describe('parseCpuTimes', () => {
  test('sums the first eight counters of the machine-wide line and reads steal as the eighth', () => {
    expect(parseCpuTimes(STAT)).toEqual({ total: 3481386 + 132359 + 765202 + 2205416 + 4664 + 0 + 6745 + 408550, steal: 408550 });
  });

  test('a kernel without a steal column (before 2.6.11) counts no steal', () => {
    expect(parseCpuTimes('cpu  100 0 50 850\n')).toEqual({ total: 1000, steal: 0 });
  });

  test('a text without a cpu line, or with garbage in it, gives undefined', () => {
    expect(parseCpuTimes('')).toBeUndefined();
    expect(parseCpuTimes('intr 1 2 3\n')).toBeUndefined();
    expect(parseCpuTimes('cpu  12 x 4 5\n')).toBeUndefined();
    // cpu0 is one core, not the machine: only "cpu " counts.
    expect(parseCpuTimes('cpu0 1 2 3 4\n')).toBeUndefined();
  });
});

describe('cpuLoopMs', () => {
  test('takes longer for more steps (it does the work, it is not folded away)', () => {
    const short = Math.min(...[0, 1, 2].map(() => cpuLoopMs(1_000_000)));
    const long = Math.min(...[0, 1, 2].map(() => cpuLoopMs(20_000_000)));
    expect(short).toBeGreaterThan(0);
    expect(long).toBeGreaterThan(short * 3);
  });
});

describe('describeMachineSpeed', () => {
  test('gives both loop times and the host’s share of the CPU time between the readings', () => {
    const line = describeMachineSpeed({
      loopMsBefore: 151.6,
      loopMsAfter: 420.2,
      before: { total: 10_000, steal: 100 },
      after: { total: 12_000, steal: 600 },
    });
    expect(line).toBe('machine: a fixed CPU loop (100M steps) took 152 ms before and 420 ms after; the host took 25.0% of the CPU time (steal)');
  });

  test('without counters (not Linux), or with counters that did not move, gives the loop times alone', () => {
    const alone = 'machine: a fixed CPU loop (100M steps) took 150 ms before and 160 ms after';
    expect(describeMachineSpeed({ loopMsBefore: 150, loopMsAfter: 160 })).toBe(alone);
    expect(describeMachineSpeed({ loopMsBefore: 150, loopMsAfter: 160, before: { total: 5, steal: 0 }, after: { total: 5, steal: 0 } })).toBe(alone);
  });
});

// How fast the machine was while something was timed. A wall time means little without it: this
// project's 2-core test machines run the same CPU-bound loop anywhere from 0.42 s to 1.15 s, minutes
// apart, with nothing else running, and the e2e suite's wall time follows (3.5 to 9 minutes).
import { readFileSync } from 'node:fs';

/** Steps of the reference loop: about 0.15 s on this project's machines on a fast day. */
export const LOOP_STEPS = 100_000_000;

/**
 * Milliseconds that one fixed, single-threaded integer loop takes: a yardstick for the CPU time a
 * process gets right now (it grows when the host is busy or throttles the machine).
 * @param {number} [steps]
 * @returns {number}
 */
export function cpuLoopMs(steps = LOOP_STEPS) {
  const start = performance.now();
  let sum = 0;
  for (let i = 0; i < steps; i++) sum = (sum + (i % 7)) | 0;
  const ms = performance.now() - start;
  // Using the sum keeps the loop from being optimized away.
  return sum === -1 ? ms + 1 : ms;
}

/**
 * The machine-wide CPU counters of a `/proc/stat` text, in clock ticks: all time, and the time the
 * hypervisor gave to others while this machine wanted to run (steal).
 * @param {string} procStat
 * @returns {{ total: number, steal: number } | undefined} undefined when the text has no `cpu` line
 */
export function parseCpuTimes(procStat) {
  const line = procStat.split('\n').find((l) => /^cpu\s/.test(l));
  if (!line) return undefined;
  const fields = line.trim().split(/\s+/).slice(1).map(Number);
  // user nice system idle iowait irq softirq steal [guest guest_nice]: guest time is already in user.
  const counted = fields.slice(0, 8);
  if (counted.length < 4 || counted.some((n) => !Number.isFinite(n))) return undefined;
  return { total: counted.reduce((a, b) => a + b, 0), steal: counted[7] ?? 0 };
}

/**
 * This machine's CPU counters now, or undefined where there is no `/proc/stat` (not Linux).
 * @returns {{ total: number, steal: number } | undefined}
 */
export function readCpuTimes() {
  try {
    return parseCpuTimes(readFileSync('/proc/stat', 'utf8'));
  } catch {
    return undefined;
  }
}

/**
 * One line for a report: the reference loop's time at the start and at the end of a run, and the
 * share of CPU time the host took (steal) between two readings of the counters, when there are any.
 * @param {{ loopMsBefore: number, loopMsAfter: number, before?: { total: number, steal: number }, after?: { total: number, steal: number } }} m
 * @returns {string}
 */
export function describeMachineSpeed({ loopMsBefore, loopMsAfter, before, after }) {
  const loop = `a fixed CPU loop (${LOOP_STEPS / 1e6}M steps) took ${Math.round(loopMsBefore)} ms before and ${Math.round(loopMsAfter)} ms after`;
  if (!before || !after || after.total <= before.total) return `machine: ${loop}`;
  const share = (100 * (after.steal - before.steal)) / (after.total - before.total);
  return `machine: ${loop}; the host took ${share.toFixed(1)}% of the CPU time (steal)`;
}

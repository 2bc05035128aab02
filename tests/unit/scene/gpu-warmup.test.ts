/** The GPU warm-up: one worker per page, ended once it reports; it never rejects and never waits forever. */
import { afterEach, describe, expect, test, vi } from 'vitest';

/** A stand-in Worker: records what the page did with it; `report()` plays the worker's message. */
class FakeWorker extends EventTarget {
  static made: FakeWorker[] = [];
  terminated = false;
  constructor(
    readonly url: URL,
    readonly options: WorkerOptions,
  ) {
    super();
    FakeWorker.made.push(this);
  }
  terminate(): void {
    this.terminated = true;
  }
  report(): void {
    this.dispatchEvent(new MessageEvent('message', { data: true }));
  }
}

async function freshModule() {
  vi.resetModules();
  return import('../../../src/scene/gpu-warmup');
}

afterEach(() => {
  vi.unstubAllGlobals();
  vi.useRealTimers();
  FakeWorker.made = [];
});

describe('warmUpGpu', () => {
  test('starts one module worker per page, resolves when it reports, and ends it', async () => {
    vi.stubGlobal('Worker', FakeWorker);
    vi.stubGlobal('OffscreenCanvas', class {});
    const { warmUpGpu } = await freshModule();
    let done = false;
    const first = warmUpGpu().then(() => (done = true));
    const second = warmUpGpu();
    expect(FakeWorker.made).toHaveLength(1);
    expect(FakeWorker.made[0]!.options.type).toBe('module');
    expect(FakeWorker.made[0]!.url.pathname).toMatch(/gpu-warmup\.worker\.ts$/);
    await Promise.resolve();
    expect(done).toBe(false);
    FakeWorker.made[0]!.report();
    await first;
    await second;
    expect(FakeWorker.made[0]!.terminated).toBe(true);
    await warmUpGpu();
    expect(FakeWorker.made, 'a later demo on the same page starts no second worker').toHaveLength(1);
  });

  test('a worker that fails to start or never reports does not hold the demo back', async () => {
    vi.useFakeTimers();
    vi.stubGlobal('Worker', FakeWorker);
    vi.stubGlobal('OffscreenCanvas', class {});
    const { warmUpGpu, GPU_WARMUP_TIMEOUT_MS } = await freshModule();
    let done = false;
    void warmUpGpu().then(() => (done = true));
    await vi.advanceTimersByTimeAsync(GPU_WARMUP_TIMEOUT_MS - 1);
    expect(done).toBe(false);
    await vi.advanceTimersByTimeAsync(1);
    expect(done).toBe(true);
    expect(FakeWorker.made[0]!.terminated, 'a late worker is not cut off mid-load').toBe(false);
    FakeWorker.made[0]!.report();
    expect(FakeWorker.made[0]!.terminated, 'and is ended once it reports').toBe(true);

    const again = await freshModule();
    let failed = false;
    void again.warmUpGpu().then(() => (failed = true));
    const error = new Event('error', { cancelable: true });
    FakeWorker.made[1]!.dispatchEvent(error);
    await Promise.resolve();
    expect(failed).toBe(true);
    expect(error.defaultPrevented, 'no page error for a worker that cannot start').toBe(true);
  });

  test('resolves at once where there is no Worker or no OffscreenCanvas', async () => {
    vi.stubGlobal('Worker', undefined);
    const { warmUpGpu } = await freshModule();
    await expect(warmUpGpu()).resolves.toBeUndefined();
    vi.stubGlobal('Worker', FakeWorker);
    vi.stubGlobal('OffscreenCanvas', undefined);
    const other = await freshModule();
    await expect(other.warmUpGpu()).resolves.toBeUndefined();
    expect(FakeWorker.made).toHaveLength(0);
  });

  test('a Worker constructor that throws (e.g. a blocked worker URL) counts as done', async () => {
    vi.stubGlobal('Worker', class {
      constructor() {
        throw new Error('blocked');
      }
    });
    vi.stubGlobal('OffscreenCanvas', class {});
    const { warmUpGpu } = await freshModule();
    await expect(warmUpGpu()).resolves.toBeUndefined();
  });
});

/**
 * Warming up the GPU connection off the main thread, while a demo's code downloads.
 *
 * Why: the first WebGL context of a page makes the browser connect the page to its GPU process, and
 * `getContext` waits for that on the main thread. Measured in headless Chromium with SwiftShader, it
 * blocks 150–1000 ms (a second context takes about 13 ms), which was most of a demo page's blocking
 * time. A worker that makes a throwaway context pays that wait on its own thread; once it reports, the
 * stage's own `getContext` takes about 10 ms. With a hardware GPU the wait is shorter, and the same
 * order (connect first, while the code downloads) still takes it off the main thread.
 */

/** How long a demo waits for the warm-up at most: past this it makes its context anyway (no worse than without); the worker still ends when it reports. */
export const GPU_WARMUP_TIMEOUT_MS = 1500;

let warming: Promise<void> | null = null;

/**
 * Starts the warm-up once per page (later calls get the same promise) and resolves when it is done,
 * failed or timed out: never rejects, and resolves at once where workers or OffscreenCanvas are missing.
 */
export function warmUpGpu(): Promise<void> {
  warming ??= new Promise<void>((resolve) => {
    if (typeof Worker !== 'function' || typeof OffscreenCanvas !== 'function') return resolve();
    let worker: Worker;
    try {
      worker = new Worker(new URL('./gpu-warmup.worker.ts', import.meta.url), { type: 'module' });
    } catch {
      return resolve();
    }
    // The demo stops waiting at the timeout, but the worker is ended only once it has reported: ended
    // earlier, its script's request could be cut off mid-way (seen on a loaded machine, where the page's
    // network then never went idle).
    const timer = setTimeout(resolve, GPU_WARMUP_TIMEOUT_MS);
    const finish = (): void => {
      clearTimeout(timer);
      worker.terminate();
      resolve();
    };
    worker.addEventListener('message', finish);
    worker.addEventListener('error', (event) => {
      event.preventDefault(); // a worker that cannot start is no page error: the stage simply connects itself
      finish();
    });
  });
  return warming;
}

/**
 * "Make the whole course available offline": a quiet control at the foot of the page that asks the
 * service worker to fetch the course files it has not cached yet, in small batches in idle time
 * (the page stays responsive), with progress and a done state. It starts by itself only where the
 * browser does not ask to save data, and never during a first visit's loading: on a return visit
 * once the page is idle, on a first visit after the student's first step (a click, a key, a new
 * route), so that a first look at one slide downloads that slide only.
 */
import { messageSW } from 'workbox-window';
import { h } from '../ui/dom';
import { formatBytes, planBatches } from './sw/batches';
import type { CacheFilesResult, CourseStatus, WorkerRequest } from './sw/protocol';

/** What src/app/offline.ts tells the control. */
export interface CourseControl {
  /** A worker controls the page now; `loadedBeforeControl` when the page loaded before it did (a first visit). */
  controlled(options: { loadedBeforeControl: boolean }): void;
}

interface NetworkInformationLike {
  saveData?: boolean;
}

/** True when the browser asks sites to save data (Chrome's Data Saver, Android's data saver mode). */
export function savesData(nav: Navigator = navigator): boolean {
  return (nav as Navigator & { connection?: NetworkInformationLike }).connection?.saveData === true;
}

/** Waits for a quiet moment of the main thread (requestIdleCallback where there is one). */
function idle(): Promise<void> {
  return new Promise((done) => {
    if ('requestIdleCallback' in window) requestIdleCallback(() => done(), { timeout: 2000 });
    else setTimeout(done, 50);
  });
}

/** Posts `request` to the worker that controls the page and waits for its reply (or rejects after `timeoutMs`). */
async function ask<T>(request: WorkerRequest, timeoutMs: number): Promise<T> {
  const worker = navigator.serviceWorker.controller;
  if (!worker) throw new Error('no service worker controls the page');
  let timer: ReturnType<typeof setTimeout> | undefined;
  const timeout = new Promise<never>((_, fail) => (timer = setTimeout(() => fail(new Error(`${request.type}: no reply`)), timeoutMs)));
  try {
    return (await Promise.race([messageSW(worker, request), timeout])) as T;
  } finally {
    clearTimeout(timer);
  }
}

/** The same-scope files this page fetched, as the Resource Timing entries name them. */
function loadedFiles(): string[] {
  const scope = new URL('./', location.href).href;
  return performance
    .getEntriesByType('resource')
    .map((entry) => entry.name)
    .filter((url) => url.startsWith(scope));
}

/** Adds the control (hidden until a worker answers) to the end of `root`. */
export function startCourseControl(root: HTMLElement, { returning }: { returning: boolean }): CourseControl {
  const button = h('button', { type: 'button', class: 'offline-course-start' });
  const state = h('span', { class: 'offline-course-state', role: 'status' });
  const footer = h('footer', { class: 'offline-course', hidden: true }, button, state);
  root.append(footer);
  let running = false;

  const show = (status: CourseStatus) => {
    footer.hidden = false;
    const done = status.missing.length === 0;
    button.hidden = done;
    button.textContent = `Make the whole course available offline (${formatBytes(status.totalBytes)})`;
    state.textContent = done ? 'Available offline' : '';
    footer.dataset.state = done ? 'done' : 'partial';
  };

  async function makeAvailable(): Promise<void> {
    if (running) return;
    running = true;
    try {
      let status = await ask<CourseStatus>({ type: 'COURSE_STATUS' }, 15_000);
      show(status);
      const total = status.totalBytes;
      let have = total - status.missing.reduce((sum, e) => sum + e.bytes, 0);
      footer.dataset.state = 'running';
      button.hidden = true; // the status says the progress
      for (const batch of planBatches(status.missing)) {
        state.textContent = `Making the course available offline… ${Math.floor((100 * have) / total)} %`;
        await idle();
        if (!navigator.onLine) throw new Error('offline');
        const result = await ask<CacheFilesResult>({ type: 'CACHE_FILES', urls: batch.map((e) => e.url) }, 60_000);
        if (result.failed.length > 0) throw new Error(`not cached: ${result.failed.join(', ')}`);
        have += batch.reduce((sum, e) => sum + e.bytes, 0);
      }
      status = await ask<CourseStatus>({ type: 'COURSE_STATUS' }, 15_000);
      show(status);
    } catch {
      // Offline or the host failed: what was cached stays; the button tries the rest again.
      footer.dataset.state = 'partial';
      button.hidden = false;
      state.textContent = navigator.onLine ? 'Some files could not be saved.' : 'Paused while offline.';
    } finally {
      running = false;
    }
  }
  button.addEventListener('click', () => void makeAvailable());

  /** Starts by itself after `trigger`, then in idle time; never where the browser asks to save data. */
  // data-auto says what the control waits for (tests and a curious student's devtools read it).
  const startLater = (trigger: Promise<void>, waitingFor: string) => {
    if (savesData()) {
      footer.dataset.auto = 'save-data';
      return;
    }
    footer.dataset.auto = waitingFor;
    void trigger.then(idle).then(() => {
      footer.dataset.auto = 'started';
      if (footer.dataset.state === 'partial') return makeAvailable();
    });
  };
  const firstStep = () =>
    new Promise<void>((done) => {
      const events = ['pointerdown', 'keydown', 'hashchange'] as const;
      const go = () => {
        for (const name of events) window.removeEventListener(name, go, true);
        done();
      };
      for (const name of events) window.addEventListener(name, go, true);
    });

  return {
    controlled({ loadedBeforeControl }) {
      void (async () => {
        try {
          // What this first visit loaded before the worker took over, so this route reloads offline
          // (from the browser's HTTP cache where it can: no second download).
          if (loadedBeforeControl) await ask<CacheFilesResult>({ type: 'CACHE_FILES', urls: loadedFiles() }, 60_000);
          show(await ask<CourseStatus>({ type: 'COURSE_STATUS' }, 15_000));
        } catch {
          return; // a worker that does not answer (an older one): no control
        }
        startLater(returning ? Promise.resolve() : firstStep(), returning ? 'idle' : 'first-step');
      })();
    },
  };
}

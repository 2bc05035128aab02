/**
 * Offline support in the page: registers the built site's service worker (workbox-window), shows a
 * note while the browser is offline, a quiet "A new version is ready: Reload" note when a new build
 * waits, and the control that makes the whole course available offline (src/app/offline-course.ts).
 */
import { Workbox } from 'workbox-window';
import { h } from '../ui/dom';
import { startCourseControl } from './offline-course';

/** How often an open tab asks the host for a new build (also when it comes back to the foreground). */
const UPDATE_CHECK_INTERVAL_MS = 30 * 60_000;

let workbox: Workbox | undefined;
let updateNote: HTMLElement | undefined;
let reloadAsked = false;

/** True when the built site's worker may run here (not in the dev server, not from a file). */
function workerSupported(): boolean {
  return import.meta.env.PROD && 'serviceWorker' in navigator && location.protocol !== 'file:';
}

/** Registers `sw.js` (built site only) and adds the offline note, the update note and the course control to `root`. */
export function startOfflineSupport(root: HTMLElement): void {
  const note = h(
    'p',
    { class: 'offline-note', role: 'status', hidden: true },
    'You are offline. The slides, demos and exercises you have loaded keep working; progress is saved on this device.',
  );
  updateNote = h(
    'p',
    { class: 'update-note', role: 'status', hidden: true },
    'A new version of the course is ready. ',
    h('button', { type: 'button', class: 'update-reload' }, 'Reload'),
  );
  updateNote.querySelector('button')!.addEventListener('click', () => void reloadToNewVersion());
  root.prepend(note, updateNote);
  const sync = () => (note.hidden = navigator.onLine);
  window.addEventListener('online', sync);
  window.addEventListener('offline', sync);
  sync();
  if (!workerSupported()) return;

  const controlledAtLoad = navigator.serviceWorker.controller !== null;
  const course = startCourseControl(root, { returning: controlledAtLoad });
  workbox = new Workbox('./sw.js');
  // A new build installed and waits: this tab keeps its version (the old worker serves it) until Reload.
  workbox.addEventListener('waiting', showUpdateNote);
  workbox.addEventListener('controlling', (event) => {
    if (reloadAsked) location.reload();
    // Another tab let the new version take over: this page's older files may be gone, so offer the reload.
    else if (event.isUpdate) showUpdateNote();
    else course.controlled({ loadedBeforeControl: true });
  });
  workbox.register().then(
    () => controlledAtLoad && course.controlled({ loadedBeforeControl: false }),
    () => {
      // No offline copy (e.g. private mode or an http host): the site still works online.
    },
  );
  let lastCheck = Date.now();
  const check = () => {
    if (Date.now() - lastCheck < 60_000 || !navigator.onLine) return;
    lastCheck = Date.now();
    void workbox?.update().catch(() => undefined);
  };
  document.addEventListener('visibilitychange', () => document.visibilityState === 'visible' && check());
  setInterval(check, UPDATE_CHECK_INTERVAL_MS);
}

function showUpdateNote(): void {
  if (updateNote) updateNote.hidden = false;
}

/**
 * Lets the waiting worker take over and reloads once it controls the page (workbox-window's
 * `controlling`); reloads at once when nothing waits.
 */
export async function reloadToNewVersion(): Promise<void> {
  const registration = workerSupported() ? await navigator.serviceWorker.getRegistration() : undefined;
  if (!workbox || !registration?.waiting) {
    location.reload();
    return;
  }
  reloadAsked = true;
  workbox.messageSkipWaiting();
}

/**
 * Called when a view's code failed to load while online: in a tab opened before an update, the file
 * it asked for may be gone from the host (a new build replaced it) and missing from the old version's
 * caches. Asks the host for a new build; true when one waits (the update note is shown then), so the
 * page can offer "Reload" instead of an error.
 */
export async function newVersionReady(): Promise<boolean> {
  if (!workerSupported() || !workbox || !navigator.onLine) return false;
  const registration = await navigator.serviceWorker.getRegistration();
  if (!registration) return false;
  if (!registration.waiting) {
    // A slow host must not keep the page at "Loading…": the error page shows after 10 s at most.
    await Promise.race([registration.update().catch(() => undefined), new Promise((done) => setTimeout(done, 10_000))]);
    const installing = registration.installing;
    if (installing) await installed(installing);
  }
  if (!registration.waiting) return false;
  showUpdateNote();
  return true;
}

/** Resolves once `worker` installed (or failed: redundant), at most after 20 s. */
function installed(worker: ServiceWorker): Promise<void> {
  return new Promise((done) => {
    const timer = setTimeout(done, 20_000);
    const settle = () => {
      if (worker.state === 'installing') return;
      clearTimeout(timer);
      done();
    };
    worker.addEventListener('statechange', settle);
    settle();
  });
}

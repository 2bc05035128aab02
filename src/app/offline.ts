/**
 * Offline support in the page: registers the service worker of the built site and shows a visible
 * note while the browser is offline (the precached lecture keeps working).
 */
import { h } from '../ui/dom';

/** Registers `sw.js` (built site only) and keeps an offline note in `root` in sync with the network. */
export function startOfflineSupport(root: HTMLElement): void {
  if (import.meta.env.PROD && 'serviceWorker' in navigator && location.protocol !== 'file:') {
    navigator.serviceWorker.register('./sw.js').catch(() => {
      // No offline copy (e.g. private mode or an http host): the site still works online.
    });
  }
  const note = h(
    'p',
    { class: 'offline-note', role: 'status', hidden: true },
    'You are offline. The slides, demos and exercises you have loaded keep working; progress is saved on this device.',
  );
  root.prepend(note);
  const sync = () => (note.hidden = navigator.onLine);
  window.addEventListener('online', sync);
  window.addEventListener('offline', sync);
  sync();
}

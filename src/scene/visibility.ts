/**
 * "Mount while visible", once for demos and exercises: call `show` when an element comes near the
 * viewport and `hide` when it leaves, so a page with many 3D views holds only a few WebGL contexts
 * (Chromium keeps 16) and builds nothing the reader never scrolls to.
 */

/** How far outside the viewport an element counts as visible, so it is ready when scrolled to. */
export const VISIBILITY_MARGIN = '200px 0px';

/** Callbacks of `watchVisibility`. */
export interface VisibilityCallbacks {
  show(): void;
  hide?(): void;
}

/**
 * Watches `element`; returns a function that stops watching. Without IntersectionObserver (old
 * browsers, test DOMs) the element counts as visible at once and never hides.
 */
export function watchVisibility(element: Element, callbacks: VisibilityCallbacks, margin: string = VISIBILITY_MARGIN): () => void {
  if (typeof IntersectionObserver !== 'function') {
    callbacks.show();
    return () => {};
  }
  let visible = false;
  const observer = new IntersectionObserver(
    (entries) => {
      // The last entry is the element's current state (several may be queued since the last callback).
      const now = entries[entries.length - 1]?.isIntersecting ?? false;
      if (now === visible) return;
      visible = now;
      if (now) callbacks.show();
      else callbacks.hide?.();
    },
    { rootMargin: margin },
  );
  observer.observe(element);
  return () => observer.disconnect();
}

/**
 * What a 3D figure shows until its first picture: the demo's title and a quiet "drawing…" on the
 * page's background, over the canvas and its captions, then a short fade. Without it a student saw a
 * blank (black, then grey) box with captions on top for the 1–4 s a software GPU takes to compile the
 * first shaders.
 */
import { h } from '../ui/dom';

/** How long the note takes to fade once the picture is drawn (none under reduced motion: demo.css). */
export const DRAWING_FADE_MS = 200;

/** The words of the note under the title. */
export const DRAWING_TEXT = 'drawing…';

/**
 * Covers `figure` with the note until `drawn` settles, then fades it out and removes it. The figure's
 * `data-picture` says where it is: `drawing`, then `drawn` (tests and styles read it). Returns a
 * function that removes the note at once (the demo's dispose).
 */
export function showDrawingNote(figure: HTMLElement, title: string, drawn: Promise<unknown>): () => void {
  // aria-hidden: the element's placeholder already said "loading" to a screen reader, and the canvas
  // has its own name; announcing "drawing…" for a moment would only interrupt.
  const note = h('div', { class: 'demo-drawing', 'aria-hidden': 'true' }, h('p', { class: 'demo-drawing-title' }, title), h('p', { class: 'demo-drawing-text' }, DRAWING_TEXT));
  figure.append(note);
  figure.dataset.picture = 'drawing';
  let timer: ReturnType<typeof setTimeout> | undefined;
  let removed = false;
  const remove = (): void => {
    if (removed) return;
    removed = true;
    clearTimeout(timer);
    note.remove();
  };
  const settle = (): void => {
    if (removed) return;
    figure.dataset.picture = 'drawn';
    note.classList.add('is-fading');
    // transitionend does not fire where no transition runs (reduced motion, a hidden tab): a timer ends it too.
    note.addEventListener('transitionend', remove, { once: true });
    timer = setTimeout(remove, DRAWING_FADE_MS + 100);
  };
  drawn.then(settle, settle);
  return remove;
}

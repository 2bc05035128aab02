// @vitest-environment happy-dom
/** The note a 3D figure shows until its first picture: there at once, gone after the picture, removable. */
import { afterEach, beforeEach, describe, expect, test, vi } from 'vitest';
import { DRAWING_FADE_MS, DRAWING_TEXT, showDrawingNote } from '../../../src/scene/drawing-note';

let figure: HTMLElement;
beforeEach(() => {
  vi.useFakeTimers();
  figure = document.createElement('div');
  document.body.append(figure);
});
afterEach(() => {
  figure.remove();
  vi.useRealTimers();
});

describe('showDrawingNote', () => {
  test('shows the title and "drawing…" until the picture is drawn, then fades and is removed', async () => {
    let drawn!: () => void;
    showDrawingNote(figure, 'SLERP vs NLERP', new Promise<void>((r) => (drawn = r)));
    const note = figure.querySelector('.demo-drawing');
    expect(note?.textContent).toBe(`SLERP vs NLERP${DRAWING_TEXT}`);
    expect(figure.dataset.picture).toBe('drawing');
    await vi.advanceTimersByTimeAsync(5000);
    expect(figure.querySelector('.demo-drawing')).not.toBeNull(); // no picture yet: the note stays
    drawn();
    await vi.advanceTimersByTimeAsync(0);
    expect(figure.dataset.picture).toBe('drawn');
    expect(note?.classList.contains('is-fading')).toBe(true);
    await vi.advanceTimersByTimeAsync(DRAWING_FADE_MS + 100);
    expect(figure.querySelector('.demo-drawing')).toBeNull();
  });

  test('a failed picture ends the note too (the stage says what went wrong itself)', async () => {
    showDrawingNote(figure, 'Hypersphere', Promise.reject(new Error('context lost')));
    await vi.advanceTimersByTimeAsync(DRAWING_FADE_MS + 100);
    expect(figure.querySelector('.demo-drawing')).toBeNull();
    expect(figure.dataset.picture).toBe('drawn');
  });

  test('the returned function removes the note at once (a demo disposed before its first frame)', () => {
    const remove = showDrawingNote(figure, 'Gizmos', new Promise<void>(() => {}));
    remove();
    expect(figure.querySelector('.demo-drawing')).toBeNull();
  });
});

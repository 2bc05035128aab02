/**
 * The deck's navigation rules as pure functions (no DOM), so they are unit-tested: which slide comes
 * before and after, which key does what, and when a key press belongs to a form field instead.
 */

/** What a key press asks the deck to do. */
export type DeckAction = 'prev' | 'next' | 'first' | 'last' | 'overview' | 'presenter' | 'fullscreen' | 'large';

/** The slide numbers before and after `n` in `slides` (deck order), or undefined at the ends. */
export function neighbours(slides: readonly number[], n: number): { prev?: number; next?: number } {
  const at = slides.indexOf(n);
  if (at < 0) return {};
  return { prev: slides[at - 1], next: slides[at + 1] };
}

/** The slide that `action` leads to from `n`, or undefined when there is none (already at an end). */
export function targetSlide(slides: readonly number[], n: number, action: DeckAction): number | undefined {
  switch (action) {
    case 'prev':
      return neighbours(slides, n).prev;
    case 'next':
      return neighbours(slides, n).next;
    case 'first':
      return slides[0] === n ? undefined : slides[0];
    case 'last':
      return slides[slides.length - 1] === n ? undefined : slides[slides.length - 1];
    default:
      return undefined;
  }
}

/** The parts of a KeyboardEvent that decide the action (so tests need no DOM). */
export interface KeyPress {
  readonly key: string;
  readonly shiftKey?: boolean;
  readonly altKey?: boolean;
  readonly ctrlKey?: boolean;
  readonly metaKey?: boolean;
}

/**
 * Maps a key press to a deck action, as in reveal.js: ←/→, PageUp/PageDown, Space (Shift+Space goes
 * back), Home/End, O (overview), P (presenter view), F (fullscreen), L (large type).
 * Keys with Ctrl/Alt/Meta are the browser's (Alt+← is "back"), so they map to nothing.
 */
export function actionForKey(press: KeyPress): DeckAction | undefined {
  if (press.altKey || press.ctrlKey || press.metaKey) return undefined;
  switch (press.key) {
    case 'ArrowLeft':
    case 'PageUp':
      return 'prev';
    case 'ArrowRight':
    case 'PageDown':
      return 'next';
    case ' ':
    case 'Spacebar':
      return press.shiftKey ? 'prev' : 'next';
    case 'Home':
      return 'first';
    case 'End':
      return 'last';
    case 'o':
    case 'O':
      return 'overview';
    case 'p':
    case 'P':
      return 'presenter';
    case 'f':
    case 'F':
      return 'fullscreen';
    case 'l':
    case 'L':
      return 'large';
    default:
      return undefined;
  }
}

/** The parts of an element that tell whether it takes keys itself. */
export interface KeyTargetLike {
  readonly tagName: string;
  readonly isContentEditable?: boolean;
  getAttribute(name: string): string | null;
  closest(selector: string): unknown;
}

/**
 * Selector of everything that handles keys itself: form fields (typing a space or an arrow there must
 * not turn the slide), ARIA widgets that use arrows, the embedded demos and exercises, and a focused
 * wide table (its arrow keys scroll it sideways).
 */
export const KEY_OWNERS =
  'input, textarea, select, [contenteditable=""], [contenteditable="true"], [role="slider"], [role="spinbutton"], [role="textbox"], [role="listbox"], [role="menu"], [role="radiogroup"], [role="tablist"], [role="grid"], rotation-demo, rotation-exercise, quaternion-calculator, dialog, .table-scroll';

/** True when a key press on `target` belongs to the element (a text field, a demo's slider…), not the deck. */
export function keyBelongsToTarget(target: KeyTargetLike | null): boolean {
  if (!target || typeof target.closest !== 'function') return false;
  if (target.isContentEditable) return true;
  return target.closest(KEY_OWNERS) !== null;
}

/** Deck modes carried in the route's query, so a link can open the presenter or print view. */
export interface DeckModes {
  readonly presenter: boolean;
  readonly print: boolean;
  readonly large: boolean;
}

/** Reads the deck modes from a route query (`?presenter`, `?print`, `?large`; any value but "0"/"false" is on). */
export function modesFromQuery(query: Readonly<Record<string, string>>): DeckModes {
  const on = (key: string) => key in query && query[key] !== '0' && query[key] !== 'false';
  return { presenter: on('presenter'), print: on('print'), large: on('large') };
}

/** The hash of slide `n` with the given modes (print is never carried over by navigation). */
export function slideHash(n: number, modes: Partial<DeckModes> = {}): string {
  const flags = (['presenter', 'print', 'large'] as const).filter((k) => modes[k]);
  return `#/slide/${n}${flags.length ? '?' + flags.join('&') : ''}`;
}

/**
 * The playground's guided example ("A first example, step by step": the demo's Try-this line says what
 * to try in general, this walks one case): three steps shown when it opens on its own page, until the student hides the
 * guide (remembered in localStorage; a storage that throws or holds anything unexpected shows it again
 * and never breaks the page).
 *
 *   1. Type 90° about Y in the axis + angle field (a button takes the keyboard there).
 *   2. Watch the quaternion become (0, 0.7071, 0, 0.7071): steps 1 and 2 are ticked when it does.
 *   3. Compare the engines' lines (a button opens and shows the engine panel).
 */
import type { QuaternionLike } from '../../math';
import { h } from '../../ui/dom';

/** The localStorage key and the one value that means "hidden". */
export const GUIDE_STORAGE_KEY = 'rotations:playground-guide';
export const GUIDE_HIDDEN = 'hidden';

/** True if q is 90° about +Y up to sign: (0, √½, 0, √½). */
export function isQuarterTurnAboutY(q: QuaternionLike): boolean {
  const s = Math.SQRT1_2;
  const sign = q.w < 0 ? -1 : 1;
  return Math.abs(sign * q.x) < 5e-4 && Math.abs(sign * q.y - s) < 5e-4 && Math.abs(sign * q.z) < 5e-4 && Math.abs(sign * q.w - s) < 5e-4;
}

/** localStorage, or null where reading it throws (sandboxed frames, some privacy modes). */
function storage(): Storage | null {
  try {
    return typeof localStorage === 'undefined' ? null : localStorage;
  } catch {
    return null;
  }
}

/** True if the student hid the guide before. */
export function guideHidden(store: Storage | null = storage()): boolean {
  try {
    return store?.getItem(GUIDE_STORAGE_KEY) === GUIDE_HIDDEN;
  } catch {
    return false;
  }
}

export interface GuideOptions {
  /** False: the guide stays hidden (inside a slide). */
  readonly show: boolean;
  /** Moves the keyboard focus to the axis + angle field's angle box. */
  focusAxisAngle(): void;
  /** Opens (where folded) and scrolls to the engines' lines, and focuses their heading. */
  showEngines(): void;
}

export interface Guide {
  /** The guide's element (empty and hidden once the student hid it). */
  readonly element: HTMLElement;
  /** Follows the rotation: ticks steps 1 and 2 when it is 90° about Y. */
  update(q: QuaternionLike): void;
}

let nextId = 0;

export function createGuide(options: GuideOptions): Guide {
  const id = `pg-guide-${++nextId}`;
  const hideButton = h('button', { type: 'button', class: 'demo-button pg-guide-hide' }, 'Hide this guide');
  const toField = h('button', { type: 'button', class: 'demo-button' }, 'Go to axis + angle');
  const toEngines = h('button', { type: 'button', class: 'demo-button' }, 'Show the engines');
  const steps = [
    h('li', {}, h('span', {}, 'Type ', h('strong', {}, '90° about Y'), ' in axis + angle: axis 0, 1, 0 and angle 90.'), ' ', toField),
    h('li', {}, h('span', {}, 'Watch the quaternion become ', h('strong', {}, '(0, 0.7071, 0, 0.7071)'), ': x, y, z, w, real part last.')),
    h('li', {}, h('span', {}, 'Compare the engines’ lines: each builds this one turn in its own axes and order.'), ' ', toEngines),
  ];
  const done = h('p', { class: 'pg-guide-done', role: 'status' });
  const element = h(
    'aside',
    { class: 'pg-guide', 'aria-labelledby': `${id}-title` },
    h('p', { class: 'pg-guide-title', id: `${id}-title` }, 'A first example, step by step'),
    h('ol', { class: 'pg-guide-steps' }, ...steps),
    done,
    hideButton,
  );
  let current = 0;
  const mark = (): void => {
    steps.forEach((li, i) => {
      li.classList.toggle('is-done', i < current);
      if (i === current) li.setAttribute('aria-current', 'step');
      else li.removeAttribute('aria-current');
    });
    done.textContent = current >= 3 ? 'Done: one rotation, the same turn in every notation and engine.' : current >= 2 ? 'Steps 1 and 2 done: q = 0.7071 j + 0.7071.' : '';
  };
  const hide = (): void => {
    try {
      storage()?.setItem(GUIDE_STORAGE_KEY, GUIDE_HIDDEN);
    } catch {
      // Storage full or forbidden: the guide hides for this visit only.
    }
    element.hidden = true;
    element.replaceChildren();
  };
  hideButton.addEventListener('click', hide);
  toField.addEventListener('click', () => options.focusAxisAngle());
  toEngines.addEventListener('click', () => {
    options.showEngines();
    if (current >= 2) {
      current = 3;
      mark();
    }
  });
  if (!options.show || guideHidden()) {
    element.hidden = true;
    element.replaceChildren();
  }
  mark();
  return {
    element,
    update(q) {
      if (element.hidden) return;
      if (current < 2 && isQuarterTurnAboutY(q)) {
        current = 2;
        mark();
      }
    },
  };
}

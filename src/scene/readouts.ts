/**
 * Monospace readouts of the numbers a demo shows, always labelled (DESIGN.md: anything that shows
 * four bare numbers must label them, because w-first order also exists).
 */
import type { QuaternionLike, Vec3Like } from '../math';
import { h } from '../ui/dom';
import { formatNumber } from './controls';

/** A titled block of labelled values. */
export interface Readout {
  readonly element: HTMLElement;
  /** Updates the values (same order as the labels given at creation). */
  set(values: readonly (number | string)[]): void;
}

/**
 * A readout with a title and labelled components, e.g. `readout('q', ['x', 'y', 'z', 'w'])`.
 * `classes` gives each component a class (e.g. 'axis-x' colours the label red).
 */
export function readout(title: string, labels: readonly string[], options: { digits?: number; classes?: readonly string[] } = {}): Readout {
  const values = labels.map(() => h('span', { class: 'demo-readout-value' }, '–'));
  const element = h(
    'div',
    { class: 'demo-readout' },
    h('span', { class: 'demo-readout-title' }, title),
    ' ',
    h(
      'span',
      { class: 'demo-readout-items' },
      // Spaces between the items too, so the text (for screen readers, copy and paste) reads "x 0.1 y 0.2".
      ...labels.flatMap((label, i) => [
        i > 0 ? ' ' : '',
        h('span', { class: `demo-readout-item ${options.classes?.[i] ?? ''}`.trim() }, h('span', { class: 'demo-readout-label' }, label), ' ', values[i]!),
      ]),
    ),
  );
  const digits = options.digits ?? 4;
  return {
    element,
    set(next) {
      next.forEach((v, i) => {
        const text = typeof v === 'number' ? formatNumber(v, digits) : v;
        const el = values[i];
        if (el && el.textContent !== text) el.textContent = text;
      });
    },
  };
}

/** A quaternion readout labelled x y z w (imaginary part first, real part w last). */
export function quaternionReadout(title: string): Readout & { setQuaternion(q: QuaternionLike): void } {
  const r = readout(title, ['x', 'y', 'z', 'w'], { classes: ['axis-x', 'axis-y', 'axis-z', 'axis-w'] });
  return { ...r, setQuaternion: (q) => r.set([q.x, q.y, q.z, q.w]) };
}

/** A vector readout labelled x y z (red, green, blue). */
export function vectorReadout(title: string): Readout & { setVector(v: Vec3Like): void } {
  const r = readout(title, ['x', 'y', 'z'], { classes: ['axis-x', 'axis-y', 'axis-z'] });
  return { ...r, setVector: (v) => r.set([v.x, v.y, v.z]) };
}

/** A one-line text readout (a formula or a sentence), e.g. "q·p = …". */
export function lineReadout(title: string): { element: HTMLElement; set(text: string): void } {
  const value = h('span', { class: 'demo-readout-value' });
  return {
    element: h('div', { class: 'demo-readout demo-readout--line' }, h('span', { class: 'demo-readout-title' }, title), ' ', value),
    set(text) {
      if (value.textContent !== text) value.textContent = text;
    },
  };
}

/**
 * The "Numbers" disclosure for a demo with many readouts: a `<details>` (open at first, so nothing is
 * hidden until the student folds it) around them, so the picture and the controls can come first.
 */
export function numbersDisclosure(...children: (Node | null | undefined | false)[]): HTMLDetailsElement {
  return h('details', { class: 'demo-numbers', open: true }, h('summary', {}, 'Numbers'), ...children);
}

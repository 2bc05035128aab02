/**
 * The quaternion calculator of slide 52: the student types two quaternions in the slides' notation
 * (`x i + y j + z k + w`, `(√2/2)(j + 1)`, `j*i`: read by src/notation, as exercise answers are)
 * and sees p·q and q·p, computed with src/math's Hamilton product.
 * Loaded lazily by `<quaternion-calculator>` (widgets.ts), so text slides never download src/math.
 */
import { Quaternion } from '../math';
import { h } from '../ui/dom';
import { read, type Q, type ReadResult } from '../notation';

/** The product p·q with the slides' notation and labelled components. */
export function describeProduct(p: Q, q: Q): { pq: Quaternion; qp: Quaternion; commute: boolean } {
  const a = Quaternion.from(p);
  const b = Quaternion.from(q);
  const pq = a.mul(b);
  const qp = b.mul(a);
  return { pq, qp, commute: pq.equals(qp, 1e-12) };
}

/** Reads one field: anything an exercise answer may be (`2i − j + 0.5k + 1`, `(√2/2)(j + 1)`, `j*i`). */
export function readQuaternion(text: string): ReadResult {
  return read(text);
}

let uid = 0;

/** Builds the calculator form inside `host` (replacing its children). */
export function buildCalculator(host: HTMLElement): void {
  const id = `qcalc-${++uid}`;
  const field = (name: 'p' | 'q', value: string) => {
    const input = h('input', {
      type: 'text',
      id: `${id}-${name}`,
      value,
      spellcheck: 'false',
      autocomplete: 'off',
      autocapitalize: 'off',
      inputmode: 'text',
      'aria-describedby': `${id}-${name}-msg`,
    });
    const message = h('p', { class: 'qcalc-msg', id: `${id}-${name}-msg` });
    const wrap = h('div', { class: 'qcalc-field' }, h('label', { for: input.id }, h('var', {}, name), ' ='), input, message);
    return { input, message, wrap };
  };
  const p = field('p', '0.7071 j + 0.7071');
  const q = field('q', 'i');
  const out = h('output', { class: 'qcalc-out', for: `${p.input.id} ${q.input.id}`, 'aria-live': 'polite' });
  const swap = h('button', { type: 'button' }, 'Swap p and q');
  const form = h(
    'form',
    { class: 'qcalc', 'aria-label': 'Quaternion product calculator' },
    h('p', { class: 'qcalc-help' }, 'Type two quaternions as x i + y j + z k + w (for example 2i − j + 0.5k + 1, or just k).'),
    h('div', { class: 'qcalc-fields' }, p.wrap, q.wrap),
    h('div', { class: 'qcalc-actions' }, swap),
    out,
  );

  const components = (r: Quaternion) =>
    h(
      'dl',
      { class: 'qcalc-components' },
      ...(['x', 'y', 'z', 'w'] as const).flatMap((k) => [h('dt', {}, `${k}${k === 'w' ? ' (real)' : ` (${k === 'x' ? 'i' : k === 'y' ? 'j' : 'k'})`}`), h('dd', {}, fmtNumber(r[k]))]),
    );

  const update = () => {
    const a = readQuaternion(p.input.value);
    const b = readQuaternion(q.input.value);
    for (const [f, r] of [[p, a], [q, b]] as const) {
      f.message.textContent = r.ok ? '' : `Cannot read this: ${r.error.message}.`;
      f.input.setAttribute('aria-invalid', String(!r.ok));
    }
    if (!a.ok || !b.ok) {
      out.replaceChildren(h('p', {}, 'Fix the marked field to see the product.'));
      return;
    }
    const { pq, qp, commute } = describeProduct(a.value, b.value);
    out.replaceChildren(
      h('p', { class: 'qcalc-result' }, h('var', {}, 'p'), '·', h('var', {}, 'q'), ' = ', h('strong', { 'data-testid': 'pq' }, algebraic(pq))),
      components(pq),
      h('p', { class: 'qcalc-result' }, h('var', {}, 'q'), '·', h('var', {}, 'p'), ' = ', h('strong', { 'data-testid': 'qp' }, algebraic(qp))),
      h('p', { class: 'qcalc-note' }, commute ? 'Here p·q = q·p: these two happen to commute (their vector parts are parallel, or one is real).' : 'p·q ≠ q·p: the product is not commutative (slide 48).'),
      h('p', { class: 'qcalc-note' }, `‖p·q‖ = ${fmtNumber(pq.norm())} = ‖p‖·‖q‖ = ${fmtNumber(Quaternion.from(a.value).norm())} · ${fmtNumber(Quaternion.from(b.value).norm())}`),
    );
  };
  p.input.addEventListener('input', update);
  q.input.addEventListener('input', update);
  form.addEventListener('submit', (event) => event.preventDefault());
  swap.addEventListener('click', () => {
    [p.input.value, q.input.value] = [q.input.value, p.input.value];
    update();
  });
  host.replaceChildren(form);
  update();
}

/** The slides' notation with a real minus sign (the library's toString uses ASCII for copy-paste). */
function algebraic(q: Quaternion): string {
  return q.toString().replace(/-/g, '\u2212');
}

function fmtNumber(v: number): string {
  const r = Math.round(v * 1e4) / 1e4;
  return (Object.is(r, -0) ? 0 : r).toString().replace('-', '\u2212');
}

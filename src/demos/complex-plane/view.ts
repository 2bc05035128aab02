/**
 * The complex plane (slides 41–43): a draggable point z, a multiplier c (angle and magnitude, or
 * drag it) and the product z·c, with the rule of slide 43 shown in numbers: the angles add, the
 * magnitudes multiply; with |c| = 1 the product is a pure rotation; the conjugate mirrors across the
 * real axis; "Multiply again" and "Walk the circle" multiply by c over and over. It ends with the
 * slide's question. Drawn in SVG (2D needs no WebGL context); the numbers come from `src/math`.
 *
 * State keys: `z` = re,im; `angle` (of c, degrees); `mag` (|c|); `conj` = 1 to show z̄.
 */
import { Complex, radToDeg } from '../../math';
import { h } from '../../ui/dom';
import {
  clampZ,
  MAG_MAX,
  MAG_MIN,
  multiplier,
  complexPlaneState,
  plural,
  powerText,
  productFacts,
  stepsForFullTurn,
  wrapDeg,
  Z_LIMIT,
  type ComplexPlaneState,
} from './state';
import { button, checkbox, formatNumber, slider } from '../../scene/controls';
import { formatComplex } from '../../notation/print';
import { lineReadout } from '../../scene/readouts';
import { animationFrames, prefersReducedMotion } from '../../scene/timeline';
import { defineDemo } from '../contract';
import { meta } from './meta';
import './style.css';

const SVG_NS = 'http://www.w3.org/2000/svg';
/** Half the width of the plane shown, in plane units. */
const VIEW = 2.5;
/** The grid and axes reach this far, so a picture wider or taller than the square (or zoomed out) stays gridded. */
const GRID = 8;
/** Beyond this |z| the repeat walk stops: the point would leave the picture. */
const WALK_LIMIT = 3.4;

type SvgAttrs = Record<string, string | number>;
function svg<K extends keyof SVGElementTagNameMap>(tag: K, attrs: SvgAttrs = {}, ...children: (SVGElement | string)[]): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  for (const child of children) el.append(child);
  return el;
}
function set(el: SVGElement, attrs: SvgAttrs): void {
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
}

/** a + bi with fixed decimals and a true minus sign, e.g. "0.707 − 0.707i". */
const complexText = (z: Complex, digits = 3): string => formatComplex(z, { digits, fixed: true });

/** SVG path of an arc of radius r from angle 0 to `angleDeg` (plane coordinates, y up). */
function arcPath(r: number, angleDeg: number): string {
  if (Math.abs(angleDeg) < 0.05) return '';
  const a = (angleDeg * Math.PI) / 180;
  const x = r * Math.cos(a);
  const y = r * Math.sin(a);
  const large = Math.abs(angleDeg) > 180 ? 1 : 0;
  const sweep = angleDeg > 0 ? 1 : 0;
  return `M ${r} 0 A ${r} ${r} 0 ${large} ${sweep} ${x} ${y}`;
}

/** One multiplication z ← z·c in progress, drawn partway along the arc. */
interface Move {
  readonly from: Complex;
  t: number;
  readonly durationMs: number;
  /** Multiplications left, this one included. */
  readonly remaining: number;
}

export const { mount } = defineDemo({
  meta, state: complexPlaneState,
  layout: { classes: ['demo-complex'] },
  build(ctx) {
  const initial = ctx.state;
  const layout = ctx.layout;
  let state: ComplexPlaneState = initial;
  let trail: Complex[] = [];
  let move: Move | null = null;
  let stopRepeat: (() => void) | null = null;
  const listen = (target: EventTarget, type: string, handler: (e: Event) => void): void => {
    target.addEventListener(type, handler);
    ctx.onDispose(() => target.removeEventListener(type, handler));
  };
  const figureView = layout.views[0]!;

  // --- The plane. Geometry lives in a group flipped so y points up; text is placed unflipped.
  const plane = svg('g', { transform: 'scale(1,-1)' });
  const grid = svg('g', { class: 'cp-grid' });
  for (let v = -GRID; v <= GRID + 1e-9; v += 0.5) {
    const major = Math.abs(v) < 1e-9;
    if (major) continue;
    grid.append(svg('line', { x1: v, y1: -GRID, x2: v, y2: GRID }), svg('line', { x1: -GRID, y1: v, x2: GRID, y2: v }));
  }
  const axes = svg('g', { class: 'cp-axes' }, svg('line', { x1: -GRID, y1: 0, x2: GRID, y2: 0 }), svg('line', { x1: 0, y1: -GRID, x2: 0, y2: GRID }));
  const unitCircle = svg('circle', { class: 'cp-unit', cx: 0, cy: 0, r: 1 });
  const trailLine = svg('polyline', { class: 'cp-trail', points: '' });
  const trailDots = svg('g', { class: 'cp-trail-dots' });
  const arcZ = svg('path', { class: 'cp-arc cp-z' });
  const arcC = svg('path', { class: 'cp-arc cp-c' });
  const arcP = svg('path', { class: 'cp-arc cp-p' });
  const vecZ = svg('line', { class: 'cp-vec cp-z', x1: 0, y1: 0 });
  const vecC = svg('line', { class: 'cp-vec cp-c', x1: 0, y1: 0 });
  const vecP = svg('line', { class: 'cp-vec cp-p', x1: 0, y1: 0 });
  const vecConj = svg('line', { class: 'cp-vec cp-conj', x1: 0, y1: 0 });
  const mirror = svg('line', { class: 'cp-mirror' });
  const dotConj = svg('circle', { class: 'cp-dot cp-conj', r: 0.07 });
  const dotP = svg('circle', { class: 'cp-dot cp-p', r: 0.09 });
  const handle = (cls: string, label: string): { g: SVGGElement; dot: SVGCircleElement } => {
    const dot = svg('circle', { class: `cp-dot ${cls}`, r: 0.1 });
    const g = svg('g', { class: `cp-handle ${cls}`, tabindex: 0, role: 'button', 'aria-roledescription': 'draggable point', 'aria-label': label }, svg('circle', { class: 'cp-hit', r: 0.28 }), dot);
    return { g, dot };
  };
  const zHandle = handle('cp-z', 'Point z: drag it, or use the arrow keys (Shift: bigger steps)');
  const cHandle = handle('cp-c', 'Multiplier c: drag it, or use the arrow keys (left/right: angle, up/down: magnitude)');
  plane.append(grid, axes, unitCircle, trailLine, trailDots, arcZ, arcC, arcP, mirror, vecConj, dotConj, vecZ, vecC, vecP, dotP, cHandle.g, zHandle.g);

  const text = (cls: string, content: string): SVGTextElement => svg('text', { class: `cp-label ${cls}` }, content);
  const [labelZ, labelC, labelP, labelConj] = ([['cp-z', 'z'], ['cp-c', 'c'], ['cp-p', 'z·c'], ['cp-conj', 'z̄']] as const).map(([cls, content]) => text(cls, content));
  const reLabel = svg('text', { class: 'cp-axis-label', x: VIEW - 0.1, y: -0.12, 'text-anchor': 'end' }, 'Re');
  const imLabel = svg('text', { class: 'cp-axis-label', x: 0.12, y: -VIEW + 0.3 }, 'Im');
  const fixedLabels = svg(
    'g',
    { class: 'cp-fixed', 'aria-hidden': 'true' },
    reLabel,
    imLabel,
    svg('text', { class: 'cp-tick', x: 1.04, y: 0.24 }, '1'),
    svg('text', { class: 'cp-tick', x: 0.08, y: -1.06 }, 'i'),
    svg('text', { class: 'cp-tick', x: -1.2, y: 0.24 }, '−1'),
  );
  const labels = svg('g', { 'aria-hidden': 'true' }, labelZ, labelC, labelP, labelConj);
  const picture = svg(
    'svg',
    { class: 'cp-svg', viewBox: `${-VIEW} ${-VIEW} ${2 * VIEW} ${2 * VIEW}`, preserveAspectRatio: 'xMidYMid meet', role: 'group', 'aria-label': 'The complex plane with z, c and z·c' },
    plane,
    fixedLabels,
    labels,
  );
  figureView.append(picture);

  // The viewBox fits the figure's shape (the shorter side spans the content, the longer one shows more
  // plane instead of blank bands) and the content: z, c, z·c and the trail, in steps of 0.5 so that
  // dragging does not make the picture breathe. Text keeps its screen size (--cp-scale).
  let extent = VIEW;
  // The figure's size, read in the resize callback only (the page is laid out then): read in fitView,
  // which runs after each render's writes, it laid the page out again on every drag step.
  let figureWidth = 0, figureHeight = 0;
  function fitView(): void {
    const points = [state.z, productFacts(state).product, productFacts(state).c, ...trail];
    const far = Math.max(...points.map((p) => Math.max(Math.abs(p.re), Math.abs(p.im))));
    extent = Math.max(VIEW, Math.ceil((far + 0.45) * 2) / 2);
    const aspect = figureWidth > 0 && figureHeight > 0 ? figureWidth / figureHeight : 1;
    const hw = aspect >= 1 ? extent * aspect : extent, hh = aspect >= 1 ? extent : extent / aspect;
    picture.setAttribute('viewBox', `${-hw} ${-hh} ${2 * hw} ${2 * hh}`);
    picture.style.setProperty('--cp-scale', String(extent / VIEW));
    set(reLabel, { x: hw - 0.1 * (extent / VIEW), y: -0.12 });
    set(imLabel, { x: 0.12, y: -hh + 0.3 * (extent / VIEW) });
  }
  ctx.onResize(() => {
    figureWidth = figureView.clientWidth;
    figureHeight = figureView.clientHeight;
    fitView();
  }, figureView);

  // --- Controls.
  const update = (): void => render();
  const setState = (patch: Partial<ComplexPlaneState>, keepTrail = false): void => {
    state = { ...state, ...patch };
    if (!keepTrail) trail = [];
    syncControls();
    update();
  };
  const angleSlider = slider({ label: 'Angle of c', min: -180, max: 180, step: 1, value: state.angleDeg, onInput: (v) => (stop(), setState({ angleDeg: v })) });
  const magSlider = slider({
    label: 'Magnitude |c|',
    min: MAG_MIN,
    max: MAG_MAX,
    step: 0.05,
    value: state.magnitude,
    unit: '',
    digits: 2,
    onInput: (v) => (stop(), setState({ magnitude: v })),
  });
  const reSlider = slider({ label: 'z: real part', min: -Z_LIMIT, max: Z_LIMIT, step: 0.05, value: state.z.re, unit: '', digits: 2, onInput: (v) => (stop(), setState({ z: new Complex(v, state.z.im) })) });
  const imSlider = slider({ label: 'z: imaginary part', min: -Z_LIMIT, max: Z_LIMIT, step: 0.05, value: state.z.im, unit: '', digits: 2, onInput: (v) => (stop(), setState({ z: new Complex(state.z.re, v) })) });
  const conjToggle = checkbox('Show the conjugate z̄ (mirror across the real axis)', state.conjugate, (on) => setState({ conjugate: on }, true));
  const unitButton = button('Make |c| = 1', () => (stop(), setState({ magnitude: 1 })));
  const repeatButton = button('Multiply again: z ← z·c', () => {
    stop();
    stepOnce();
  });
  const walkButton = button('Walk the circle', () => {});
  const resetButton = button('Reset', () => {
    stop();
    trail = [];
    setState(initial);
  });
  function syncControls(): void {
    angleSlider.set(state.angleDeg);
    magSlider.set(state.magnitude);
    reSlider.set(Math.max(-Z_LIMIT, Math.min(Z_LIMIT, state.z.re)));
    imSlider.set(Math.max(-Z_LIMIT, Math.min(Z_LIMIT, state.z.im)));
    conjToggle.input.checked = state.conjugate;
  }

  layout.controls.append(
    h('fieldset', { class: 'demo-fieldset' }, h('legend', {}, 'Multiplier c'), angleSlider.element, magSlider.element, h('div', { class: 'demo-buttons' }, unitButton)),
    h('fieldset', { class: 'demo-fieldset' }, h('legend', {}, 'Point z (or drag it)'), reSlider.element, imSlider.element),
    conjToggle.element,
    h('div', { class: 'demo-buttons' }, repeatButton, walkButton, resetButton),
  );

  // A table: each number in a + bi form, its magnitude and its angle, so the two rules read down the columns.
  const row = (name: string, cls: string) => {
    const cells = [h('td', {}), h('td', {}), h('td', {})];
    return { tr: h('tr', { class: cls }, h('th', { scope: 'row' }, name), ...cells), cells };
  };
  const [zRow, cRow, pRow, conjRow] = ([['z', 'cp-row-z'], ['c', 'cp-row-c'], ['z·c', 'cp-row-p'], ['z̄', 'cp-row-conj']] as const).map(([name, cls]) => row(name, cls));
  const table = h(
    'table',
    { class: 'cp-table' },
    h('thead', {}, h('tr', {}, h('td', {}), h('th', { scope: 'col' }, 'a + bi'), h('th', { scope: 'col' }, 'magnitude'), h('th', { scope: 'col' }, 'angle'))),
    h('tbody', {}, zRow.tr, cRow.tr, pRow.tr, conjRow.tr),
  );
  const fill = (r: { cells: HTMLElement[] }, values: string[]): void =>
    r.cells.forEach((cell, i) => {
      if (cell.textContent !== values[i]) cell.textContent = values[i]!;
    });
  const anglesRule = lineReadout('Angles add:');
  const magsRule = lineReadout('Magnitudes multiply:');
  const status = h('p', { class: 'demo-status', role: 'status' });
  const walkNote = h('p', { class: 'demo-note' });
  const question = h('p', { class: 'cp-question' }, 'Wouldn’t it be cool to have the same for 3D rotations?');
  layout.readouts.append(table, anglesRule.element, magsRule.element);
  layout.panel.prepend(status);
  layout.panel.append(walkNote);
  // On slide 43 the slide itself ends with this question; the demo's own page asks it.
  if (!ctx.embedded) layout.panel.append(question);

  // --- Dragging and keys.
  const toPlane = (event: PointerEvent): Complex | null => {
    const matrix = picture.getScreenCTM();
    if (!matrix) return null;
    const point = new DOMPoint(event.clientX, event.clientY).matrixTransform(matrix.inverse());
    return new Complex(point.x, -point.y);
  };
  const draggable = (g: SVGGElement, onMove: (p: Complex) => void): void => {
    let pointer: number | null = null;
    listen(g, 'pointerdown', (e) => {
      const event = e as PointerEvent;
      pointer = event.pointerId;
      g.setPointerCapture?.(event.pointerId);
      g.focus({ preventScroll: true });
      stop();
      event.preventDefault();
    });
    listen(g, 'pointermove', (e) => {
      const event = e as PointerEvent;
      if (pointer !== event.pointerId) return;
      const p = toPlane(event);
      if (p) onMove(p);
    });
    const end = (e: Event): void => {
      if ((e as PointerEvent).pointerId === pointer) pointer = null;
    };
    listen(g, 'pointerup', end);
    listen(g, 'pointercancel', end);
  };
  const snap = (v: number, step: number): number => Math.round(v / step) * step;
  draggable(zHandle.g, (p) => setState({ z: clampZ(new Complex(snap(p.re, 0.05), snap(p.im, 0.05))) }));
  draggable(cHandle.g, (p) => {
    const magnitude = Math.min(MAG_MAX, Math.max(MAG_MIN, snap(p.abs(), 0.05)));
    setState({ angleDeg: Math.round((Math.atan2(p.im, p.re) * 180) / Math.PI), magnitude });
  });
  listen(zHandle.g, 'keydown', (e) => {
    const event = e as KeyboardEvent;
    const step = event.shiftKey ? 0.25 : 0.05;
    const moves: Record<string, [number, number]> = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] };
    const move = moves[event.key];
    if (!move) return;
    event.preventDefault();
    stop();
    setState({ z: clampZ(new Complex(snap(state.z.re + move[0], 0.05), snap(state.z.im + move[1], 0.05))) });
  });
  listen(cHandle.g, 'keydown', (e) => {
    const event = e as KeyboardEvent;
    const big = event.shiftKey;
    let { angleDeg, magnitude } = state;
    if (event.key === 'ArrowLeft') angleDeg += big ? 15 : 1;
    else if (event.key === 'ArrowRight') angleDeg -= big ? 15 : 1;
    else if (event.key === 'ArrowUp') magnitude += 0.05;
    else if (event.key === 'ArrowDown') magnitude -= 0.05;
    else return;
    event.preventDefault();
    stop();
    setState({ angleDeg: Math.round(wrapDeg(angleDeg)), magnitude: Math.min(MAG_MAX, Math.max(MAG_MIN, Math.round(magnitude * 20) / 20)) });
  });

  // --- Repeat and walk: z ← z·c, animated along the arc unless reduced motion is asked for.
  /** Starts one multiplication; false (with a note) when the product would leave the picture. */
  function beginStep(remaining: number, durationMs: number): boolean {
    const to = state.z.mul(multiplier(state));
    if (to.abs() > WALK_LIMIT) {
      walkNote.textContent = `z·c would leave the picture (|z·c| = ${formatNumber(to.abs(), 2)}). Press Reset, or make |c| = 1.`;
      return false;
    }
    if (trail.length === 0) trail = [state.z];
    move = { from: state.z, t: 0, durationMs, remaining };
    return true;
  }
  /** Advances the multiplication in progress; at its end starts the next one. False when all are done. */
  function advance(dtMs: number, reduced: boolean): boolean {
    if (!move) return false;
    move.t = reduced ? 1 : Math.min(1, move.t + dtMs / move.durationMs);
    const c = multiplier(state);
    if (move.t < 1) {
      // Partway: z·c^t, the point turning by t·θ and scaling by |c|^t (it follows the curve, not a chord).
      render(move.from.mul(Complex.fromPolar(Math.pow(state.magnitude, move.t), (move.t * state.angleDeg * Math.PI) / 180)));
      return true;
    }
    const { remaining, durationMs } = move;
    const to = move.from.mul(c);
    move = null;
    trail = [...trail, to];
    state = { ...state, z: to };
    syncControls();
    render();
    return remaining > 1 && beginStep(remaining - 1, durationMs);
  }
  const walk = ctx.timeline({
    button: walkButton,
    labels: { play: 'Walk the circle', pause: 'Pause the walk' },
    onStart() {
      stopRepeat?.();
      stopRepeat = null;
      trail = [state.z];
      beginStep(stepsForFullTurn(multiplier(state)), 320);
    },
    step: advance,
    onStop() {
      if (move) render();
      move = null;
    },
  });
  function stop(): void {
    walk.stop();
    stopRepeat?.();
    stopRepeat = null;
    if (move) render();
    move = null;
  }
  function stepOnce(): void {
    if (beginStep(1, 450)) stopRepeat = animationFrames((dt) => advance(dt, prefersReducedMotion()));
  }
  ctx.onDispose(stop);

  // --- Drawing and numbers.
  function render(zShown: Complex = state.z): void {
    const shownState = { ...state, z: zShown };
    const f = productFacts(shownState);
    // Labels sit just outside their point, along the ray from the origin, so z and c rarely collide.
    const place = (el: SVGElement, p: Complex, out = 0.24): void => {
      const r = p.abs();
      const [ux, uy] = r > 1e-9 ? [p.re / r, p.im / r] : [0.7, 0.7];
      set(el, { x: p.re + ux * out - 0.08, y: -(p.im + uy * out) + 0.09 });
    };
    set(vecZ, { x2: f.z.re, y2: f.z.im });
    set(vecC, { x2: f.c.re, y2: f.c.im });
    set(vecP, { x2: f.product.re, y2: f.product.im });
    set(zHandle.g, { transform: `translate(${f.z.re} ${f.z.im})` });
    set(cHandle.g, { transform: `translate(${f.c.re} ${f.c.im})` });
    set(dotP, { cx: f.product.re, cy: f.product.im });
    set(arcZ, { d: arcPath(0.35, f.argZDeg) });
    set(arcC, { d: arcPath(0.55, f.argCDeg) });
    set(arcP, { d: arcPath(0.75, f.argProductDeg) });
    place(labelZ, f.z);
    place(labelC, f.c);
    place(labelP, f.product);
    const conj = f.z.conjugate();
    for (const el of [vecConj, dotConj, mirror, labelConj]) el.style.display = state.conjugate ? '' : 'none';
    set(vecConj, { x2: conj.re, y2: conj.im });
    set(dotConj, { cx: conj.re, cy: conj.im });
    set(mirror, { x1: f.z.re, y1: f.z.im, x2: conj.re, y2: conj.im });
    place(labelConj, conj);
    trailLine.setAttribute('points', [...trail, ...(zShown === state.z ? [] : [zShown])].map((p) => `${p.re},${p.im}`).join(' '));
    trailDots.replaceChildren(...trail.map((p) => svg('circle', { cx: p.re, cy: p.im, r: 0.045 })));
    fitView();

    const deg = (v: number): string => `${formatNumber(v, 1)}°`;
    const num = (v: number): string => formatNumber(v, 3);
    fill(zRow, [complexText(f.z), num(f.z.abs()), deg(f.argZDeg)]);
    fill(cRow, [complexText(f.c), num(f.c.abs()), deg(f.argCDeg)]);
    fill(pRow, [complexText(f.product), num(f.product.abs()), deg(f.argProductDeg)]);
    fill(conjRow, [complexText(conj), num(conj.abs()), deg(radToDeg(conj.arg()))]);
    conjRow.tr.hidden = !state.conjugate;
    const wrapped = Math.abs(f.argZDeg + f.argCDeg - f.argSumDeg) > 1e-9 ? ` (= ${deg(f.argZDeg + f.argCDeg)} − 360°)` : '';
    anglesRule.set(`${deg(f.argZDeg)} + ${deg(f.argCDeg)} = ${deg(f.argSumDeg)}${wrapped}`);
    magsRule.set(`${num(f.z.abs())} × ${num(f.c.abs())} = ${num(f.magnitudeProduct)}`);
    status.classList.toggle('demo-status--alert', !f.pureRotation);
    status.textContent = f.pureRotation
      ? `|c| = 1: multiplying by c is a pure rotation by ${deg(f.argCDeg)}.`
      : `|c| = ${formatNumber(f.c.abs(), 2)}: multiplying by c rotates by ${deg(f.argCDeg)} and scales by ${formatNumber(f.c.abs(), 2)}.`;
    walkNote.textContent = trail.length > 1 ? `Walked ${plural(trail.length - 1, 'step')}: ${powerText('z·c', trail.length - 1)}.` : '';
    ctx.describe(
      `The complex plane: z = ${complexText(f.z, 2)} (blue) at ${deg(f.argZDeg)}, c = ${complexText(f.c, 2)} (purple) at ${deg(f.argCDeg)}, ` +
        `and their product z·c = ${complexText(f.product, 2)} (orange) at ${deg(f.argProductDeg)}, ${f.pureRotation ? 'on the same circle as z' : `${formatNumber(f.c.abs(), 2)} times as far out as z`}. ` +
        (state.conjugate ? `The conjugate z̄ = ${complexText(conj, 2)} (grey) is z mirrored across the real axis. ` : '') +
        (trail.length > 1 ? `A dotted trail shows ${plural(trail.length - 1, 'multiplication')} by c. ` : '') +
        'The dashed circle is the unit circle.',
    );
  }

  render();
  },
});

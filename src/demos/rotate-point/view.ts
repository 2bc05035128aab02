/**
 * Rotating a point with a quaternion (slides 53–54): a point p, a rotation q (axis and angle) and the
 * rotated point q·p·q̄, with the numbers of each step, including q·p alone, which is not a point (its
 * real part w is not 0). With "compose", a second rotation q₁ is applied first: q₀·q₁ means "first
 * q₁, then q₀", and the other order q₁·q₀ is drawn as a grey ghost to show that the order matters.
 *
 * State and rules: `rotate-point-state.ts`; math: `src/math`; three.js only draws.
 * State keys: `p` = x,y,z; `axis`, `axis1` = X|Y|Z or x,y,z; `angle`, `angle1` (degrees); `compose` = 1.
 */
import { BufferAttribute, BufferGeometry, GridHelper, Line, LineBasicMaterial, Mesh, MeshStandardMaterial, SphereGeometry, Vector3, type Sprite } from 'three';
import type { Vec3Like } from '../../math';
import { Vec3 } from '../../math';
import { h } from '../../ui/dom';
import {
  arcPoints,
  AXIS_PRESETS,
  compose,
  rotatePointState,
  POINT_LIMIT,
  presetIdOf,
  rotationOf,
  sandwich,
  type RotatePointState,
} from './state';
import { button, checkbox, formatNumber, select, slider, type Slider } from '../../scene/controls';
import { createAxes, createLabel, createLights, createVectorArrow } from '../../scene/model';
import { lineReadout, quaternionReadout } from '../../scene/readouts';
import { createStage, placeCamera } from '../../scene/stage';
import { defineDemo } from '../contract';
import { meta } from './meta';

const COLORS = {
  p: 0x334155,
  result: 0xea580c,
  q0: 0xd97706,
  q1: 0x7c3aed,
  ghost: 0x9ca3af,
} as const;
const CSS = { p: '#334155', result: '#c2410c', q0: '#b45309', q1: '#6d28d9', ghost: '#6b7280' } as const;
const ARC_SEGMENTS = 48;
const AXIS_LENGTH = 1.85;

/** A polyline whose points are replaced in place (no new GPU buffers per frame). */
function createArc(color: number): { line: Line; set(points: readonly Vec3Like[]): void } {
  const positions = new Float32Array((ARC_SEGMENTS * 2 + 1) * 3);
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(positions, 3));
  const line = new Line(geometry, new LineBasicMaterial({ color }));
  return {
    line,
    set(points) {
      points.forEach((p, i) => positions.set([p.x, p.y, p.z], i * 3));
      geometry.setDrawRange(0, points.length);
      geometry.attributes.position!.needsUpdate = true;
      geometry.computeBoundingSphere();
    },
  };
}

/** A sphere marking a point, with a text label beside it. */
function createMarker(color: number, cssColor: string, text: string, radius = 0.07): { mesh: Mesh; label: Sprite; drop: Line; set(p: Vec3Like): void } {
  const mesh = new Mesh(new SphereGeometry(radius, 20, 14), new MeshStandardMaterial({ color, roughness: 0.4 }));
  const label = createLabel(text, cssColor, 0.26);
  // A drop line to the floor (y = 0) shows where the point is in depth.
  const dropPositions = new Float32Array(6);
  const dropGeometry = new BufferGeometry();
  dropGeometry.setAttribute('position', new BufferAttribute(dropPositions, 3));
  const drop = new Line(dropGeometry, new LineBasicMaterial({ color, transparent: true, opacity: 0.6 }));
  return {
    mesh,
    label,
    drop,
    set(p) {
      mesh.position.set(p.x, p.y, p.z);
      label.position.set(p.x, p.y + 0.25, p.z);
      dropPositions.set([p.x, p.y, p.z, p.x, 0, p.z]);
      dropGeometry.attributes.position!.needsUpdate = true;
      dropGeometry.computeBoundingSphere();
    },
  };
}

function markerParts(m: { mesh: Mesh; label: Sprite; drop: Line }): (Mesh | Sprite | Line)[] {
  return [m.mesh, m.label, m.drop];
}

function vecText(v: Vec3Like, digits = 2): string {
  return `(${formatNumber(v.x, digits)}, ${formatNumber(v.y, digits)}, ${formatNumber(v.z, digits)})`;
}

export const { mount } = defineDemo({
  createStage,
  meta, state: rotatePointState,
  async build(ctx) {
    let state: RotatePointState = ctx.state;
    const layout = ctx.layout;
    const stage = ctx.createStage({ label: 'A point p, a rotation axis and the rotated point q·p·q̄ in 3D' });
    // The camera fits what is drawn (floor grid, axes, the axis of q, the points and their labels), not a
    // ball around the origin: the scene sits on a floor, so a ball would leave a band above it.
    const view = stage.addView(layout.views[0]!, { fitPoints: () => contentPoints() });
    // One rotation: seen from the front right. Composing two: from higher up, where p, the result, the
    // point after q₁ and the other order's ghost (and their labels) stand apart, and "after q₁" clear of
    // the X arrow (which the axis of q₁ runs along by default). The student turns the view from there.
    const CAMERA = { single: [3.6, 2.2, 4.4], composed: [2.75, 4.6, 2.75] } as const;
    let cameraFor: 'single' | 'composed' | null = null;
    const placeView = (): void => {
      const wanted = state.compose ? 'composed' : 'single';
      if (wanted === cameraFor) return;
      cameraFor = wanted;
      placeCamera(view.camera, [...CAMERA[wanted]]);
    };
    // A floor grid and drop lines give the points a depth cue that a still picture otherwise lacks.
    const grid = new GridHelper(4, 8, 0xc0c6d0, 0xdde1e7);
    view.scene.add(...createLights(), createAxes(1.35), grid);

    const axis0Line = createVectorArrow(COLORS.q0, 0.014);
    const axis0Back = createVectorArrow(COLORS.q0, 0.014);
    const axis1Line = createVectorArrow(COLORS.q1, 0.014);
    const axis1Back = createVectorArrow(COLORS.q1, 0.014);
    const axis0Label = createLabel('axis of q', CSS.q0, 0.18);
    const axis0LabelComposed = createLabel('axis of q₀', CSS.q0, 0.18);
    const axis1Label = createLabel('axis of q₁', CSS.q1, 0.18);
    const pArrow = createVectorArrow(COLORS.p);
    const resultArrow = createVectorArrow(COLORS.result);
    const pMarker = createMarker(COLORS.p, CSS.p, 'p');
    const resultMarker = createMarker(COLORS.result, CSS.result, 'q·p·q̄', 0.09);
    const resultMarkerComposed = createMarker(COLORS.result, CSS.result, 'result', 0.09);
    const midMarker = createMarker(COLORS.q1, CSS.q1, 'after q₁', 0.055);
    const ghostMarker = createMarker(COLORS.ghost, CSS.ghost, 'other order', 0.065);
    const arcMain = createArc(COLORS.q0);
    const arcFirst = createArc(COLORS.q1);
    const arcGhost = createArc(COLORS.ghost);
    view.scene.add(
      axis0Line.group, axis0Back.group, axis1Line.group, axis1Back.group, axis0Label, axis0LabelComposed, axis1Label,
      pArrow.group, resultArrow.group, arcMain.line, arcFirst.line, arcGhost.line,
      ...[pMarker, resultMarker, resultMarkerComposed, midMarker, ghostMarker].flatMap((m) => [m.mesh, m.label, m.drop]),
    );

    function contentPoints(): { x: number; y: number; z: number }[] {
      const points: { x: number; y: number; z: number }[] = [];
      // The floor may run off the sides: it is a depth cue, not content.
      for (const x of [-1.3, 1.3]) for (const z of [-1.3, 1.3]) points.push({ x, y: 0, z });
      // The world axes' tips with their letters.
      points.push({ x: 1.7, y: 0, z: 0 }, { x: 0, y: 1.7, z: 0 }, { x: 0, y: 0, z: 1.7 });
      const lift = (v: { x: number; y: number; z: number }, up = 0.3) => ({ x: v.x, y: v.y + up, z: v.z });
      // Each axis label with its width across the screen (the camera's right, as aimed this frame), so a
      // long "axis of q₁" at an arrow's tip is not cut by the view's edge.
      const right = new Vector3(1, 0, 0).applyQuaternion(view.camera.quaternion);
      for (const label of [axis0Label, axis0LabelComposed, axis1Label]) {
        if (!label.visible) continue;
        const half = label.scale.x / 2 + 0.05;
        for (const side of [-half, half]) points.push(lift({ x: label.position.x + right.x * side, y: label.position.y + right.y * side, z: label.position.z + right.z * side }, 0));
        points.push(lift(label.position, 0.15), lift(label.position, -0.15));
      }
      points.push(state.axis0.scale(-AXIS_LENGTH * 0.6));
      if (axis1Back.group.visible) points.push(state.axis1.scale(-AXIS_LENGTH * 0.6));
      for (const m of [pMarker, resultMarker, resultMarkerComposed, midMarker, ghostMarker]) if (m.mesh.visible) points.push(lift(m.mesh.position));
      return points;
    }

    // The 3D views in one task, the panel in the next (contract.ts: ctx.step).
    await ctx.step();

    // --- Controls.
    const setState = (patch: Partial<RotatePointState>): void => {
      state = { ...state, ...patch };
      update();
    };
    const pSliders: Slider[] = (['x', 'y', 'z'] as const).map((c) =>
      slider({
        label: `p ${c}`,
        min: -POINT_LIMIT,
        max: POINT_LIMIT,
        step: 0.1,
        value: state.p[c],
        unit: '',
        digits: 1,
        className: `axis-${c}`,
        onInput: (value) => setState({ p: new Vec3(c === 'x' ? value : state.p.x, c === 'y' ? value : state.p.y, c === 'z' ? value : state.p.z) }),
      }),
    );
    const axisChoices = (axis: Vec3Like) => {
      const choices = AXIS_PRESETS.map((a) => ({ value: a.id, label: a.label }));
      if (presetIdOf(axis) === 'custom') choices.push({ value: 'custom', label: `${vecText(axis)} (from the link)` });
      return choices;
    };
    const customAxis0 = state.axis0;
    const customAxis1 = state.axis1;
    const pickAxis = (id: string, custom: Vec3): Vec3 => AXIS_PRESETS.find((a) => a.id === id)?.axis ?? custom;
    const axis0Select = select('Axis of q', axisChoices(state.axis0), presetIdOf(state.axis0), (id) => setState({ axis0: pickAxis(id, customAxis0) }));
    const angle0 = slider({ label: 'Angle of q', min: -180, max: 180, step: 1, value: state.angle0Deg, onInput: (v) => setState({ angle0Deg: v }) });
    const composeToggle = checkbox('Compose: apply a second rotation q₁ first', state.compose, (on) => setState({ compose: on }));
    const axis1Select = select('Axis of q₁', axisChoices(state.axis1), presetIdOf(state.axis1), (id) => setState({ axis1: pickAxis(id, customAxis1) }));
    const angle1 = slider({ label: 'Angle of q₁', min: -180, max: 180, step: 1, value: state.angle1Deg, onInput: (v) => setState({ angle1Deg: v }) });
    const swap = button('Swap q₀ and q₁', () => {
      setState({ axis0: state.axis1, angle0Deg: state.angle1Deg, axis1: state.axis0, angle1Deg: state.angle0Deg });
      syncControls();
    });
    const composeGroup = h('div', { class: 'demo-controls' }, axis1Select.element, angle1.element, h('div', { class: 'demo-buttons' }, swap));
    const syncControls = (): void => {
      pSliders.forEach((s, i) => s.set([state.p.x, state.p.y, state.p.z][i]!));
      axis0Select.input.value = presetIdOf(state.axis0) === 'custom' ? 'custom' : presetIdOf(state.axis0);
      axis1Select.input.value = presetIdOf(state.axis1) === 'custom' ? 'custom' : presetIdOf(state.axis1);
      angle0.set(state.angle0Deg);
      angle1.set(state.angle1Deg);
      composeToggle.input.checked = state.compose;
    };
    const reset = button('Reset', () => {
      state = rotatePointState.defaults();
      syncControls();
      update();
    });
    layout.controls.append(
      h('fieldset', { class: 'demo-fieldset' }, h('legend', {}, 'Point p'), ...pSliders.map((s) => s.element)),
      h('fieldset', { class: 'demo-fieldset' }, h('legend', {}, 'Rotation'), axis0Select.element, angle0.element, composeToggle.element, composeGroup),
      h('div', { class: 'demo-buttons' }, reset),
    );

    // --- Readouts.
    const pRead = quaternionReadout('p');
    const q0Read = quaternionReadout('q₀');
    const q1Read = quaternionReadout('q₁');
    const qRead = quaternionReadout('q');
    const qpRead = quaternionReadout('q·p');
    const qpNote = h('p', { class: 'demo-note demo-note--key' });
    const rotRead = quaternionReadout('q·p·q̄');
    const rotNote = h('p', { class: 'demo-note' });
    const q10Read = quaternionReadout('q₁·q₀');
    const otherRead = quaternionReadout('its result');
    const orderLine = lineReadout('Order:');
    const composeFactors = h('div', { class: 'demo-readouts' }, q0Read.element, q1Read.element);
    const composeReadouts = h('div', { class: 'demo-readouts' }, h('p', { class: 'demo-note' }, 'The other order:'), q10Read.element, otherRead.element, orderLine.element);
    layout.readouts.append(pRead.element, composeFactors, qRead.element, qpRead.element, qpNote, rotRead.element, rotNote, composeReadouts);
    // The numbers first on the demo's own page would push the controls down on a phone; keep controls first.
    layout.panel.prepend(layout.controls);

    function update(): void {
      placeView();
      const q0 = rotationOf(state.axis0, state.angle0Deg);
      const q1 = rotationOf(state.axis1, state.angle1Deg);
      const comp = compose(q0, q1, state.p);
      // The sandwich readouts are always for the whole rotation q: q₀ alone, or q = q₀·q₁ when composing.
      const q = state.compose ? comp.q01 : q0;
      const single = sandwich(q, state.p);
      const result = single.rotated.vector();

      // Picture.
      const axisLength = AXIS_LENGTH;
      axis0Line.set(Vec3.zero(), state.axis0.scale(axisLength));
      axis0Back.set(Vec3.zero(), state.axis0.scale(-axisLength * 0.6));
      axis0Label.position.set(state.axis0.x * (axisLength + 0.2), state.axis0.y * (axisLength + 0.2), state.axis0.z * (axisLength + 0.2));
      axis0LabelComposed.position.copy(axis0Label.position);
      axis0Label.visible = !state.compose;
      axis0LabelComposed.visible = state.compose;
      for (const part of [axis1Line.group, axis1Back.group, axis1Label, arcFirst.line, arcGhost.line, ...markerParts(midMarker), ...markerParts(ghostMarker), ...markerParts(resultMarkerComposed)]) {
        part.visible = state.compose;
      }
      for (const part of markerParts(resultMarker)) part.visible = !state.compose;
      if (state.compose) {
        axis1Line.set(Vec3.zero(), state.axis1.scale(axisLength));
        axis1Back.set(Vec3.zero(), state.axis1.scale(-axisLength * 0.6));
        axis1Label.position.set(state.axis1.x * (axisLength + 0.2), state.axis1.y * (axisLength + 0.2), state.axis1.z * (axisLength + 0.2));
        arcFirst.set(arcPoints(state.axis1, state.angle1Deg, state.p, ARC_SEGMENTS));
        arcMain.set(arcPoints(state.axis0, state.angle0Deg, comp.afterFirst, ARC_SEGMENTS));
        const ghostPath = [...arcPoints(state.axis0, state.angle0Deg, state.p, ARC_SEGMENTS), ...arcPoints(state.axis1, state.angle1Deg, comp.otherAfterFirst, ARC_SEGMENTS).slice(1)];
        arcGhost.set(ghostPath);
        midMarker.set(comp.afterFirst);
        ghostMarker.set(comp.otherResult);
        for (const part of markerParts(ghostMarker)) part.visible = comp.orderGap > 1e-6;
      } else {
        arcMain.set(arcPoints(state.axis0, state.angle0Deg, state.p, ARC_SEGMENTS));
      }
      pArrow.set(Vec3.zero(), state.p);
      resultArrow.set(Vec3.zero(), result);
      pMarker.set(state.p);
      resultMarker.set(result);
      resultMarkerComposed.set(result);
      stage.requestRender();

      // Numbers.
      qRead.element.querySelector('.demo-readout-title')!.textContent = state.compose ? 'q = q₀·q₁' : 'q';
      pRead.setQuaternion(single.p);
      qRead.setQuaternion(q);
      qpRead.setQuaternion(single.qp);
      rotRead.setQuaternion(single.rotated);
      qpNote.textContent = single.qpIsPure
        ? `Here w = 0 only because p ⊥ the axis (or the angle is 0); even so q·p is p turned by half the angle, not the rotated point.`
        : `w = ${formatNumber(single.qp.w)} ≠ 0: q·p is not a point (a point has w = 0).`;
      rotNote.textContent = `w = 0: a point again, at the same distance from the origin (|p| = ${formatNumber(state.p.length(), 3)}, |q·p·q̄| = ${formatNumber(single.rotated.vector().length(), 3)}).`;
      composeReadouts.hidden = !state.compose;
      composeFactors.hidden = !state.compose;
      composeGroup.hidden = !state.compose;
      axis0Select.element.querySelector('label')!.textContent = state.compose ? 'Axis of q₀' : 'Axis of q';
      angle0.element.querySelector('label')!.textContent = state.compose ? 'Angle of q₀ (applied second)' : 'Angle of q';
      angle1.element.querySelector('label')!.textContent = 'Angle of q₁ (applied first)';
      if (state.compose) {
        q0Read.setQuaternion(q0);
        q1Read.setQuaternion(q1);
        q10Read.setQuaternion(comp.q10);
        otherRead.setQuaternion(sandwich(comp.q10, state.p).rotated);
        orderLine.set(
          comp.orderGap > 1e-6
            ? `first q₁ then q₀ gives ${vecText(comp.result)}; first q₀ then q₁ gives ${vecText(comp.otherResult)}: the order matters.`
            : `both orders give ${vecText(comp.result)}: these two rotations commute (same axis, or an angle of 0° or a half turn pair).`,
        );
      }

      const deg = (v: number): string => `${formatNumber(v, 0)}°`;
      ctx.describe(
        state.compose
          ? `The grey point p = ${vecText(state.p)} is turned first by q₁ (${deg(state.angle1Deg)} about ${vecText(state.axis1)}, purple arc) to ${vecText(comp.afterFirst)}, ` +
              `then by q₀ (${deg(state.angle0Deg)} about ${vecText(state.axis0)}, orange arc) to the orange point ${vecText(comp.result)} = (q₀·q₁)·p·(q₀·q₁)‾. ` +
              (comp.orderGap > 1e-6 ? `The other order, q₁·q₀, ends at the grey ghost ${vecText(comp.otherResult)}.` : `The other order ends at the same place.`)
          : `The grey point p = ${vecText(state.p)} is turned by q, ${deg(state.angle0Deg)} about the axis ${vecText(state.axis0)} (orange line), ` +
              `along the orange arc to the orange point q·p·q̄ = ${vecText(result)}. Red, green and blue arrows are the X, Y and Z axes.`,
      );
    }

    update();
  },
});

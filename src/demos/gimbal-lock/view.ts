/**
 * Gimbal lock (slide 62): three nested gimbal rings holding an aircraft, turned by three Euler-angle
 * sliders, beside a copy of the same aircraft controlled by a quaternion (trackball drag), which
 * never locks. Both show one orientation: the sliders move both, a drag moves both (the sliders
 * then show the Euler angles of the new orientation, and near the lock a small drag makes a and c jump).
 *
 * The gimbal is drawn as a physical one: the outer ring turns about the first axis and carries the
 * middle ring's axle; at the singular middle angle the outer and middle rings lie in one plane and
 * the inner axle lies along the outer one. State and rules: `gimbal-lock-state.ts`; rotation math:
 * `src/math`; three.js only draws.
 *
 * "Show a and c at the lock" goes to the lock and swings a by +45° and back, then c (by ±45°, the sign
 * that turns the model the same way) and back, through the demo's timeline (reduced motion: each pose
 * held, no motion), then shows the two orientations side by side: the same quaternion.
 *
 * State keys (deep link `#/demo/gimbal-lock?seq=ZXZ&a=10&b=0&c=20`, or element attributes):
 * `seq` (an intrinsic sequence such as XYZ, YXZ, ZYX, ZXZ), `a`, `b`, `c` (degrees).
 */
import { CylinderGeometry, Group, Mesh, MeshStandardMaterial, SphereGeometry, TorusGeometry } from 'three';
import { degToRad, isProperEuler, Quaternion, type IntrinsicEulerSequence } from '../../math';
import { h } from '../../ui/dom';
import { AXIS_COLOR } from '../../ui/palette';
import {
  GIMBAL_SEQUENCES,
  lockStatus,
  middleRangeDeg,
  nearestLockAngleDeg,
  gimbalLockState,
  parseGimbalState,
  ringQuaternions,
  sequenceAxes,
  stateFromQuaternion,
  stateQuaternion,
  type GimbalState,
} from './state';
import { button, formatNumber, select, slider, type Slider } from '../../scene/controls';
import { AXIS_COLORS, createAircraft, createAxes, createLabel, createLights } from '../../scene/model';
import { numbersDisclosure, quaternionReadout, readout, vectorReadout } from '../../scene/readouts';
import { attachTrackball, screenBasis } from '../../scene/trackball';
import { createStage, disposeObject, placeCamera, setQuaternion } from '../../scene/stage';
import { defineDemo } from '../contract';
import { meta } from './meta';
import { advanceSwing, SWING_PHASES, SWING_START } from './swing';
import './style.css';

const RING_RADII = [2.1, 1.78, 1.46] as const;
const CAMERA_POSITION: [number, number, number] = [5.6, 3.9, 6.6];
const LETTER_COLOR = { X: AXIS_COLOR.x.css, Y: AXIS_COLOR.y.css, Z: AXIS_COLOR.z.css } as const;
const AXIS_INDEX = { X: 0, Y: 1, Z: 2 } as const;
type Letter = keyof typeof AXIS_INDEX;
const LETTERS: readonly Letter[] = ['X', 'Y', 'Z'];
const SLIDER_NAMES = ['a', 'b', 'c'] as const;
const RING_NAMES = ['outer', 'middle', 'inner'] as const;
/** "Show a and c at the lock" swings a, then c, by this much and back. */
const SWING_DEG = 45;

function axisColor(letter: Letter): number {
  return AXIS_COLORS[letter.toLowerCase() as 'x' | 'y' | 'z'];
}

/**
 * The local normal of ring i (the axis its plane faces): each ring's plane contains its own axle and
 * the axle of the ring inside it (physical gimbal). Outer: not in {p, q}; middle: not in {q, r};
 * inner: q (its plane holds its axle r and the model).
 */
function ringNormals(seq: IntrinsicEulerSequence): [Letter, Letter, Letter] {
  const [p, q, r] = [AXIS_INDEX[seq[0] as Letter], AXIS_INDEX[seq[1] as Letter], AXIS_INDEX[seq[2] as Letter]];
  return [LETTERS[3 - p - q]!, LETTERS[3 - q - r]!, LETTERS[q]!];
}

/** Turns a geometry built around +Z (torus) or +Y (cylinder) to face `letter` (drawing only). */
function orientTorus(geometry: TorusGeometry, normal: Letter): TorusGeometry {
  if (normal === 'X') geometry.rotateY(Math.PI / 2);
  if (normal === 'Y') geometry.rotateX(Math.PI / 2);
  return geometry;
}
function orientCylinder(geometry: CylinderGeometry, axis: Letter): CylinderGeometry {
  if (axis === 'X') geometry.rotateZ(Math.PI / 2);
  if (axis === 'Z') geometry.rotateX(Math.PI / 2);
  return geometry;
}

interface Ring {
  readonly group: Group;
  readonly material: MeshStandardMaterial;
  readonly baseColor: number;
}

/** Builds the three rings (torus + axle + letter at each end) for `seq`. */
function buildRings(seq: IntrinsicEulerSequence): Ring[] {
  const normals = ringNormals(seq);
  return [0, 1, 2].map((i) => {
    const letter = seq[i] as Letter;
    const color = axisColor(letter);
    const material = new MeshStandardMaterial({ color, roughness: 0.45, metalness: 0.15 });
    const group = new Group();
    group.name = `ring-${i}`;
    const radius = RING_RADII[i]!;
    group.add(new Mesh(orientTorus(new TorusGeometry(radius, 0.05, 12, 120), normals[i]!), material));
    // The axle reaches out to the ring that holds this one (the outer ring's axle to the fixed stand).
    const reach = i === 0 ? radius + 0.3 : RING_RADII[i - 1]!;
    const axleMaterial = new MeshStandardMaterial({ color, roughness: 0.5 });
    group.add(new Mesh(orientCylinder(new CylinderGeometry(0.028, 0.028, 2 * reach, 10), letter), axleMaterial));
    const direction = sequenceAxes(seq)[i]!;
    for (const sign of [1, -1]) {
      const knob = new Mesh(new SphereGeometry(0.07, 12, 8), axleMaterial);
      knob.position.set(direction.x * reach * sign, direction.y * reach * sign, direction.z * reach * sign);
      group.add(knob);
    }
    const label = createLabel(`${SLIDER_NAMES[i]}`, LETTER_COLOR[letter], 0.42);
    const at = reach + 0.2;
    label.position.set(direction.x * at, direction.y * at, direction.z * at);
    group.add(label);
    return { group, material, baseColor: color };
  });
}

export const { mount } = defineDemo({
  createStage,
  meta, state: gimbalLockState,
  layout: { viewCaptions: ['Euler angles (gimbal)', 'Quaternion (drag me)'], classes: ['demo-gimbal', 'demo--wide'] },
  async build(ctx) {
    let state: GimbalState = ctx.state;
    let orientation: Quaternion = stateQuaternion(state);
    const layout = ctx.layout;
    const stage = ctx.createStage({ label: 'Three nested gimbal rings holding an aircraft, and a quaternion-controlled copy' });
    const badge = h('span', { class: 'demo-badge', 'aria-hidden': 'true', hidden: true }, 'Gimbal lock');
    layout.views[0]!.append(badge);

    // --- Euler view: stand, rings, aircraft.
    const eulerView = stage.addView(layout.views[0]!, { fitRadius: RING_RADII[0] + 0.6 });
    placeCamera(eulerView.camera, CAMERA_POSITION);
    eulerView.scene.add(...createLights());
    const gimbal = new Group();
    eulerView.scene.add(gimbal);
    const eulerPlane = createAircraft();
    eulerPlane.scale.setScalar(0.8);
    eulerView.scene.add(eulerPlane);
    let rings: Ring[] = [];
    const rebuildRings = (): void => {
      for (const ring of rings) {
        gimbal.remove(ring.group);
        disposeObject(ring.group);
      }
      rings = buildRings(state.seq);
      gimbal.add(...rings.map((r) => r.group));
    };

    // --- Quaternion view: the same aircraft, driven by a quaternion, with world axes.
    const quatView = stage.addView(layout.views[1]!, { fitRadius: 2.0 });
    placeCamera(quatView.camera, [3.6, 2.6, 4.4]);
    quatView.scene.add(...createLights(), createAxes(1.5));
    const quatPlane = createAircraft();
    quatView.scene.add(quatPlane);
    const basis = screenBasis({ x: 3.6, y: 2.6, z: 4.4 });
    attachTrackball(layout.views[1]!, {
      label: 'Quaternion-controlled aircraft: drag, or use the arrow keys, to turn it in any direction',
      basis: () => basis,
      listen: (target, type, handler) => stage.listen(target, type, handler),
      onRotate: (delta) => {
        stopAll();
        orientation = delta.mul(orientation).normalize();
        state = stateFromQuaternion(orientation, state.seq);
        update({ fromSliders: false });
      },
    });

    // The 3D views in one task, the panel in the next (contract.ts: ctx.step).
    await ctx.step();

    // --- Panel: status, sequence, sliders, buttons, readouts.
    const status = h('p', { class: 'demo-status', role: 'status' });
    const seqSelect = select(
      'Euler sequence',
      GIMBAL_SEQUENCES.map((s) => ({ value: s, label: `${s}${isProperEuler(s) ? ' (proper Euler)' : ''}` })),
      state.seq,
      (seq) => {
        stopAll();
        // Same orientation, new angles: the lock depends on the sequence, not on the orientation.
        state = stateFromQuaternion(orientation, seq);
        rebuildRings();
        configureSliders();
        update({ fromSliders: false });
      },
    );
    const sliders: Slider[] = [0, 1, 2].map((i) =>
      slider({
        label: '',
        min: -180,
        max: 180,
        step: 1,
        value: state.anglesDeg[i]!,
        onInput: (value) => {
          stopAll();
          const next = [...state.anglesDeg] as [number, number, number];
          next[i] = value;
          state = { seq: state.seq, anglesDeg: next };
          orientation = stateQuaternion(state);
          update({ fromSliders: true });
        },
      }),
    );
    const configureSliders = (): void => {
      const [low, high] = middleRangeDeg(state.seq);
      sliders.forEach((s, i) => {
        const letter = state.seq[i] as Letter;
        const label = s.element.querySelector('label')!;
        label.textContent = `${SLIDER_NAMES[i]}: ${RING_NAMES[i]} ring, about ${letter}`;
        s.element.className = `demo-slider axis-${letter.toLowerCase()}`;
        s.input.min = String(i === 1 ? low : -180);
        s.input.max = String(i === 1 ? high : 180);
      });
    };

    let stopTween: () => void = () => {};
    // Any other change (slider, drag, menu, buttons) stops the swing where it is.
    const stopAll = (): void => {
      stopTween();
      swingTimeline.stop();
    };
    const goToLock = button('Go to gimbal lock', () => {
      stopAll();
      const target = nearestLockAngleDeg(state.seq, state.anglesDeg[1]);
      const from = state.anglesDeg[1];
      const setB = (b: number): void => {
        state = { seq: state.seq, anglesDeg: [state.anglesDeg[0], b, state.anglesDeg[2]] };
        orientation = stateQuaternion(state);
        update({ fromSliders: false });
      };
      if (stage.reducedMotion || !stage.available || from === target) {
        setB(target);
        return;
      }
      let t = 0;
      const durationMs = 700;
      stopTween = stage.animate((dt) => {
        t = Math.min(1, t + dt / durationMs);
        const eased = t < 0.5 ? 2 * t * t : 1 - (2 - 2 * t) ** 2 / 2;
        setB(t >= 1 ? target : from + (target - from) * eased);
        return t < 1;
      });
    });
    // --- "Show a and c at the lock": at the lock, swing a by +45° and back, then c by ±45° and back (the
    // sign that turns the model the same way), through the timeline, and show both results side by side.
    const showButton = button('Show a and c at the lock', () => {});
    const swingA = quaternionReadout(`a + ${SWING_DEG}°`);
    const swingC = quaternionReadout(`c + ${SWING_DEG}°`);
    const swingVerdict = h('p', { class: 'demo-note demo-swing-verdict' });
    const swingBox = h('div', { class: 'demo-swing', hidden: true }, swingA.element, swingC.element, swingVerdict);
    let swing: { base: [number, number, number]; sign: number; elapsed: number; qa: Quaternion; qc: Quaternion; phase: number } | null = null;
    const setAngles = (angles: [number, number, number]): void => {
      state = { seq: state.seq, anglesDeg: angles };
      orientation = stateQuaternion(state);
      update({ fromSliders: false });
    };
    const swingPhaseText = (phase: number, sign: number): string =>
      phase < 2
        ? `Swinging a (the outer ring) by +${SWING_DEG}° and back…`
        : `Now c (the inner ring) by ${sign > 0 ? '+' : '−'}${SWING_DEG}° and back: the aircraft makes the same move as for a.`;
    const swingTimeline = ctx.timeline({
      button: showButton,
      labels: { play: 'Show a and c at the lock', pause: 'Stop' },
      frames: (step) => stage.animate(step),
      onStart() {
        stopTween();
        const b = nearestLockAngleDeg(state.seq, state.anglesDeg[1]);
        const base: [number, number, number] = [Math.round(state.anglesDeg[0]), b, Math.round(state.anglesDeg[2])];
        setAngles(base);
        const axes = lockStatus(state).axes;
        // At the lock the axes of a and c are one line, the same way round or opposite.
        const sign = axes[0].dot(axes[2]) >= 0 ? 1 : -1;
        const qa = stateQuaternion({ seq: state.seq, anglesDeg: [base[0] + SWING_DEG, b, base[2]] });
        const qc = stateQuaternion({ seq: state.seq, anglesDeg: [base[0], b, base[2] + sign * SWING_DEG] });
        swing = { base, sign, qa, qc, ...SWING_START };
        swingA.element.querySelector('.demo-readout-title')!.textContent = `a ${formatNumber(base[0] + SWING_DEG, 0)}°`;
        swingC.element.querySelector('.demo-readout-title')!.textContent = `c ${formatNumber(base[2] + sign * SWING_DEG, 0)}°`;
        swingA.element.hidden = true;
        swingC.element.hidden = true;
        swingVerdict.textContent = swingPhaseText(0, sign);
        swingBox.hidden = false;
      },
      step(dt, reduced) {
        if (!swing) return false;
        const { elapsed, phase, out } = advanceSwing(swing, dt, reduced);
        swing.elapsed = elapsed;
        const { base, sign } = swing;
        // Phases: 0 a out, 1 a back, 2 c out, 3 c back; reduced motion shows each pose at once and holds it.
        const angles: [number, number, number] = [
          base[0] + (phase < 2 ? out * SWING_DEG : 0),
          base[1],
          base[2] + (phase >= 2 && phase < SWING_PHASES ? out * sign * SWING_DEG : 0),
        ];
        if (phase >= SWING_PHASES) {
          setAngles(base);
          return false;
        }
        setAngles(angles);
        if (phase !== swing.phase) {
          // A pose was reached: show its quaternion next to the other one.
          if (phase >= 1) {
            swingA.setQuaternion(swing.qa);
            swingA.element.hidden = false;
          }
          if (phase >= 3) {
            swingC.setQuaternion(swing.qc);
            swingC.element.hidden = false;
          }
          swing.phase = phase;
          swingVerdict.textContent = swingPhaseText(phase, sign);
        }
        return true;
      },
      onStop() {
        if (!swing) return;
        const done = swing.phase >= 3;
        if (done) {
          swingA.setQuaternion(swing.qa);
          swingC.setQuaternion(swing.qc);
          swingA.element.hidden = false;
          swingC.element.hidden = false;
          const same = swing.qa.dot(swing.qc) ** 2 > 1 - 1e-9;
          swingVerdict.textContent = same
            ? `The same orientation: at the lock, a and c turn the aircraft about one line. One degree of freedom is lost.`
            : `Different orientations.`;
        }
        swing = null;
      },
    });
    const reset = button('Reset', () => {
      stopAll();
      state = parseGimbalState({ seq: state.seq }).state;
      orientation = stateQuaternion(state);
      update({ fromSliders: false });
    });

    const eulerReadout = readout('Euler', ['a', 'b', 'c']);
    const quatReadout = quaternionReadout('q');
    const axisA = vectorReadout('axis of a');
    const axisC = vectorReadout('axis of c');
    const between = readout('a∠c', ['angle']);

    // The status and the three sliders first (what to turn and what to notice), the sequence after.
    layout.controls.append(
      status,
      ...sliders.map((s) => s.element),
      h('div', { class: 'demo-buttons' }, goToLock, showButton, reset),
      seqSelect.element,
      swingBox,
    );
    layout.readouts.append(numbersDisclosure(eulerReadout.element, quatReadout.element, axisA.element, axisC.element, between.element));
    // Status first: it is the one thing to notice.
    layout.panel.prepend(layout.controls);

    function update({ fromSliders }: { fromSliders: boolean }): void {
      const angles = state.anglesDeg;
      if (!fromSliders) sliders.forEach((s, i) => s.set(Math.round(angles[i]!)));
      seqSelect.input.value = state.seq;

      const ringQs = ringQuaternions(state.seq, angles.map(degToRad) as [number, number, number]);
      rings.forEach((ring, i) => setQuaternion(ring.group, ringQs[i]!));
      setQuaternion(eulerPlane, ringQs[2]);
      setQuaternion(quatPlane, orientation);

      const lock = lockStatus(state);
      const locked = lock.level === 'locked';
      for (const [i, ring] of rings.entries()) {
        const glow = locked && i < 2;
        // The two aligned rings glow in their own colour: the lock shows without breaking RGB = XYZ.
        ring.material.emissive.copy(ring.material.color);
        ring.material.emissiveIntensity = glow ? 0.45 : 0;
      }
      badge.hidden = !locked;
      const [la, , lc] = [state.seq[0], state.seq[1], state.seq[2]];
      status.classList.toggle('demo-status--alert', lock.level !== 'free');
      status.textContent =
        lock.level === 'locked'
          ? `Gimbal lock: sliders a and c now turn the aircraft about the same axis. One degree of freedom is lost.`
          : lock.level === 'near'
            ? `Close to gimbal lock: the axes of a and c are only ${formatNumber(lock.axesAngleDeg, 0)}° apart.`
            : 'No gimbal lock: the three sliders turn about three different axes.';

      eulerReadout.element.querySelector('.demo-readout-title')!.textContent = `Euler ${state.seq}`;
      eulerReadout.set(angles.map((v) => `${formatNumber(v, 1)}°`));
      quatReadout.setQuaternion(orientation);
      axisA.setVector(lock.axes[0]);
      axisC.setVector(lock.axes[2]);
      between.set([`${formatNumber(lock.axesAngleDeg, 1)}°`]);

      const deg = (v: number): string => `${formatNumber(v, 0)}°`;
      ctx.describe(
        `Left: a gimbal for the sequence ${state.seq}. The outer ring turns about ${la} by a = ${deg(angles[0])}, ` +
          `the middle ring about ${state.seq[1]} by b = ${deg(angles[1])}, the inner ring about ${lc} by c = ${deg(angles[2])}; ` +
          `the inner ring holds an aircraft (orange nose, yellow tail fin on top). ` +
          (locked
            ? `The outer and middle rings lie in one plane and the inner axle lies along the outer one, so a and c spin the aircraft about the same line. `
            : `The axes turned by a and c are ${formatNumber(lock.axesAngleDeg, 0)}° apart. `) +
          `Right: the same orientation as a quaternion, q = ${orientation.toString(3)}; dragging it turns it in any direction, even at gimbal lock.`,
      );
      stage.requestRender();
    }

    rebuildRings();
    configureSliders();
    update({ fromSliders: false });
    ctx.onDispose(() => stopTween());
  },
});

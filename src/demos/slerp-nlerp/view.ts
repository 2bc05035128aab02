/**
 * `slerp-nlerp` (slide 58): three aircraft interpolate between the same two key orientations a and b
 * by LERP (no renormalization), NLERP and SLERP. Each view traces the nose on a sphere with a dot
 * every Δt = 0.05, so equal steps in t show as equal (SLERP) or uneven (NLERP) steps on the sphere.
 * Each view also shows the method it is compared with (SLERP in the LERP and NLERP views, NLERP in
 * SLERP's) as see-through ghost dots at the same steps of t, and says how many degrees it is behind or ahead.
 * Plots: the rotation angle travelled against t (SLERP a straight line, NLERP an S-curve) and |q| of
 * LERP (loss of normality). A shortest-path toggle with a preset pair whose dot product is negative
 * shows the long way round. All numbers come from slerp-nlerp-state.ts (src/math).
 *
 * The LERP copy is drawn with the sandwich q·p·q̄ of slide 53, which for |q| ≠ 1 also scales every
 * point by |q|²: that is what forgetting to renormalize does to a model, and why it shrinks.
 *
 * Deep-link state (all optional): `preset` = quarter | wide | negative | tilted, `t` (0…1),
 * `shortest` = 0 | 1.
 */
import { METHOD_COLOR } from '../../ui/palette';
import {
  BufferAttribute,
  BufferGeometry,
  Group,
  InstancedMesh,
  Line,
  LineDashedMaterial,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  SphereGeometry,
  Vector3,
} from 'three';
import { Quaternion, degToRad, radToDeg, type EulerSequence } from '../../math';
import { createStage, placeCamera, setQuaternion, type StageView } from '../../scene/stage';
import { button, checkbox, formatNumber, parameterSlider, select, slider, type Slider } from '../../scene/controls';
import { lineReadout, numbersDisclosure, quaternionReadout } from '../../scene/readouts';
import { createAircraft, createLabel, createLights } from '../../scene/model';
import {
  METHODS,
  METHOD_LABELS,
  NOSE,
  PRESETS,
  angleTravelled,
  angularSpeed,
  interpolate,
  slerpNlerpState,
  lerpNorm,
  noseTrace,
  pathSummary,
  plotSamples,
  totalAngle,
  type KeyPair,
  type Method,
  type PresetName,
} from './state';
import { createPlot, type PlotOptions } from '../../scene/plot';
import { h } from '../../ui/dom';
import '../../scene/plot.css';
import './style.css';
import { defineDemo } from '../contract';
import { meta } from './meta';

/** Radius of the sphere the nose is traced on (the aircraft's nose tip is at about 1.2). */
const SPHERE_RADIUS = 1.3;
/** Dots on the trace every this much t. */
const TICK_DT = 0.05;
const TICKS = Math.round(1 / TICK_DT) + 1;
/** Playing runs t from 0 to 1 in this time; reduced motion steps by 0.1 instead. */
const PLAY_MS = 4000;
const REDUCED_STEP = 0.1;
const REDUCED_STEP_MS = 450;
/** The key sliders use yaw, pitch, roll (intrinsic Y, X, Z: the aircraft's heading, climb and bank). */
const KEY_SEQUENCE: EulerSequence = 'YXZ';
const METHOD_COLORS: Readonly<Record<Method, number>> = { lerp: METHOD_COLOR.lerp.hex, nlerp: METHOD_COLOR.nlerp.hex, slerp: METHOD_COLOR.slerp.hex };

interface MethodView {
  readonly method: Method;
  readonly view: StageView;
  readonly model: Group;
  readonly tickMesh: InstancedMesh;
  readonly current: Mesh;
  readonly pathGeometry: BufferGeometry;
  readonly pathPositions: Float32Array;
  readonly pathLine: Line;
  readonly keyA: Mesh;
  readonly keyB: Mesh;
  readonly labelA: ReturnType<typeof createLabel>;
  readonly labelB: ReturnType<typeof createLabel>;
  /** The other method's nose at the same t (SLERP's in the LERP and NLERP views, NLERP's in SLERP's). */
  readonly ghost: Mesh;
  /** The other method's dots at the same equal steps of t, see-through, on the same sphere. */
  readonly ghostTicks: InstancedMesh;
  /** Words over the view: how far this method is behind or ahead of the other at this t. */
  readonly gapBadge: HTMLElement;
  /** The view's size in CSS px, as the last resize callback read it (0 × 0 before the first layout). */
  size: { width: number; height: number };
}

/** The method each view is compared with: SLERP for LERP and NLERP, NLERP for SLERP. */
const COMPARED: Readonly<Record<Method, Method>> = { lerp: 'slerp', nlerp: 'slerp', slerp: 'nlerp' };

export const { mount } = defineDemo({
  createStage,
  meta, state: slerpNlerpState,
  layout: { viewCaptions: METHODS.map((m) => METHOD_LABELS[m]), classes: ['demo-slerp'] },
  build(ctx) {
    let presetName: PresetName | 'custom' = ctx.state.preset;
    let pair: KeyPair = PRESETS[ctx.state.preset].pair;
    let { t, shortest } = ctx.state;
    const layout = ctx.layout;
    const stage = ctx.createStage({
      label: 'Three aircraft interpolating between the same two orientations by LERP, NLERP and SLERP, with the trace of each nose on a sphere',
    });

    // --- the three views ---------------------------------------------------------------------------
    const tickGeometry = new SphereGeometry(0.045, 10, 8);
    const views: MethodView[] = METHODS.map((method, i) => {
      const view = stage.addView(layout.views[i]!, { fov: 34 });
      view.scene.add(...createLights());
      const model = createAircraft();
      model.scale.setScalar(0.85);
      const sphere = new Mesh(
        new SphereGeometry(SPHERE_RADIUS, 24, 14),
        new MeshBasicMaterial({ color: 0x94a3b8, wireframe: true, transparent: true, opacity: 0.13 }),
      );
      const color = METHOD_COLORS[method];
      const tickMesh = new InstancedMesh(tickGeometry, new MeshStandardMaterial({ color }), TICKS);
      tickMesh.count = 0;
      const current = new Mesh(new SphereGeometry(0.085, 16, 12), new MeshStandardMaterial({ color, emissive: color, emissiveIntensity: 0.3 }));
      const pathGeometry = new BufferGeometry();
      const pathPositions = new Float32Array(97 * 3);
      pathGeometry.setAttribute('position', new BufferAttribute(pathPositions, 3));
      const pathLine = new Line(pathGeometry, new LineDashedMaterial({ color: 0x475569, dashSize: 0.08, gapSize: 0.05 }));
      const keyMaterial = new MeshStandardMaterial({ color: 0x111827 });
      const keyA = new Mesh(new SphereGeometry(0.06, 12, 10), keyMaterial);
      const keyB = new Mesh(new SphereGeometry(0.06, 12, 10), keyMaterial);
      const labelA = createLabel('a', '#111827', 0.34);
      const labelB = createLabel('b', '#111827', 0.34);
      const other = METHOD_COLORS[COMPARED[method]];
      // The ghost: a hollow-looking, see-through dot in the other method's colour, a little larger than
      // this view's own nose dot so both show where they coincide.
      const ghost = new Mesh(
        new SphereGeometry(0.11, 16, 12),
        new MeshBasicMaterial({ color: other, transparent: true, opacity: 0.45, depthWrite: false }),
      );
      const ghostTicks = new InstancedMesh(
        tickGeometry,
        new MeshBasicMaterial({ color: other, transparent: true, opacity: 0.4, depthWrite: false }),
        TICKS,
      );
      ghostTicks.count = 0;
      const gapBadge = h('span', { class: `demo-gap-badge method-${method}`, 'aria-hidden': 'true' });
      layout.views[i]!.append(gapBadge);
      view.scene.add(model, sphere, tickMesh, current, pathLine, keyA, keyB, labelA, labelB, ghost, ghostTicks);
      return {
        method, view, model, tickMesh, current, pathGeometry, pathPositions, pathLine, keyA, keyB, labelA, labelB,
        ghost, ghostTicks, gapBadge, size: { width: 0, height: 0 },
      };
    });
    // The tick geometry is shared by three meshes: dispose it once, with the stage.
    stage.track(tickGeometry);

    // --- panel -------------------------------------------------------------------------------------
    const pathLine = lineReadout('Keys');
    const methodReadouts = METHODS.map((m) => {
      const q = quaternionReadout(METHOD_LABELS[m]);
      q.element.classList.add(`method-${m}`);
      const line = lineReadout('');
      line.element.classList.add('demo-method-line');
      return { q, line };
    });
    // Both plots run t from 0 to 1 and their values from 0: only the title, the y range and the series differ.
    const plotAgainstT = (options: Pick<PlotOptions, 'title' | 'yMax' | 'yTicks' | 'formatY' | 'series' | 'height'>) =>
      createPlot({ xLabel: 't', xMin: 0, xMax: 1, xTicks: [0, 0.25, 0.5, 0.75, 1], yMin: 0, ...options });
    const anglePlot = plotAgainstT({
      title: 'Angle travelled from a against t', yMax: 180, yTicks: [0, 90, 180], formatY: (v) => `${v}°`, height: 130,
      series: [{ name: 'SLERP', kind: 'slerp' }, { name: 'NLERP (= LERP)', kind: 'nlerp' }],
    });
    const normPlot = plotAgainstT({
      title: '|q| against t', yMax: 1.1, yTicks: [0, 0.5, 1], formatY: (v) => formatNumber(v, 1), height: 110,
      series: [{ name: 'LERP', kind: 'lerp' }, { name: 'NLERP, SLERP', kind: 'slerp' }],
    });

    const tSlider = parameterSlider('Interpolation t', t, (v) => {
      stopAnimation();
      t = v;
      update();
    });
    const playButton = button('Play', () => {});
    const shortestToggle = checkbox('Shortest path (flip b to −b when a·b < 0)', shortest, (v) => {
      shortest = v;
      update();
    });
    const presetSelect = select<PresetName | 'custom'>(
      'Keys',
      [
        ...(Object.keys(PRESETS) as PresetName[]).map((k) => ({ value: k, label: PRESETS[k].label })),
        { value: 'custom', label: 'Custom (sliders below)' },
      ],
      presetName,
      (v) => {
        if (v === 'custom') return;
        presetName = v;
        pair = PRESETS[v].pair;
        syncKeySliders();
        update();
      },
    );
    const negateButton = button('Negate b (same orientation)', () => {
      pair = { a: pair.a, b: pair.b.neg() };
      markCustom();
      update();
    });

    // Key sliders: yaw, pitch, roll of a and of b. Dragging keeps each key's sign continuous (the new
    // quaternion is chosen on the same side as the old one), so only "Negate b" flips it.
    const keyLabels = ['yaw (Y)', 'pitch (X)', 'roll (Z)'];
    const makeKeySliders = (key: 'a' | 'b'): Slider[] =>
      keyLabels.map((label, i) =>
        slider({
          label: `${key}: ${label}`,
          min: i === 1 ? -90 : -180,
          max: i === 1 ? 90 : 180,
          step: 1,
          value: 0,
          className: ['axis-y', 'axis-x', 'axis-z'][i],
          onInput: () => {
            const sliders = key === 'a' ? aSliders : bSliders;
            const old = pair[key];
            let q = Quaternion.fromEuler(sliders.map((s) => degToRad(s.value)), KEY_SEQUENCE);
            if (q.dot(old) < 0) q = q.neg();
            pair = key === 'a' ? { a: q, b: pair.b } : { a: pair.a, b: q };
            markCustom();
            update();
          },
        }),
      );
    const aSliders = makeKeySliders('a');
    const bSliders = makeKeySliders('b');
    function syncKeySliders(): void {
      const ea = pair.a.toEuler(KEY_SEQUENCE).angles, eb = pair.b.toEuler(KEY_SEQUENCE).angles;
      aSliders.forEach((s, i) => s.set(Math.round(radToDeg(ea[i]!))));
      bSliders.forEach((s, i) => s.set(Math.round(radToDeg(eb[i]!))));
    }
    function markCustom(): void {
      presetName = 'custom';
      presetSelect.input.value = 'custom';
    }
    const keyDetails = h(
      'details',
      { class: 'demo-details' },
      h('summary', {}, 'Set the keys with sliders (yaw, pitch, roll in degrees)'),
      ...aSliders.map((s) => s.element),
      ...bSliders.map((s) => s.element),
    );

    layout.readouts.append(
      h('div', { class: 'demo-main-controls' }, tSlider.element, h('div', { class: 'demo-buttons' }, playButton), shortestToggle.element),
      numbersDisclosure(pathLine.element, ...methodReadouts.flatMap((r) => [r.q.element, r.line.element])),
      anglePlot.element,
      normPlot.element,
    );
    layout.controls.append(presetSelect.element, h('div', { class: 'demo-buttons' }, negateButton), keyDetails);

    // Each narrow view gets a camera distance that fits the sphere and its labels in both directions.
    const FIT_RADIUS = 1.6;
    const VIEW_DIRECTION = new Vector3(2.6, 2.2, 4.6).normalize();
    // Called by the resize callback, when the page is laid out: every view's size is read first, then
    // the cameras and gap badges are written (a read after a badge's new text laid the page out again).
    function fitCameras(): void {
      for (const mv of views) mv.size = { width: mv.view.element.clientWidth, height: mv.view.element.clientHeight };
      for (const mv of views) {
        const { width, height } = mv.size;
        const aspect = width > 0 && height > 0 ? width / height : 1;
        const tanHalf = Math.tan(degToRad(mv.view.camera.fov / 2));
        const distance = FIT_RADIUS / (tanHalf * Math.min(1, aspect));
        const eye = VIEW_DIRECTION.clone().multiplyScalar(distance);
        placeCamera(mv.view.camera, [eye.x, eye.y, eye.z]);
        drawGap(mv);
      }
      stage.requestRender();
    }
    ctx.onResize(fitCameras);

    // --- drawing -----------------------------------------------------------------------------------
    const scratch = new Matrix4();
    const toVector = (v: { x: number; y: number; z: number }, r = SPHERE_RADIUS): Vector3 => new Vector3(v.x * r, v.y * r, v.z * r);

    function drawView(mv: MethodView): void {
      const q = interpolate(mv.method, pair, t, shortest);
      const norm = q.norm();
      // three.js only draws: the orientation is src/math's (normalized for three.js, which assumes |q| = 1);
      // LERP's loss of length shows as the |q|² scaling that q·p·q̄ applies (slide 53).
      setQuaternion(mv.model, q.normalize());
      mv.model.scale.setScalar(0.85 * (mv.method === 'lerp' ? norm * norm : 1));
      const full = noseTrace(mv.method, pair, shortest, 1, 96);
      full.forEach((p, i) => mv.pathPositions.set([p.x * SPHERE_RADIUS, p.y * SPHERE_RADIUS, p.z * SPHERE_RADIUS], 3 * i));
      mv.pathGeometry.attributes.position!.needsUpdate = true;
      mv.pathGeometry.computeBoundingSphere();
      mv.pathLine.computeLineDistances();
      const n = Math.floor(t / TICK_DT + 1e-9) + 1;
      for (let i = 0; i < n; i++) {
        const p = interpolate(mv.method, pair, i * TICK_DT, shortest).normalize().rotate(NOSE);
        scratch.makeTranslation(p.x * SPHERE_RADIUS, p.y * SPHERE_RADIUS, p.z * SPHERE_RADIUS);
        mv.tickMesh.setMatrixAt(i, scratch);
      }
      mv.tickMesh.count = n;
      mv.tickMesh.instanceMatrix.needsUpdate = true;
      mv.tickMesh.computeBoundingSphere();
      for (let i = 0; i < n; i++) {
        const p = interpolate(COMPARED[mv.method], pair, i * TICK_DT, shortest).normalize().rotate(NOSE);
        scratch.makeTranslation(p.x * SPHERE_RADIUS, p.y * SPHERE_RADIUS, p.z * SPHERE_RADIUS);
        mv.ghostTicks.setMatrixAt(i, scratch);
      }
      mv.ghostTicks.count = n;
      mv.ghostTicks.instanceMatrix.needsUpdate = true;
      mv.ghostTicks.computeBoundingSphere();
      mv.current.position.copy(toVector(q.normalize().rotate(NOSE)));
      const a = pair.a.rotate(NOSE), b = pair.b.normalize().rotate(NOSE);
      mv.keyA.position.copy(toVector(a));
      mv.keyB.position.copy(toVector(b));
      mv.labelA.position.copy(toVector(a, SPHERE_RADIUS + 0.25));
      mv.labelB.position.copy(toVector(b, SPHERE_RADIUS + 0.25));
      drawGap(mv);
    }

    /**
     * The gap between this view's method and the one it is compared with, at the same t: the other's nose
     * as a see-through ghost dot (its equal-t dots too, drawn in drawView), and the difference of the
     * angles travelled in words (54.3° vs 59.5° at t = 0.35 for the wide preset: "5.2° behind SLERP").
     */
    function drawGap(mv: MethodView): void {
      const other = COMPARED[mv.method];
      const theirs = interpolate(other, pair, t, shortest).normalize();
      mv.ghost.position.copy(toVector(theirs.rotate(NOSE)));
      const gapDeg = radToDeg(angleTravelled(mv.method, pair, t, shortest) - angleTravelled(other, pair, t, shortest));
      const otherName = METHOD_LABELS[other];
      const size = formatNumber(Math.abs(gapDeg), 1);
      mv.gapBadge.textContent =
        Math.abs(gapDeg) < 0.05 ? `level with ${otherName}` : gapDeg < 0 ? `${size}° behind ${otherName}` : `${size}° ahead of ${otherName}`;
      // How far apart the two noses are drawn, in CSS px (for tests: the gap must be visible, not only in numbers).
      const el = mv.view.element;
      mv.view.camera.updateMatrixWorld();
      const screen = (v: Vector3): [number, number] => {
        const p = v.clone().project(mv.view.camera);
        return [((p.x + 1) / 2) * mv.size.width, ((1 - p.y) / 2) * mv.size.height];
      };
      const [ax, ay] = screen(mv.current.position), [bx, by] = screen(mv.ghost.position);
      el.dataset.gapPx = String(Math.round(Math.hypot(ax - bx, ay - by)));
    }

    function update(): void {
      tSlider.set(t);
      shortestToggle.input.checked = shortest;
      for (const mv of views) drawView(mv);
      const total = radToDeg(totalAngle(pair, shortest));
      pathLine.set(pathSummary(pair, shortest));
      const lines: string[] = [];
      METHODS.forEach((m, i) => {
        const q = interpolate(m, pair, t, shortest);
        const theta = radToDeg(angleTravelled(m, pair, t, shortest));
        const omega = radToDeg(angularSpeed(m, pair, t, shortest));
        methodReadouts[i]!.q.setQuaternion(q);
        const text = `|q| ${formatNumber(q.norm(), 3)} · turned ${formatNumber(theta, 1)}° · speed ${formatNumber(omega, 1)}°/t`;
        methodReadouts[i]!.line.set(text);
        lines.push(`${METHOD_LABELS[m]} has turned ${formatNumber(theta, 1)}° at ${formatNumber(omega, 1)}° per unit of t, with |q| = ${formatNumber(q.norm(), 3)}`);
      });
      // Plots: the long way round needs up to 360°.
      const yMax = total > 180 + 1e-9 ? 360 : 180;
      anglePlot.setYRange(0, yMax, yMax === 360 ? [0, 90, 180, 270, 360] : [0, 45, 90, 135, 180]);
      const samples = plotSamples(pair, shortest, 60);
      anglePlot.setSeries(0, samples.map((s) => [s.t, s.angleDeg.slerp]));
      anglePlot.setSeries(1, samples.map((s) => [s.t, s.angleDeg.nlerp]));
      anglePlot.setMarker(t, [radToDeg(angleTravelled('slerp', pair, t, shortest)), radToDeg(angleTravelled('nlerp', pair, t, shortest))]);
      const minNorm = Math.min(...samples.map((s) => s.lerpNorm));
      normPlot.setYRange(0, 1.1, [0, 0.5, 1]);
      normPlot.setSeries(0, samples.map((s) => [s.t, s.lerpNorm]));
      normPlot.setSeries(1, [[0, 1], [1, 1]]);
      normPlot.setMarker(t, [lerpNorm(pair, t, shortest), 1]);
      playback.sync();
      ctx.describe(
        [
          `Key a and key b are ${formatNumber(total, 1)}° apart along this path (${pathSummary(pair, shortest)}).`,
          `At t = ${formatNumber(t, 2)}: ${lines.join('; ')}.`,
          `The gap at this t: NLERP is ${views[1]!.gapBadge.textContent}, with SLERP's nose and its dots at the same steps of t drawn see-through on NLERP's sphere (and NLERP's on SLERP's): NLERP's dots lag behind SLERP's until t = 0.5 and run ahead after it.`,
          'All three visit the same orientations (their noses follow the same dashed trace on the sphere, from a to b); the dots mark every 0.05 of t: evenly spaced for SLERP (constant speed, a straight line in the plot), bunched at the ends for NLERP and LERP (an S-curve).',
          `LERP does not renormalize: |q| drops to ${formatNumber(minNorm, 3)} half-way, and its aircraft, drawn with q·p·q̄, shrinks by |q|².`,
          shortest || pair.a.dot(pair.b) >= 0 ? '' : 'With the shortest path off and a·b < 0, all three go the long way round: turn the shortest path on to flip b to −b.',
        ]
          .filter(Boolean)
          .join(' '),
      );
      stage.requestRender();
    }

    // Playing runs t from where it is to 1 in PLAY_MS (from 0 again once at the end).
    let t0 = 0;
    let elapsed = 0;
    const playback = ctx.timeline({
      button: playButton,
      labels: { play: 'Play', pause: 'Pause', again: 'Play again from t = 0' },
      atEnd: () => t >= 1,
      onStart() {
        if (t >= 1) t = 0;
        t0 = t;
        elapsed = 0;
        update();
      },
      step(dt, reduced) {
        elapsed += dt;
        // Reduced motion: discrete steps of 0.1, no continuous motion.
        t = reduced
          ? Math.min(1, Math.round((t0 + REDUCED_STEP * Math.floor(elapsed / REDUCED_STEP_MS)) * 100) / 100)
          : Math.min(1, t0 + elapsed / PLAY_MS);
        update();
        return t < 1;
      },
    });
    const stopAnimation = (): void => playback.stop();

    syncKeySliders();
    // No fitCameras() here: the resize callback fits them once the page is laid out (reading the views'
    // sizes in the build laid the page out inside its task, 26 ms at a phone's size).
    update();
  },
});

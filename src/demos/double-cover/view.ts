/**
 * `double-cover` (slides 55–57): the aircraft turns about an axis by α from 0° to 720°. The plot shows
 * the four components of q(α) = (sin(α/2) â, cos(α/2)): at 360° the model is back, but q = −q₀; at
 * 720° q is back too. A second copy can be turned by −q to show that both quaternions give the same
 * picture. A belt (Dirac's belt trick) joins the model to a fixed plate; its cross-sections are a
 * path of src/math quaternions (double-cover-state.ts), which the "swing the belt" slider deforms with
 * both ends held: at 720° the belt comes out flat, at 360° a full twist always remains.
 *
 * Deep-link state (all optional): `alpha` (degrees, 0…720), `axis` = y | x | z | diagonal,
 * `copy` = 1 (show the −q copy), `untangle` (0…100, per cent of the swing).
 */
import {
  BufferAttribute,
  BufferGeometry,
  BackSide,
  BoxGeometry,
  CylinderGeometry,
  FrontSide,
  Group,
  Line,
  LineBasicMaterial,
  Mesh,
  MeshStandardMaterial,
  Vector3,
} from 'three';
import { Quaternion, Vec3, degToRad, type Vec3Like } from '../../math';
import { createStage, placeCamera, setQuaternion } from '../../scene/stage';
import { button, checkbox, jumpButtons, presetSelect, slider, formatNumber } from '../../scene/controls';
import { lineReadout, quaternionReadout } from '../../scene/readouts';
import { createAircraft, createArrow, createLabel, createLights } from '../../scene/model';
import {
  AXIS_PRESETS,
  MAX_ALPHA_DEG,
  beltCentreLine,
  beltPath,
  beltTurningDeg,
  componentCurves,
  coverReadout,
  doubleCoverState,
  perpendicular,
  type AxisPreset,
} from './state';
import { createPlot } from '../../scene/plot';
import { sweepTimeline } from '../../scene/timeline';
import { h } from '../../ui/dom';
import '../../scene/plot.css';
import { defineDemo } from '../contract';
import { meta } from './meta';

/** Belt cross-sections: enough for a smooth twist of 720°. */
const BELT_SEGMENTS = 64;
/** Half the belt's width, in scene units (the aircraft is about 2 long). */
const BELT_HALF_WIDTH = 0.2;
/** Distance from the model's centre to the belt's end on it, and to the fixed plate. */
const ATTACH = 0.25;
const WALL = 3.0;
/** Playing turns at this rate (two full turns in 8 s); reduced motion jumps 45° at a time instead. */
const PLAY_DEG_PER_S = 90;
const REDUCED_STEP_DEG = 45;
const REDUCED_STEP_MS = 500;
/** Playing pauses this long at 360°, where q = −q₀. */
const HOLD_AT_360_MS = 1500;

export const { mount } = defineDemo({
  createStage,
  meta, state: doubleCoverState,
  layout: { viewCaptions: ['A belt ties the model to a fixed plate'], classes: ['demo-double-cover'] },
  async build(ctx) {
    let { alphaDeg, untangle, showCopy } = ctx.state;
    let axisName: AxisPreset = ctx.state.axis;
    const layout = ctx.layout;
    const stage = ctx.createStage({ label: 'An aircraft turning about an axis, tied by a belt to a fixed plate' });
    const view = stage.addView(layout.views[0], { fov: 38 });
    const scene = view.scene;
    scene.add(...createLights());

    // --- the scene ------------------------------------------------------------------------------
    const model = createAircraft();
    const copy = createAircraft();
    const labelQ = createLabel('q', '#1b1d21', 0.45);
    const labelMinusQ = createLabel('−q', '#9a3412', 0.45);
    scene.add(model, copy, labelQ, labelMinusQ);

    const axisArrow = createArrow(1.5, 0x6b7280, 0.02);
    const axisLabel = createLabel('â', '#4a5060', 0.4);
    scene.add(axisArrow, axisLabel);

    const plate = new Mesh(new BoxGeometry(1.3, 0.08, 1.3), new MeshStandardMaterial({ color: 0x94a3b8, roughness: 0.8 }));
    scene.add(plate);

    // The belt: one strip geometry, drawn twice so its two faces have different colours and the twist
    // reads at a glance (front orange, back blue), plus a dark line along one edge.
    const beltGeometry = new BufferGeometry();
    const beltPositions = new Float32Array((BELT_SEGMENTS + 1) * 2 * 3);
    beltGeometry.setAttribute('position', new BufferAttribute(beltPositions, 3));
    const indices: number[] = [];
    for (let i = 0; i < BELT_SEGMENTS; i++) {
      const a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
      indices.push(a, c, b, b, c, d);
    }
    beltGeometry.setIndex(indices);
    const beltFront = new Mesh(beltGeometry, new MeshStandardMaterial({ color: 0xf59e0b, roughness: 0.7, side: FrontSide }));
    const beltBack = new Mesh(beltGeometry, new MeshStandardMaterial({ color: 0x2563eb, roughness: 0.7, side: BackSide }));
    const edgeGeometry = new BufferGeometry();
    const edgePositions = new Float32Array((BELT_SEGMENTS + 1) * 3);
    edgeGeometry.setAttribute('position', new BufferAttribute(edgePositions, 3));
    const edge = new Line(edgeGeometry, new LineBasicMaterial({ color: 0x111827 }));
    const belt = new Group();
    belt.add(beltFront, beltBack, edge);
    scene.add(belt);
    // A short stub marks where the belt is fixed to the model (it turns with it).
    const stub = new Mesh(new CylinderGeometry(0.05, 0.05, 0.3, 10), new MeshStandardMaterial({ color: 0x111827 }));
    scene.add(stub);

    // The 3D views in one task, the panel in the next (contract.ts: ctx.step).
    await ctx.step();

    // --- panel: readouts -------------------------------------------------------------------------
    const status = h('p', { class: 'demo-sign-status', 'aria-live': 'polite', 'data-testid': 'cover-status' });
    const qReadout = quaternionReadout('q');
    const minusReadout = quaternionReadout('−q');
    const halfReadout = lineReadout('α/2');
    const beltReadout = lineReadout('Belt');
    const plot = createPlot({
      title: 'Components of q against α',
      xLabel: 'α',
      xMin: 0,
      xMax: MAX_ALPHA_DEG,
      yMin: -1,
      yMax: 1,
      xTicks: [0, 180, 360, 540, 720],
      yTicks: [-1, -0.5, 0, 0.5, 1],
      formatX: (v) => `${v}°`,
      formatY: (v) => formatNumber(v, 1),
      series: [
        { name: 'x', kind: 'x' },
        { name: 'y', kind: 'y' },
        { name: 'z', kind: 'z' },
        { name: 'w', kind: 'w' },
      ],
      height: 140,
    });
    plot.setNotes([
      { x: 360, y: 1.08, text: '−q₀' },
      { x: 712, y: 1.08, text: 'q₀' },
    ]);
    layout.readouts.append(status);
    const readoutsRest = [qReadout.element, minusReadout.element, halfReadout.element, beltReadout.element, plot.element];

    // --- panel: controls -------------------------------------------------------------------------
    let stopSwing: (() => void) | null = null;
    const alphaSlider = slider({
      label: 'Turn α',
      min: 0,
      max: MAX_ALPHA_DEG,
      step: 1,
      value: alphaDeg,
      onInput: (v) => {
        stopAnimations();
        alphaDeg = v;
        update();
      },
    });
    const playButton = button('Play to 720°', () => {});
    const jumps = jumpButtons('α', [0, 360, 720], (v) => {
      stopAnimations();
      alphaDeg = v;
      update();
    });
    const axisSelect = presetSelect<AxisPreset>('Axis â', AXIS_PRESETS, axisName, (v) => {
      axisName = v;
      placeView();
      rebuildCurves();
      update();
    });
    const copyToggle = checkbox('Show a copy turned by −q', showCopy, (v) => {
      showCopy = v;
      placeView();
      update();
    });
    const untangleSlider = slider({
      label: 'Swing the belt (ends held)',
      min: 0,
      max: 100,
      step: 1,
      value: Math.round(untangle * 100),
      unit: '%',
      unitWords: 'per cent',
      onInput: (v) => {
        stopAnimations();
        untangle = v / 100;
        update();
      },
    });
    const swingButton = button('Try to untangle', () => swing());
    // What the belt shows, in words next to its controls (the full description may be for screen readers only).
    const beltNote = h('p', { class: 'demo-note', 'aria-live': 'polite' });
    // The turn slider and play sit right under the status line (next to the picture on a phone).
    layout.readouts.append(
      h('div', { class: 'demo-main-controls' }, alphaSlider.element, h('div', { class: 'demo-buttons' }, playButton, ...jumps)),
      ...readoutsRest,
    );
    layout.controls.append(
      axisSelect.element,
      copyToggle.element,
      untangleSlider.element,
      h('div', { class: 'demo-buttons' }, swingButton),
      beltNote,
    );

    // --- drawing ---------------------------------------------------------------------------------
    const axis = (): Vec3 => AXIS_PRESETS[axisName].axis;
    const yUp = new Vec3(0, 1, 0);
    const toV3 = (v: Vec3Like): Vector3 => new Vector3(v.x, v.y, v.z);

    /** Where the −q copy sits: beside the model, at right angles to the axis and towards the camera's right. */
    function copyOffset(): Vec3 {
      const a = axis();
      const right = yUp.cross(cameraDirection()); // the screen's right, as the camera sees it
      let side = right.sub(a.scale(right.dot(a)));
      if (side.length() < 0.3) side = perpendicular(a);
      return side.normalize().scale(2.6);
    }

    /**
     * The direction from the scene's centre to the demo's camera: roughly across the axis, so the belt is
     * seen from the side (the student turns the view from there: the stage's orbit).
     */
    function cameraDirection(): Vec3 {
      const a = axis();
      const base = new Vec3(0.6, 0.55, 0.7).normalize();
      const across = base.sub(a.scale(0.55 * base.dot(a)));
      return across.normalize();
    }

    /** The camera's up direction on screen (world units), from src/math. */
    function screenUp(): Vec3 {
      const d = cameraDirection();
      const right = yUp.cross(d).normalize();
      return d.cross(right).normalize();
    }

    // The view's shape, read in the resize callback only (the page is laid out then), not in placeView:
    // at the end of the build that read laid the whole page out inside the build's task.
    let viewAspect = 1.2;
    function placeView(): void {
      const a = axis();
      // Frame a sphere holding the plate, the belt, the model and its axis arrow (and the copy), so
      // that it fits the view's height and width whatever the layout makes of them; the axis label â
      // included (at 2.5 from the centre), so that a caption over a phone's view keeps clear of it.
      const centre = a.scale(-0.55).add(showCopy ? copyOffset().scale(0.5) : Vec3.zero());
      const radius = showCopy ? 3.7 : 2.75;
      const aspect = viewAspect;
      const vertical = degToRad(view.camera.fov);
      const horizontal = 2 * Math.atan(Math.tan(vertical / 2) * aspect);
      const distance = radius / Math.sin(Math.min(vertical, horizontal) / 2);
      const eye = centre.add(cameraDirection().scale(distance));
      placeCamera(view.camera, [eye.x, eye.y, eye.z], [centre.x, centre.y, centre.z]);
      // Axis arrow, plate and labels follow the axis (placed from src/math: the minimal rotation Y → â).
      const toAxis = Quaternion.fromUnitVectors(yUp, a);
      setQuaternion(axisArrow, toAxis);
      axisArrow.position.copy(toV3(a.scale(0.2)));
      axisLabel.position.copy(toV3(a.scale(1.95)));
      setQuaternion(plate, toAxis);
      plate.position.copy(toV3(a.scale(-WALL - 0.04)));
    }

    let curves = componentCurves(axis());
    function rebuildCurves(): void {
      curves = componentCurves(axis());
      plot.setSeries(0, curves.map((s) => [s.alphaDeg, s.x]));
      plot.setSeries(1, curves.map((s) => [s.alphaDeg, s.y]));
      plot.setSeries(2, curves.map((s) => [s.alphaDeg, s.z]));
      plot.setSeries(3, curves.map((s) => [s.alphaDeg, s.w]));
    }

    function drawBelt(alphaRad: number): number {
      const a = axis();
      const path = beltPath(a, alphaRad, untangle, BELT_SEGMENTS);
      const start = a.scale(-WALL), end = a.scale(-ATTACH);
      const centre = beltCentreLine(path, a, start, end);
      const width = perpendicular(a);
      for (let i = 0; i <= BELT_SEGMENTS; i++) {
        const w = path[i].rotate(width).scale(BELT_HALF_WIDTH);
        const c = centre[i];
        beltPositions.set([c.x - w.x, c.y - w.y, c.z - w.z, c.x + w.x, c.y + w.y, c.z + w.z], 6 * i);
        edgePositions.set([c.x + w.x * 1.02, c.y + w.y * 1.02, c.z + w.z * 1.02], 3 * i);
      }
      beltGeometry.attributes.position!.needsUpdate = true;
      edgeGeometry.attributes.position!.needsUpdate = true;
      beltGeometry.computeVertexNormals();
      beltGeometry.computeBoundingSphere();
      edgeGeometry.computeBoundingSphere();
      return beltTurningDeg(path);
    }

    function update(): void {
      alphaSlider.set(alphaDeg);
      untangleSlider.set(Math.round(untangle * 100));
      const a = axis();
      const r = coverReadout(a, alphaDeg);
      const q = r.q;
      const minus = q.neg();
      // three.js only draws: both copies get their orientation from the src/math quaternions.
      setQuaternion(model, q);
      setQuaternion(copy, minus);
      copy.visible = showCopy;
      labelMinusQ.visible = showCopy;
      labelQ.visible = showCopy;
      const offset = copyOffset();
      copy.position.copy(toV3(offset));
      // Labels under each copy, clear of the axis arrow and the belt's plate.
      const below = screenUp().scale(-1.05).add(offset.normalize().scale(-0.55));
      labelQ.position.copy(toV3(below));
      labelMinusQ.position.copy(toV3(offset.add(below)));
      setQuaternion(stub, q.mul(Quaternion.fromUnitVectors(yUp, a)));
      stub.position.copy(toV3(a.scale(-ATTACH)));
      const turning = drawBelt(degToRad(alphaDeg));

      status.textContent = r.status;
      status.dataset.sign = String(r.sign);
      qReadout.setQuaternion(q);
      minusReadout.setQuaternion(minus);
      minusReadout.element.hidden = !showCopy;
      halfReadout.set(`${formatNumber(alphaDeg / 2, 1)}°: w = cos(α/2) = ${formatNumber(q.w, 4)}`);
      beltReadout.set(`turns through ${formatNumber(turning, 0)}° from plate to model`);
      plot.setMarker(alphaDeg, [q.x, q.y, q.z, q.w]);
      playback.sync();
      beltNote.textContent = untangle === 0 ? beltIntro(turning) : beltAdvice(turning);
      ctx.describe(describe(r.status, q, turning));
      stage.requestRender();
    }

    function describe(statusText: string, q: Quaternion, turning: number): string {
      const axisText = AXIS_PRESETS[axisName].label;
      const parts = [
        `The aircraft has turned by α = ${formatNumber(alphaDeg, 0)}° about the ${axisText} axis; its quaternion is q = (sin(α/2) â, cos(α/2)) = ${q.toString(3)}.`,
        `${statusText}.`,
        showCopy
          ? 'The second aircraft is turned by −q: every component has the opposite sign, yet it looks exactly the same, because q·p·q̄ = (−q)·p·(−q̄).'
          : '',
        `The belt joins a fixed plate to the model; walking along it, each cross-section is turned a little more, from 1 at the plate to q at the model, so the belt turns through ${formatNumber(turning, 0)}° in total.`,
        untangle === 0
          ? 'Swing the belt to try to untangle it with both ends held: the swing passes the belt round the model, keeping every cross-section a rotation and both ends fixed.'
          : beltAdvice(turning),
      ];
      return parts.filter(Boolean).join(' ');
    }

    function beltIntro(turning: number): string {
      return `The belt's cross-sections turn from 1 at the plate to q at the model: ${formatNumber(turning, 0)}° of twist. Swing it, ends held, to see whether the twist can be undone.`;
    }

    function beltAdvice(turning: number): string {
      if (alphaDeg >= 719.5 && turning >= 1) return `Keep swinging: after 720° this belt can come out completely flat (it still turns through ${formatNumber(turning, 0)}°), because its quaternion path ends at q₀ again.`;
      if (alphaDeg >= 719.5 && turning < 1) return 'After 720° the belt has come out completely flat: two full turns can be undone without moving the ends (the quaternion path closed up at q₀).';
      if (Math.abs(alphaDeg - 360) < 0.5) return 'After 360° a full twist always remains, however the belt is swung: its quaternion path runs from q₀ to −q₀, and no deformation with fixed ends can bring −q₀ back to q₀.';
      if (alphaDeg > 360) return `Swung all the way over (100%), the belt keeps only ${formatNumber(MAX_ALPHA_DEG - alphaDeg, 0)}° of twist the other way (720° − α).`;
      return `Below 360° the belt is already as untwisted as it can be; swung all the way over it shows the same twist as ${formatNumber(MAX_ALPHA_DEG - alphaDeg, 0)}° the other way.`;
    }

    function stopAnimations(): void {
      playback.stop();
      stopSwing?.();
      stopSwing = null;
    }

    // Playing turns at PLAY_DEG_PER_S and stops exactly on 360° for a moment, where the readout says q = −q₀.
    const playback = ctx.timeline(
      sweepTimeline({
        max: MAX_ALPHA_DEG,
        perSecond: PLAY_DEG_PER_S,
        reducedStep: REDUCED_STEP_DEG, // reduced motion: discrete 45° jumps, no continuous motion
        reducedStepMs: REDUCED_STEP_MS,
        holdAt: 360,
        holdMs: HOLD_AT_360_MS,
        button: playButton,
        labels: { play: 'Play to 720°', pause: 'Pause', again: 'Play again from 0°' },
        onStart() {
          stopSwing?.();
          stopSwing = null;
        },
        get: () => alphaDeg,
        set: (v) => {
          alphaDeg = v;
          update();
        },
      }),
    );

    function swing(): void {
      stopAnimations();
      const from = untangle >= 1 ? 0 : untangle;
      untangle = from;
      const start = performance.now();
      const stop = stage.animate(() => {
        const elapsed = performance.now() - start;
        untangle = stage.reducedMotion ? 1 : Math.min(1, from + elapsed / 3000);
        const done = untangle >= 1;
        if (done) stopSwing = null;
        update();
        return !done;
      });
      stopSwing = () => stop();
    }

    placeView();
    rebuildCurves();
    update();
    ctx.onResize(() => {
      const el = layout.views[0]!;
      if (el.clientWidth > 0 && el.clientHeight > 0) viewAspect = el.clientWidth / el.clientHeight;
      placeView();
      stage.requestRender();
    }, layout.views[0]!);
    ctx.onDispose(stopAnimations);
  },
});

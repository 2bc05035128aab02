/**
 * `hypersphere` (slides 56–58): the unit quaternions as points of S³, drawn in 3D by stereographic
 * projection from −1 (src/math `stereographic`), beside a model turned by the same rotation.
 *
 * Left view: the faint unit sphere (the half turns), the lines of the turns about X, Y and Z, the
 * points q and −q (one rotation, two quaternions), the path of turning about â from 0° to 720° (out to
 * infinity at 360°, where q = −1, and back), and between two keys a, b the SLERP arc, the straight
 * chord of R⁴ and its point normalized onto the arc (NLERP). Right view: the aircraft turned by q (or
 * by SLERP / NLERP at t). Both views look from the same direction, so a direction in the projection
 * is the same direction as the rotation axis in the model's view.
 *
 * Deep-link state (all optional): `angle` (0…720), `axis` = y | x | z | xy,
 * `keys` = wide | quarter | tilted | none, `t` (0…1), `model` = q | slerp | nlerp.
 */
import { METHOD_COLOR } from '../../ui/palette';
import { CatmullRomCurve3, Line, LineBasicMaterial, LineDashedMaterial, BufferGeometry, Mesh, MeshBasicMaterial, MeshStandardMaterial, SphereGeometry, TubeGeometry, Vector3, type Object3D } from 'three';
import { Quaternion, Vec3, type Vec3Like } from '../../math';
import { formatQuaternion, formatNumber as printNumber } from '../../notation/print';
import { createStage, placeCamera, setQuaternion, disposeObject } from '../../scene/stage';
import { button, jumpButtons, parameterSlider, presetSelect, select, slider } from '../../scene/controls';
import { sweepTimeline, type SweepOptions } from '../../scene/timeline';
import { lineReadout } from '../../scene/readouts';
import { AXIS_COLORS, createArrow, createAircraft, createAxes, createLabel, createLights, createVectorArrow } from '../../scene/model';
import { h } from '../../ui/dom';
import { defineDemo } from '../contract';
import { meta } from './meta';
import {
  KEY_PAIRS,
  MAX_ANGLE_DEG,
  TURN_AXES,
  arcPoints,
  chordPoints,
  describeHypersphere,
  hypersphereState,
  interpolationAt,
  modelQuaternion,
  pathRuns,
  poseReadout,
  type KeysName,
  type ModelShows,
  type TurnAxis,
} from './state';
import '../../scene/plot.css';
import './style.css';

/** How far out the projection is drawn (the path's lines end here; points farther out are off the picture). */
const DRAW_RADIUS = 2;
/**
 * Playing: two full turns in 9 s, stopping for a moment on 360°, where q = −1 = −q₀; reduced motion
 * jumps 45° every half second instead.
 */
const PLAY: SweepOptions = { max: MAX_ANGLE_DEG, perSecond: 80, reducedStep: 45, reducedStepMs: 500, holdAt: 360, holdMs: 1200 };
/** The colours of q and −q (distinct from the axis and the interpolation colours). */
const Q_COLOR = { css: '#be185d', hex: 0xbe185d };
const MINUS_COLOR = { css: '#334155', hex: 0x334155 };

const v3 = (p: Vec3Like): Vector3 => new Vector3(p.x, p.y, p.z);
const num = (v: number, digits: number): string => printNumber(v, { digits });
const q4 = (q: Quaternion): string => formatQuaternion(q, { digits: 4 });

export const { mount } = defineDemo({
  createStage,
  meta,
  state: hypersphereState,
  // Words of slides 55–57 on screen (the projection's name is in the description, for those who know it).
  layout: { viewCaptions: ['Every unit quaternion, drawn in 3D', 'The same rotation'], classes: ['demo--wide', 'demo-hypersphere'] },
  async build(ctx) {
    let { angleDeg, axis, keys, t, model: modelShows } = ctx.state;
    // One idea per slide: the turn alone (57), the keys alone (58), or both (the demo's page).
    const { panels } = ctx.state;
    const showsTurn = panels !== 'keys';
    const showsKeys = panels !== 'turn';
    const layout = ctx.layout;
    const stage = ctx.createStage({
      label: 'Left: unit quaternions as points of a 3-sphere, projected to 3D from −1, with q, −q and the path of the turn. Right: an aircraft turned by the same rotation',
    });
    const sphereView = stage.addView(layout.views[0]!, { fov: 40, fitRadius: DRAW_RADIUS + 0.45 });
    const modelView = stage.addView(layout.views[1]!, { fov: 40, fitRadius: 2.05 });

    // --- the projection ----------------------------------------------------------------------------
    const s = sphereView.scene;
    s.add(...createLights());
    const unitSphere = new Mesh(
      new SphereGeometry(1, 24, 16),
      new MeshBasicMaterial({ color: 0x64748b, wireframe: true, transparent: true, opacity: 0.16 }),
    );
    s.add(unitSphere);
    // The turns about X, Y and Z: great circles through 1 and −1, i.e. lines through the centre.
    for (const [name, dir] of [['X', new Vec3(1, 0, 0)], ['Y', new Vec3(0, 1, 0)], ['Z', new Vec3(0, 0, 1)]] as const) {
      const color = AXIS_COLORS[name.toLowerCase() as 'x' | 'y' | 'z'];
      const geometry = new BufferGeometry().setFromPoints([v3(dir.scale(-DRAW_RADIUS)), v3(dir.scale(DRAW_RADIUS))]);
      s.add(new Line(geometry, new LineBasicMaterial({ color, transparent: true, opacity: 0.55 })));
      const letter = createLabel(name, `#${color.toString(16).padStart(6, '0')}`, 0.28);
      letter.position.copy(v3(dir.scale(DRAW_RADIUS + 0.12)));
      s.add(letter);
    }
    const dot = (color: number, radius: number): Mesh =>
      new Mesh(new SphereGeometry(radius, 20, 14), new MeshStandardMaterial({ color, roughness: 0.45, emissive: color, emissiveIntensity: 0.25 }));
    const one = dot(0x111827, 0.035);
    const oneLabel = createLabel('1', '#111827', 0.3);
    s.add(one, oneLabel);
    // The loop of the turn: out along +â, then (through infinity) back in from −â.
    const outward = createVectorArrow(Q_COLOR.hex, 0.016);
    const back = createVectorArrow(Q_COLOR.hex, 0.016);
    // −1 (the turn by 360°) is infinitely far out: the line's ends say where it goes in words of α. The
    // text starts beside the line it names, so a phone's larger letters grow away from the line.
    const toInfinity = createLabel('to −1 (α = 360°)', Q_COLOR.css, 0.27, { anchorX: 0 });
    const fromInfinity = createLabel('back (α > 360°)', Q_COLOR.css, 0.27, { anchorX: 0 });
    s.add(outward.group, back.group, toInfinity, fromInfinity);
    const qDot = dot(Q_COLOR.hex, 0.075);
    const minusDot = dot(MINUS_COLOR.hex, 0.075);
    // Beside their dots, not on the path's line through them: q on the right, −q on the left (the words
    // about infinity take the right of the line's ends).
    const qLabel = createLabel('q', Q_COLOR.css, 0.34, { anchorX: 0 });
    const minusLabel = createLabel('−q', MINUS_COLOR.css, 0.34, { anchorX: 1 });
    s.add(qDot, minusDot, qLabel, minusLabel);
    // A ring around the point the model shows.
    const halo = new Mesh(new SphereGeometry(0.13, 20, 14), new MeshBasicMaterial({ color: 0xf59e0b, transparent: true, opacity: 0.35, depthWrite: false }));
    s.add(halo);

    // The keys: the SLERP arc, the chord of R⁴, and the points at t.
    const keyGroup: Object3D[] = [];
    const keyA = dot(0x111827, 0.05);
    const keyB = dot(0x111827, 0.05);
    const labelA = createLabel('a', '#111827', 0.3);
    const labelB = createLabel('b', '#111827', 0.3);
    const slerpDot = dot(METHOD_COLOR.slerp.hex, 0.07);
    const nlerpDot = dot(METHOD_COLOR.nlerp.hex, 0.07);
    const chordDot = dot(METHOD_COLOR.lerp.hex, 0.05);
    const rayGeometry = new BufferGeometry().setFromPoints([new Vector3(), new Vector3()]);
    const ray = new Line(rayGeometry, new LineDashedMaterial({ color: METHOD_COLOR.nlerp.hex, dashSize: 0.04, gapSize: 0.03 }));
    let arcMesh: Mesh | null = null;
    let chordMesh: Mesh | null = null;
    keyGroup.push(keyA, keyB, labelA, labelB, slerpDot, nlerpDot, chordDot, ray);
    s.add(...keyGroup);

    // --- the model ---------------------------------------------------------------------------------
    const m = modelView.scene;
    m.add(...createLights());
    const aircraft = createAircraft();
    aircraft.scale.setScalar(0.8);
    const worldAxes = createAxes(1.25);
    const axisArrow = createArrow(1.55, 0x6b7280, 0.018);
    const axisLabel = createLabel('â', '#4a5060', 0.3);
    m.add(aircraft, worldAxes, axisArrow, axisLabel);

    const farBadge = h('p', { class: 'demo-badge hypersphere-badge', hidden: true });
    layout.views[0]!.append(farBadge);
    const modelBadge = h('p', { class: 'demo-badge hypersphere-badge hypersphere-badge--model' });
    layout.views[1]!.append(modelBadge);

    // The 3D views in one task, the panel in the next (contract.ts: ctx.step).
    await ctx.step();

    // --- panel ---------------------------------------------------------------------------------------
    const status = h('p', { class: 'demo-sign-status hypersphere-status', 'aria-live': 'polite', 'data-testid': 'hypersphere-status' });
    const qLine = lineReadout('q =');
    qLine.element.classList.add('hypersphere-q');
    const minusLine = lineReadout('−q =');
    minusLine.element.classList.add('hypersphere-minus');
    const angleLine = lineReadout('Angle');
    const whereLine = lineReadout('Projected');
    const angleSlider = slider({
      label: 'Turn α',
      min: 0,
      max: MAX_ANGLE_DEG,
      step: 1,
      value: angleDeg,
      onInput: (v) => {
        playback.stop();
        angleDeg = v;
        update();
      },
    });
    const playButton = button('Play to 720°', () => {});
    const jumps = jumpButtons('α', [0, 360, 720], (v) => {
      playback.stop();
      angleDeg = v;
      update();
    });
    const axisSelect = presetSelect<TurnAxis>('Axis â', TURN_AXES, axis, (v) => {
      axis = v;
      update();
    });

    const keysSelect = select<KeysName>(
      'Keys a, b',
      [...(Object.keys(KEY_PAIRS) as (keyof typeof KEY_PAIRS)[]).map((k) => ({ value: k as KeysName, label: KEY_PAIRS[k].label })), { value: 'none', label: 'None (hide)' }],
      keys,
      (v) => {
        keys = v;
        if (keys === 'none' && modelShows !== 'q') {
          modelShows = 'q';
          modelSelect.input.value = 'q';
        }
        rebuildKeys();
        update();
      },
    );
    const tSlider = parameterSlider('Interpolation t', t, (v) => {
      t = v;
      update();
    });
    const slerpLine = lineReadout('SLERP(t) =');
    slerpLine.element.classList.add('method-slerp');
    const nlerpLine = lineReadout('NLERP(t) =');
    nlerpLine.element.classList.add('method-nlerp');
    const gapLine = lineReadout('');
    const interpolationNote = h(
      'p',
      { class: 'demo-note' },
      'Purple: the SLERP arc, on the sphere of unit quaternions. Teal: the straight line between a and b in 4D. The dashed line pushes its point out onto the arc: that is NLERP.',
    );
    const interpolationBody = h('div', { class: 'hypersphere-interpolation' }, tSlider.element, slerpLine.element, nlerpLine.element, gapLine.element, interpolationNote);
    const interpolation = h(
      'fieldset',
      { class: 'demo-fieldset' },
      h('legend', {}, 'Between two keys a and b'),
      keysSelect.element,
      interpolationBody,
    );
    const modelSelect = select<ModelShows>(
      'The model shows',
      [
        ...(showsTurn ? [{ value: 'q' as const, label: 'q (turn α)' }] : []),
        { value: 'slerp', label: 'SLERP at t' },
        { value: 'nlerp', label: 'NLERP at t' },
      ],
      modelShows,
      (v) => {
        modelShows = v;
        if (modelShows !== 'q' && keys === 'none') {
          keys = 'wide';
          keysSelect.input.value = keys;
          rebuildKeys();
        }
        update();
      },
    );

    layout.readouts.append(
      status,
      h('div', { class: 'demo-main-controls' }, angleSlider.element, h('div', { class: 'demo-buttons' }, playButton, ...jumps)),
      qLine.element,
      minusLine.element,
      angleLine.element,
      whereLine.element,
    );
    layout.controls.append(axisSelect.element, modelSelect.element);
    // The interpolation is a column of its own in the wide layout (beside the readouts and the controls).
    layout.panel.insertBefore(interpolation, layout.controls.nextSibling);
    // Where a slide shows one idea, the other idea's panels are not there at all.
    layout.root.dataset.panels = panels;
    if (!showsKeys) interpolation.hidden = modelSelect.element.hidden = true;
    if (!showsTurn) layout.readouts.hidden = axisSelect.element.hidden = true;
    for (const o of [toInfinity, fromInfinity]) o.visible = showsTurn;

    // --- drawing -------------------------------------------------------------------------------------
    const yUp = new Vec3(0, 1, 0);
    const cameraDirection = (): Vec3 => new Vec3(0.75, 0.55, 1).normalize();
    function placeCameras(): void {
      // The same direction for both views, so a direction in the projection reads as the same axis in the
      // model (the stage's orbit turns both views together).
      const eye = cameraDirection().scale(8);
      placeCamera(sphereView.camera, [eye.x, eye.y, eye.z]);
      placeCamera(modelView.camera, [eye.x, eye.y, eye.z]);
    }

    /** A unit direction across `a` towards the screen's right (or up, when `a` points right). */
    function sideways(a: Vec3): Vec3 {
      const right = yUp.cross(cameraDirection()).normalize();
      const across = right.sub(a.scale(right.dot(a)));
      return across.length() > 0.3 ? across.normalize() : yUp.sub(a.scale(yUp.dot(a))).normalize();
    }

    function tube(points: readonly Vec3[], color: number, radius: number): Mesh {
      const curve = new CatmullRomCurve3(points.map(v3));
      return new Mesh(new TubeGeometry(curve, Math.max(8, points.length * 2), radius, 8, false), new MeshStandardMaterial({ color, roughness: 0.5 }));
    }

    function rebuildKeys(): void {
      for (const old of [arcMesh, chordMesh]) {
        if (old) {
          s.remove(old);
          disposeObject(old);
        }
      }
      arcMesh = chordMesh = null;
      const shown = keys !== 'none';
      for (const o of keyGroup) o.visible = shown;
      interpolationBody.hidden = !shown;
      if (!shown) return;
      const pair = KEY_PAIRS[keys as keyof typeof KEY_PAIRS];
      arcMesh = tube(arcPoints(pair), METHOD_COLOR.slerp.hex, 0.02);
      chordMesh = tube(chordPoints(pair, 2), METHOD_COLOR.lerp.hex, 0.014);
      s.add(arcMesh, chordMesh);
    }

    function place(object: Object3D, p: Vec3 | null): void {
      object.visible = p !== null && p.length() <= DRAW_RADIUS + 1e-9;
      if (object.visible) object.position.copy(v3(p!));
    }

    function update(): void {
      angleSlider.set(angleDeg);
      tSlider.set(t);
      const a = TURN_AXES[axis].axis;
      const r = poseReadout(axis, angleDeg);

      // The loop of the turn about â.
      const [out, home] = pathRuns(axis, DRAW_RADIUS);
      outward.set(out[0]!, out[out.length - 1]!.sub(out[0]!));
      back.set(home[0]!, home[home.length - 1]!.sub(home[0]!).scale(0.93));
      // set() shows an arrow again: the keys alone draw no turn.
      if (!showsTurn) outward.group.visible = back.group.visible = false;
      // The ends' words sit beside the line (towards the screen's right), clear of the arrowheads.
      const across = sideways(a);
      toInfinity.position.copy(v3(a.scale(DRAW_RADIUS - 0.15).add(across.scale(0.12))));
      fromInfinity.position.copy(v3(a.scale(-DRAW_RADIUS + 0.15).add(across.scale(0.12))));

      const lift = new Vec3(0, 0.1, 0);
      place(qDot, showsTurn ? r.p : null);
      place(qLabel, r.p === null || !showsTurn ? null : r.p.add(across.scale(0.12)).add(lift));
      place(minusDot, showsTurn ? r.pMinus : null);
      place(minusLabel, r.pMinus === null || !showsTurn ? null : r.pMinus.add(across.scale(-0.12)).add(lift));
      oneLabel.position.set(0.12, -0.16, 0);

      // Off the picture: say so over the view.
      const far: string[] = [];
      if (!showsTurn) {
        // The keys alone: q and −q are not drawn, so nothing of them is off the picture.
      } else if (r.p === null) far.push('q = −1 is at infinity');
      else if (r.p.length() > DRAW_RADIUS) far.push(`q is off the picture, ${num(r.p.length(), 2)} from the centre`);
      if (!showsTurn) {
        // As above.
      } else if (r.pMinus === null) far.push('−q = −1 is at infinity');
      else if (r.pMinus.length() > DRAW_RADIUS) far.push(`−q is off the picture, ${num(r.pMinus.length(), 2)} from the centre`);
      farBadge.hidden = far.length === 0;
      farBadge.textContent = far.join(' · ');

      // The keys and the points at t.
      let shownPoint: Vec3 | null = r.p;
      let ir: ReturnType<typeof interpolationAt> | null = null;
      if (keys !== 'none') {
        const pair = KEY_PAIRS[keys];
        ir = interpolationAt(pair, t);
        const pa = arcPoints(pair, 1);
        keyA.position.copy(v3(pa[0]!));
        keyB.position.copy(v3(pa[1]!));
        labelA.position.copy(v3(pa[0]!.add(new Vec3(0, 0.2, 0))));
        labelB.position.copy(v3(pa[1]!.add(new Vec3(0, 0.2, 0))));
        slerpDot.position.copy(v3(ir.pSlerp));
        nlerpDot.position.copy(v3(ir.pNlerp));
        chordDot.position.copy(v3(ir.pChord));
        rayGeometry.setFromPoints([v3(ir.pChord), v3(ir.pNlerp)]);
        ray.computeLineDistances();
        slerpLine.set(`${q4(ir.slerp)} · turned ${num(ir.slerpTurnDeg, 1)}° from a`);
        nlerpLine.set(`${q4(ir.nlerp)} · turned ${num(ir.nlerpTurnDeg, 1)}° from a`);
        gapLine.set(
          ir.gapDeg < 0.05
            ? `SLERP and NLERP meet here (t = ${num(t, 2)}): at the ends and at t = 0.5.`
            : `SLERP and NLERP are ${num(ir.gapDeg, 1)}° apart at t = ${num(t, 2)}; a to b is ${num(ir.totalDeg, 1)}°.`,
        );
        if (modelShows === 'slerp') shownPoint = ir.pSlerp;
        if (modelShows === 'nlerp') shownPoint = ir.pNlerp;
      }
      place(halo, shownPoint);

      // The model: the same rotation (three.js only draws the src/math quaternion).
      const shown = modelQuaternion({ axis, angleDeg, keys, t, model: modelShows });
      setQuaternion(aircraft, shown);
      const showsQ = modelShows === 'q' || keys === 'none';
      axisArrow.visible = axisLabel.visible = showsQ;
      setQuaternion(axisArrow, Quaternion.fromUnitVectors(yUp, a));
      axisLabel.position.copy(v3(a.scale(1.75)));
      modelBadge.textContent = showsQ ? `turned by q (α = ${num(angleDeg, 0)}°)` : modelShows === 'slerp' ? `turned by SLERP(t = ${num(t, 2)})` : `turned by NLERP(t = ${num(t, 2)})`;

      status.textContent = r.status;
      status.dataset.sign = String(r.sign);
      qLine.set(q4(r.q));
      minusLine.set(q4(r.minus));
      angleLine.set(`α = ${num(angleDeg, 0)}° about ${TURN_AXES[axis].label}; half angle α/2 = ${num(angleDeg / 2, 1)}°`);
      whereLine.set(whereText(r.p, r.pMinus));
      playback.sync();
      ctx.describe(describeHypersphere({ angleDeg, axis, keys, t, model: modelShows, panels }));
      stage.requestRender();
    }

    function whereText(p: Vec3 | null, pMinus: Vec3 | null): string {
      if (p === null) return 'q at infinity; −q = 1 at the centre';
      if (pMinus === null) return 'q = 1 at the centre; −q at infinity';
      return `q at distance tan(α/4) = ${num(p.length(), 3)}, −q on the other side at 1/${num(p.length(), 3)} = ${num(pMinus.length(), 3)}`;
    }

    const playback = ctx.timeline(
      sweepTimeline({
        ...PLAY,
        button: playButton,
        labels: { play: 'Play to 720°', pause: 'Pause', again: 'Play again from 0°' },
        frames: (step) => stage.animate(step),
        get: () => angleDeg,
        set: (v) => {
          angleDeg = v;
          update();
        },
      }),
    );

    placeCameras();
    rebuildKeys();
    update();
  },
});

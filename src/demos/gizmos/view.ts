/**
 * `gizmos` (slides 69–71): an aircraft with the rotation, translation and scale gizmos of a 3D editor
 * (three.js's TransformControls: per-axis rings plus the free trackball sphere, arrows and plane
 * handles, per-axis and uniform scale handles; Red = X, Green = Y, Blue = Z, with letters). Dragging
 * empty space orbits the camera (OrbitControls). Everything shown is computed with src/math from the
 * object's transform: the quaternion, Euler angles (degrees, in a chosen sequence), axis–angle and
 * the 4×4 model matrix (gizmos-state.ts). Without a mouse: mode buttons and W/E/R/Q keys, nudge
 * buttons and arrow keys, and typed Euler angles ("see / set as Euler angles", slide 72).
 *
 * Deep-link state (all optional): `mode` = rotate | translate | scale, `space` = world | local,
 * `euler` = XYZ | YXZ | ZYX | xyz.
 */
import { GridHelper, Vector3, type Sprite } from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import { Quaternion, Vec3, degToRad, type EulerSequence } from '../../math';
import { createStage, placeCamera, setQuaternion } from '../../scene/stage';
import { button, checkbox, formatNumber, select } from '../../scene/controls';
import { formatNumber as printNumber } from '../../notation/print';
import { lineReadout, numbersDisclosure, quaternionReadout, readout, vectorReadout } from '../../scene/readouts';
import { createAircraft, createLabel, createLights } from '../../scene/model';
import {
  AXES,
  AXIS_COLORS,
  EULER_CHOICES,
  MODE_INFO,
  NUDGE,
  applyNudge,
  clampPosition,
  clampScale,
  gizmosState,
  identityTransform,
  keyAction,
  rotationFromEulerDeg,
  transformReadout,
  type AxisName,
  type GizmoMode,
  type Transform,
} from './state';
import { h } from '../../ui/dom';
import '../../scene/plot.css';
import './style.css';
import { defineDemo } from '../contract';
import { meta } from './meta';

/** TransformControls' handle size (1 = three.js default); a bit larger is easier to hit on a phone. */
const GIZMO_SIZE = 1.1;
/** Snap steps when snapping is on. */
const SNAP = { rotateDeg: 15, translate: 0.25, scale: 0.25 } as const;

export const { mount } = defineDemo({
  createStage,
  meta, state: gizmosState,
  layout: { viewCaptions: ['3D editor view'], classes: ['demo-gizmos'] },
  async build(ctx) {
    const layout = ctx.layout;
    let { mode, space, sequence } = ctx.state;
    let transform: Transform = identityTransform();
    let dragging = false;

    const stage = ctx.createStage({ label: 'An aircraft with a rotation, translation or scale gizmo, as in a 3D editor' });
    // The view is the control: its handles move the model and three.js's OrbitControls turn the camera
    // (dragging off the handles), as in an editor; it stays off the stage's own orbit.
    const view = stage.addView(layout.views[0]!, { fov: 40, orbit: false });
    const viewElement = layout.views[0]!;
    viewElement.append(h('span', { class: 'demo-view-chip demo-control-hint', 'aria-hidden': 'true' }, 'Drag a handle to move the model, elsewhere to turn the view'));
    placeCamera(view.camera, [3.2, 2.4, 4.2]);
    view.scene.add(...createLights());
    const grid = new GridHelper(8, 16, 0x94a3b8, 0xcbd5e1);
    grid.position.y = -1.2;
    view.scene.add(grid);
    const model = createAircraft();
    view.scene.add(model);

    // Camera orbit first, then the gizmo (three.js's example order), so a gizmo drag can turn the orbit off.
    const orbit = stage.track(new OrbitControls(view.camera, viewElement));
    orbit.enableDamping = false; // damping would need a frame loop; render on demand instead
    orbit.enablePan = false;
    orbit.minDistance = 2.5;
    orbit.maxDistance = 14;
    // The gizmo's handles for all three modes are made at once (three.js's TransformControls, 50–80 ms at
    // a phone's size): a task of their own, apart from the scene's and the panel's.
    await ctx.step();
    const gizmo = stage.track(new TransformControls(view.camera, viewElement));
    gizmo.setSize(GIZMO_SIZE);
    gizmo.attach(model);
    const gizmoHelper = gizmo.getHelper();
    view.scene.add(gizmoHelper);

    // Letters X, Y, Z beside the gizmo's handles (TransformControls draws only colours).
    const letters: Record<AxisName, Sprite> = {
      x: createLabel('X', AXIS_COLORS.x.css, 0.3),
      y: createLabel('Y', AXIS_COLORS.y.css, 0.3),
      z: createLabel('Z', AXIS_COLORS.z.css, 0.3),
    };
    view.scene.add(letters.x, letters.y, letters.z);
    await ctx.step();

    // --- panel -------------------------------------------------------------------------------------
    const modeButtons = new Map<GizmoMode, HTMLButtonElement>();
    for (const m of ['translate', 'rotate', 'scale'] as GizmoMode[]) {
      const info = MODE_INFO[m];
      const modeButton = button(`${info.label} (${info.key.toUpperCase()})`, () => setMode(m), { 'aria-keyshortcuts': info.key.toUpperCase() });
      // The key is a keyboard hint: a touch screen shows the mode's name only.
      modeButton.replaceChildren(info.label, h('span', { class: 'hint-pointer' }, ` (${info.key.toUpperCase()})`));
      modeButtons.set(m, modeButton);
    }
    const spaceToggle = checkbox('Gizmo on the model’s own axes (local) (Q)', space === 'local', (v) => {
      space = v ? 'local' : 'world';
      applyGizmoSettings();
      update();
    });
    const snapToggle = checkbox(`Snap drags to steps (${SNAP.rotateDeg}°, ${SNAP.translate} units, ${SNAP.scale} in scale)`, false, (v) => {
      gizmo.setRotationSnap(v ? degToRad(SNAP.rotateDeg) : null);
      gizmo.setTranslationSnap(v ? SNAP.translate : null);
      gizmo.setScaleSnap(v ? SNAP.scale : null);
    });
    const nudgeTitle = h('p', { class: 'demo-note' });
    const nudgeGrid = h('div', { class: 'demo-grid-buttons', role: 'group', 'aria-label': 'Nudge the model' });
    const resetButton = button('Reset (Home)', () => {
      transform = identityTransform();
      writeTransform();
      update();
    });

    const eulerSelect = select<EulerSequence>(
      'Euler angles',
      EULER_CHOICES.map((c) => ({ value: c.seq, label: c.label })),
      sequence,
      (v) => {
        sequence = v;
        update();
      },
    );
    const qReadout = quaternionReadout('q');
    const normReadout = lineReadout('|q|');
    const eulerReadout = readout('Euler', ['·', '·', '·'], { digits: 1 });
    const lockNote = h('p', { class: 'demo-note', 'aria-live': 'polite' });
    const axisAngleReadout = lineReadout('Axis–angle');
    const positionReadout = vectorReadout('Position');
    const scaleReadout = vectorReadout('Scale');
    const matrixCells = Array.from({ length: 16 }, (_, i) => h('td', { class: ['col-x', 'col-y', 'col-z', ''][i % 4] }, '0'));
    const matrix = h(
      'div',
      { class: 'demo-readout demo-readout--matrix' },
      h('span', { class: 'demo-readout-title' }, 'Matrix'),
      h(
        'table',
        { class: 'demo-matrix', 'aria-label': 'Model matrix T·R·S, 4 by 4: the columns are the rotated X, Y, Z axes times the scale, then the position' },
        h('tbody', {}, ...[0, 1, 2, 3].map((row) => h('tr', {}, ...matrixCells.slice(4 * row, 4 * row + 4)))),
      ),
    );

    // Typed Euler angles: set the rotation like an editor's inspector (slide 72).
    const eulerInputs = [0, 1, 2].map(() => h('input', { type: 'number', step: 'any', inputmode: 'decimal' }));
    const eulerLabels = eulerInputs.map((input, i) => h('label', {}, h('span', { class: 'demo-euler-letter' }, `angle ${i + 1}`), input));
    const eulerError = h('p', { class: 'demo-error', role: 'alert' });
    const eulerApply = button('Set rotation', () => {
      const values = eulerInputs.map((input) => (input.value.trim() === '' ? Number.NaN : Number(input.value)));
      try {
        transform = { ...transform, quaternion: rotationFromEulerDeg(values, sequence) };
        eulerError.textContent = '';
        writeTransform();
        update();
      } catch (error) {
        eulerError.textContent = error instanceof Error ? error.message : String(error);
      }
    });
    const eulerForm = h(
      'details',
      { class: 'demo-details' },
      h('summary', {}, 'Type Euler angles (degrees)'),
      h('div', { class: 'demo-euler-input' }, ...eulerLabels, eulerApply),
      eulerError,
    );
    for (const input of eulerInputs) {
      input.addEventListener('keydown', (event) => {
        if (event.key === 'Enter') eulerApply.click();
      });
    }

    // The rotation's readouts are hidden while translating: moving the model does not change q.
    const rotationReadouts = h(
      'div',
      { class: 'gz-rotation-readouts' },
      qReadout.element,
      normReadout.element,
      h('div', { class: 'demo-main-controls' }, eulerSelect.element),
      eulerReadout.element,
      lockNote,
      axisAngleReadout.element,
    );
    layout.readouts.append(
      h('div', { class: 'demo-main-controls' }, h('div', { class: 'demo-buttons', role: 'group', 'aria-label': 'Gizmo' }, ...modeButtons.values())),
      numbersDisclosure(rotationReadouts, positionReadout.element, scaleReadout.element, matrix),
    );
    layout.controls.append(
      h('p', { class: 'demo-legend' }, 'Colours: ', h('span', { class: 'axis-x-text' }, 'Red = X'), ', ', h('span', { class: 'axis-y-text' }, 'Green = Y'), ', ', h('span', { class: 'axis-z-text' }, 'Blue = Z'), '.'),
      spaceToggle.element,
      snapToggle.element,
      nudgeTitle,
      nudgeGrid,
      h('div', { class: 'demo-buttons' }, resetButton),
      eulerForm,
    );

    // The view: focusable, with the editor's keyboard map.
    viewElement.tabIndex = 0;
    viewElement.setAttribute('role', 'group');
    viewElement.setAttribute(
      'aria-label',
      '3D editor view. Drag a gizmo handle to edit the model, drag elsewhere to orbit. Keys: W translate, E rotate, R scale, Q world or local axes, arrows for X and Y, Page Up and Page Down for Z, plus and minus to scale, Home to reset.',
    );
    stage.listen(viewElement, 'keydown', (event) => {
      const e = event as KeyboardEvent;
      if (e.ctrlKey || e.metaKey || e.altKey) return;
      const action = keyAction(e.key);
      if (!action) return;
      e.preventDefault();
      if (action.kind === 'mode') setMode(action.mode);
      else if (action.kind === 'space') {
        space = space === 'world' ? 'local' : 'world';
        applyGizmoSettings();
        update();
      } else if (action.kind === 'reset') resetButton.click();
      else nudge(action.axis, action.sign);
    });

    // --- behaviour ---------------------------------------------------------------------------------
    function setMode(next: GizmoMode): void {
      mode = next;
      ctx.showTryFor(mode);
      applyGizmoSettings();
      buildNudgeButtons();
      update();
    }

    function applyGizmoSettings(): void {
      gizmo.setMode(mode);
      gizmo.setSpace(space);
      for (const [m, b] of modeButtons) b.setAttribute('aria-pressed', String(m === mode));
      rotationReadouts.hidden = mode === 'translate';
      spaceToggle.input.checked = space === 'local';
    }

    function nudge(axis: AxisName | 'uniform', sign: 1 | -1): void {
      transform = applyNudge(transform, mode, axis, sign, space);
      writeTransform();
      update();
    }

    function buildNudgeButtons(): void {
      const what = mode === 'rotate' ? `Turn by ${NUDGE.rotateDeg}° about` : mode === 'translate' ? `Move by ${NUDGE.translate} along` : `Scale by ×${NUDGE.scaleFactor} along`;
      const axesText = mode === 'scale' || space === 'local' ? 'the model’s own axes' : 'the world axes';
      nudgeTitle.textContent = `${what} ${axesText} (keys: ← → X, ↓ ↑ Y, Page Down/Up Z${mode === 'scale' ? ', − + all' : ''}):`;
      const rows: HTMLElement[] = [];
      const symbols = (sign: 1 | -1): string => (mode === 'scale' ? (sign > 0 ? '×' + NUDGE.scaleFactor : '÷' + NUDGE.scaleFactor) : sign > 0 ? '+' : '−');
      const label = (axis: AxisName | 'uniform', sign: 1 | -1): string => {
        const name = axis === 'uniform' ? 'uniformly' : axis.toUpperCase();
        if (mode === 'rotate' && axis !== 'uniform') return `Turn ${sign > 0 ? '+' : '−'}${NUDGE.rotateDeg}° about ${name}`;
        if (mode === 'translate' && axis !== 'uniform') return `Move ${sign > 0 ? '+' : '−'}${NUDGE.translate} along ${name}`;
        // The visible text (×1.25 / ÷1.25) starts the accessible name, as WCAG's "label in name" asks.
        return `${symbols(sign)} ${axis === 'uniform' ? 'uniformly' : `along ${name}`} (${sign > 0 ? 'grow' : 'shrink'})`;
      };
      for (const axis of [...AXES, ...(mode === 'scale' ? (['uniform'] as const) : [])]) {
        const name = axis === 'uniform' ? 'All' : axis.toUpperCase();
        rows.push(
          h('span', { class: `demo-axis-label ${axis === 'uniform' ? '' : `axis-${axis}-text`}` }, name),
          button(symbols(-1), () => nudge(axis, -1), { 'aria-label': label(axis, -1) }),
          button(symbols(1), () => nudge(axis, 1), { 'aria-label': label(axis, 1) }),
        );
      }
      nudgeGrid.replaceChildren(...rows);
    }

    /** Pushes the src/math transform onto the three.js object (three.js only draws it). */
    function writeTransform(): void {
      model.position.set(transform.position.x, transform.position.y, transform.position.z);
      setQuaternion(model, transform.quaternion);
      model.scale.set(transform.scale.x, transform.scale.y, transform.scale.z);
    }

    /** Reads what the gizmo did to the object into the src/math transform, within the demo's limits. */
    function readTransform(): void {
      const q = new Quaternion(model.quaternion.x, model.quaternion.y, model.quaternion.z, model.quaternion.w);
      transform = {
        position: clampPosition(new Vec3(model.position.x, model.position.y, model.position.z)),
        quaternion: q.normalize(),
        scale: clampScale(new Vec3(model.scale.x, model.scale.y, model.scale.z)),
      };
      // Keep the object inside the limits the readouts show (a drag can push the scale to 0 or below).
      model.position.set(transform.position.x, transform.position.y, transform.position.z);
      model.scale.set(transform.scale.x, transform.scale.y, transform.scale.z);
    }

    const tmp = new Vector3();
    /** Places the X/Y/Z letters just beyond the gizmo's handles, which keep a constant size on screen. */
    function placeLetters(): void {
      const p = transform.position;
      tmp.set(p.x, p.y, p.z);
      const distance = tmp.distanceTo(view.camera.position);
      // The same factor TransformControls uses to keep its handles a constant size on screen.
      const factor = distance * Math.min((1.9 * Math.tan((Math.PI * view.camera.fov) / 360)) / view.camera.zoom, 7) * (GIZMO_SIZE / 4);
      const local = mode === 'scale' || space === 'local';
      for (const axis of AXES) {
        const base = axis === 'x' ? new Vec3(1, 0, 0) : axis === 'y' ? new Vec3(0, 1, 0) : new Vec3(0, 0, 1);
        const dir = local ? transform.quaternion.rotate(base) : base;
        const reach = mode === 'rotate' ? 0.62 : 0.8;
        letters[axis].position.set(p.x + dir.x * factor * reach, p.y + dir.y * factor * reach, p.z + dir.z * factor * reach);
        letters[axis].scale.setScalar(factor * 0.22);
      }
    }

    function update(): void {
      const r = transformReadout(transform, sequence);
      qReadout.setQuaternion(r.quaternion);
      normReadout.set(`${formatNumber(r.norm, 4)} (unit, so a rotation)`);
      const seqLetters = sequence.split('');
      const labels = eulerReadout.element.querySelectorAll('.demo-readout-label');
      labels.forEach((el, i) => {
        el.textContent = seqLetters[i]!;
        el.parentElement!.className = `demo-readout-item axis-${seqLetters[i]!.toLowerCase()}`;
      });
      eulerReadout.element.querySelector('.demo-readout-title')!.textContent = `${sequence} (°)`;
      eulerReadout.set(r.eulerDeg.map((v) => `${formatNumber(v, 1)}°`));
      lockNote.textContent = r.gimbalLock
        ? `Gimbal lock in ${sequence}: the middle angle is at its limit, so only the sum or difference of the other two is determined.`
        : '';
      axisAngleReadout.set(`${formatNumber(r.angleDeg, 1)}° about (${formatNumber(r.axis.x, 3)}, ${formatNumber(r.axis.y, 3)}, ${formatNumber(r.axis.z, 3)})`);
      positionReadout.setVector(transform.position);
      scaleReadout.setVector(transform.scale);
      r.matrix.flat().forEach((v, i) => {
        const text = formatNumber(v, 3);
        if (matrixCells[i]!.textContent !== text) matrixCells[i]!.textContent = text;
      });
      eulerLabels.forEach((label, i) => {
        label.firstElementChild!.textContent = `${seqLetters[i]} (°)`;
      });
      if (!dragging && document.activeElement && !eulerInputs.includes(document.activeElement as HTMLInputElement)) {
        eulerInputs.forEach((input, i) => (input.value = printNumber(r.eulerDeg[i]!, { digits: 1, fixed: true, minus: 'ascii' })));
      }
      placeLetters();
      ctx.describe(
        [
          `The ${MODE_INFO[mode].label.toLowerCase()} gizmo is shown on ${mode === 'scale' || space === 'local' ? 'the model’s own axes' : 'the world axes'}.`,
          `The aircraft is at (${formatNumber(transform.position.x, 2)}, ${formatNumber(transform.position.y, 2)}, ${formatNumber(transform.position.z, 2)}),`,
          `turned by ${formatNumber(r.angleDeg, 1)}° about (${formatNumber(r.axis.x, 2)}, ${formatNumber(r.axis.y, 2)}, ${formatNumber(r.axis.z, 2)}),`,
          `q = ${r.quaternion.toString(3)}; Euler ${sequence} angles ${r.eulerDeg.map((v) => formatNumber(v, 1) + '°').join(', ')}${r.gimbalLock ? ' (gimbal lock)' : ''};`,
          `scale (${formatNumber(transform.scale.x, 2)}, ${formatNumber(transform.scale.y, 2)}, ${formatNumber(transform.scale.z, 2)}).`,
          'The editor stores the quaternion and shows Euler angles because people think in them (slide 72).',
        ].join(' '),
      );
      stage.requestRender();
    }

    gizmo.addEventListener('dragging-changed', (event) => {
      dragging = Boolean(event.value);
      orbit.enabled = !dragging;
      if (!dragging) update();
    });
    gizmo.addEventListener('objectChange', () => {
      readTransform();
      update();
    });
    gizmo.addEventListener('change', () => {
      placeLetters();
      stage.requestRender();
    });
    orbit.addEventListener('change', () => {
      placeLetters();
      stage.requestRender();
    });

    // Keep the whole scene in frame when the view changes shape (the figure stretches to the panel
    // beside it, so it can be tall and narrow): move the camera along its line to the orbit target.
    const FIT_RADIUS = 1.8;
    function fitCamera(): void {
      const aspect = viewElement.clientWidth > 0 && viewElement.clientHeight > 0 ? viewElement.clientWidth / viewElement.clientHeight : 1.3;
      const vertical = degToRad(view.camera.fov);
      const horizontal = 2 * Math.atan(Math.tan(vertical / 2) * aspect);
      const distance = Math.min(orbit.maxDistance, FIT_RADIUS / Math.sin(Math.min(vertical, horizontal) / 2));
      const offset = view.camera.position.clone().sub(orbit.target);
      view.camera.position.copy(orbit.target).add(offset.setLength(distance));
      orbit.update();
      placeLetters();
      stage.requestRender();
    }
    ctx.onResize(fitCamera, viewElement);

    applyGizmoSettings();
    buildNudgeButtons();
    writeTransform();
    // No fitCamera() here: reading the view's size would lay the page out inside the build (30 ms at a
    // phone's size); the resize callback fits the camera once the page is laid out, before the first picture.
    update();
    ctx.onDispose(() => gizmo.detach());
  },
});

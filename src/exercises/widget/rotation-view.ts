/**
 * The small 3D views of the exercise widget, drawn with the demos' shared stage (one WebGL context
 * per view, created on demand, freed by `dispose()`): the student's rotation applied to the aircraft
 * model beside the target (quaternion answers), and the model the student turns to cover a ghost of
 * the target (orientation answers). Loaded lazily with three.js, only on exercise pages that need it.
 * three.js only draws: every orientation comes from the answer language's quaternions.
 */
import { EdgesGeometry, Group, LineBasicMaterial, LineSegments, Mesh, MeshStandardMaterial, type Material, type Object3D } from 'three';
import { Quaternion } from '../../math';
import { createStage, placeCamera, setQuaternion, type Stage } from '../../scene/stage';
import { createAircraft, createAxes, createLights } from '../../scene/model';
import { attachTrackball, screenBasis } from '../../scene/trackball';
import { h } from '../../ui/dom';
import type { Q } from '../../notation';
import { ORIENTATION_KEYS_HELP, orientationKeyTurn } from './orientation-keys';

const EYE: [number, number, number] = [3.4, 2.6, 4.6];

function addModelScene(stage: Stage, element: HTMLElement, fitRadius = 1.9): { model: Group; view: ReturnType<Stage['addView']> } {
  const view = stage.addView(element, { fov: 36, fitRadius });
  placeCamera(view.camera, EYE);
  view.scene.add(...createLights(), createAxes(1.5));
  const model = createAircraft();
  view.scene.add(model);
  return { model, view };
}

/** How see-through the ghost is, and the colour of its outline. */
const GHOST_OPACITY = 0.42;
const GHOST_EDGE = 0x334155;

/**
 * A see-through copy of the aircraft for the target to match, outlined: the outline keeps the ghost
 * readable where it overlaps the solid model or is seen edge-on.
 */
function ghostOf(): Group {
  const ghost = createAircraft();
  const meshes: Mesh[] = [];
  ghost.traverse((o: Object3D) => {
    if ((o as Mesh).isMesh) meshes.push(o as Mesh);
  });
  for (const mesh of meshes) {
    const old = mesh.material as Material & { color?: { getHex(): number } };
    mesh.material = new MeshStandardMaterial({ color: old.color?.getHex() ?? 0x888888, transparent: true, opacity: GHOST_OPACITY, depthWrite: false });
    old.dispose();
    const edges = new LineSegments(new EdgesGeometry(mesh.geometry, 30), new LineBasicMaterial({ color: GHOST_EDGE, transparent: true, opacity: 0.75 }));
    mesh.add(edges);
  }
  return ghost;
}

/**
 * The orientation view draws the model (and its ghost) larger than the compare views, with the axes
 * and their letters still inside the frame: a bigger model to turn, a ghost easier to match.
 */
const ORIENTATION_MODEL_SCALE = 1.3;
const ORIENTATION_FIT_RADIUS = 1.8;

/** Your rotation beside the target. */
export interface CompareView {
  readonly element: HTMLElement;
  setStudent(q: Q | null): void;
  dispose(): void;
}

/** Creates the side-by-side view: "Your answer" and "Target". */
export function createCompareView(target: Q): CompareView {
  const mine = h('div', { class: 'demo-view' }, h('span', { class: 'demo-view-caption', 'aria-hidden': 'true' }, 'Your answer'));
  const theirs = h('div', { class: 'demo-view' }, h('span', { class: 'demo-view-caption', 'aria-hidden': 'true' }, 'Target'));
  const figure = h('div', { class: 'demo-figure exercise-figure', 'data-views': 2 }, mine, theirs);
  const stage = createStage(figure, { label: 'Your rotation applied to the aircraft (left) beside the target rotation (right)' });
  const a = addModelScene(stage, mine);
  const b = addModelScene(stage, theirs);
  setQuaternion(b.model, target);
  stage.requestRender();
  return {
    element: figure,
    setStudent(q) {
      a.model.visible = q !== null;
      if (q) setQuaternion(a.model, q);
      stage.requestRender();
    },
    dispose: () => stage.dispose(),
  };
}

/** The model the student turns, with the target as a ghost. */
export interface OrientationView {
  readonly element: HTMLElement;
  /** The view the trackball is on (focusable; arrow keys turn the model). */
  readonly control: HTMLElement;
  set(q: Q): void;
  dispose(): void;
}

/** Creates the orientation view; `onRotate` gets world-space deltas from drags and arrow keys. */
export function createOrientationView(target: Q, onRotate: (delta: Q) => void): OrientationView {
  const view = h('div', { class: 'demo-view' }, h('span', { class: 'demo-view-caption', 'aria-hidden': 'true' }, 'Drag the aircraft onto its ghost'));
  const figure = h('div', { class: 'demo-figure exercise-figure exercise-figure--orientation', 'data-views': 1 }, view);
  const stage = createStage(figure, { label: 'The aircraft you turn, and a see-through ghost showing the target orientation' });
  const { model, view: v } = addModelScene(stage, view, ORIENTATION_FIT_RADIUS);
  model.scale.setScalar(ORIENTATION_MODEL_SCALE);
  const ghost = ghostOf();
  ghost.scale.setScalar(ORIENTATION_MODEL_SCALE);
  setQuaternion(ghost, target);
  v.scene.add(ghost);
  const basis = screenBasis({ x: EYE[0], y: EYE[1], z: EYE[2] });
  // The keys turn about the world's axes, as the buttons do (orientation-keys.ts), not about the
  // screen's: registered in the capture phase, this listener runs before the trackball's own key
  // handler on the same element and keeps the keys it handles from reaching it.
  stage.listen(
    view,
    'keydown',
    (event) => {
      const e = event as KeyboardEvent;
      if (e.altKey || e.ctrlKey || e.metaKey) return;
      const delta = orientationKeyTurn(e.key, e.shiftKey);
      if (!delta) return;
      e.preventDefault();
      e.stopImmediatePropagation();
      onRotate(delta);
    },
    { capture: true },
  );
  attachTrackball(view, {
    basis: () => basis,
    label: `Aircraft to turn: drag it, or use the keys: ${ORIENTATION_KEYS_HELP}`,
    listen: (target, type, handler) => stage.listen(target, type, handler),
    onRotate: (delta: Quaternion) => onRotate({ x: delta.x, y: delta.y, z: delta.z, w: delta.w }),
  });
  stage.requestRender();
  return {
    element: figure,
    control: view,
    set(q) {
      setQuaternion(model, q);
      stage.requestRender();
    },
    dispose: () => stage.dispose(),
  };
}

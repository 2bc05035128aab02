/**
 * The playground's 3D view: the aircraft in the current rotation, with its local X, Y, Z axes (the
 * columns of the rotation matrix, slide 66) drawn red, green, blue with letters, faint world axes
 * behind it, and a trackball: drag or arrow keys turn the rotation (the delta comes from `src/math`
 * via shared/trackball.ts). three.js only draws the quaternion it is given.
 */
import { Group, type Material, type Mesh } from 'three';
import type { Quaternion } from '../../math';
import { createAircraft, createAxes, createLights } from '../../scene/model';
import { attachTrackball, screenBasis } from '../../scene/trackball';
import { placeCamera, setQuaternion, type Stage, type StageOptions } from '../../scene/stage';

const CAMERA: [number, number, number] = [3.4, 2.5, 4.6];

/** The view's handle. */
export interface PlaygroundView {
  readonly stage: Stage;
  /** Draws the rotation q (and records it on the figure as `data-model-quaternion` for tests). */
  show(q: Quaternion): void;
  dispose(): void;
}

/**
 * Creates the view drawing into `viewElement` on a stage from `createStage` (the demo context's, which
 * draws into the layout's figure and takes the WebGL context prepared while the code loaded);
 * `onRotate` receives the trackball's world-space delta quaternions.
 */
export function createPlaygroundView(createStage: (options: StageOptions) => Stage, viewElement: HTMLElement, onRotate: (delta: Quaternion) => void): PlaygroundView {
  const stage = createStage({ label: 'The aircraft in the current rotation, with its local X (red), Y (green) and Z (blue) axes' });
  const view = stage.addView(viewElement, { fitRadius: 2.1 });
  placeCamera(view.camera, CAMERA);

  const world = createAxes(1.05, { letters: false });
  // Faint world axes: the fixed frame the local axes are measured in.
  world.traverse((o) => {
    const material = (o as Mesh).material as Material | undefined;
    if (material) {
      material.transparent = true;
      material.opacity = 0.28;
    }
  });

  const model = new Group();
  model.name = 'playground-model';
  const aircraft = createAircraft();
  // The shared aircraft faces +Z (glTF's asset convention); this page's pilot looks along −Z (the
  // camera convention that the Unity and Unreal conversions assume), so the drawing is turned once.
  aircraft.rotation.y = Math.PI;
  model.add(aircraft, createAxes(1.6));
  view.scene.add(...createLights(), world, model);

  const basis = screenBasis({ x: CAMERA[0], y: CAMERA[1], z: CAMERA[2] });
  attachTrackball(viewElement, {
    label: 'The rotated aircraft: drag, or use the arrow keys, to turn it; every field follows',
    hint: 'Drag to turn the aircraft',
    basis: () => basis,
    listen: (target, type, handler) => stage.listen(target, type, handler),
    onRotate,
  });

  return {
    stage,
    show(q) {
      setQuaternion(model, q);
      stage.root.dataset.modelQuaternion = [model.quaternion.x, model.quaternion.y, model.quaternion.z, model.quaternion.w].map((v) => v.toFixed(6)).join(',');
      stage.requestRender();
    },
    dispose() {
      stage.dispose();
    },
  };
}

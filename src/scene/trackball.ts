/**
 * Trackball drag → rotation, computed with `src/math` (three.js only draws the result).
 * Dragging by (dx, dy) pixels turns the object about the screen axis perpendicular to the drag, by
 * 180° per view height, like Blender's and three.js's TrackballControls. Arrow keys turn by 5°
 * (15° with Shift), so the drag also works from the keyboard.
 */
import { Quaternion, Vec3, type Vec3Like } from '../math';
import { leaveOrbit } from './orbit';
import { h } from '../ui/dom';

/** The camera's right and up directions in world space (what a screen drag maps to). */
export interface ScreenBasis {
  readonly right: Vec3;
  readonly up: Vec3;
}

/** The screen basis of a camera at `position` looking at `target` with +Y up (DESIGN.md). */
export function screenBasis(position: Vec3Like, target: Vec3Like = { x: 0, y: 0, z: 0 }): ScreenBasis {
  const forward = Vec3.from(target).sub(position).normalize();
  const right = forward.cross({ x: 0, y: 1, z: 0 }).normalize();
  const up = right.cross(forward);
  return { right, up };
}

/**
 * The world-space rotation for a drag of (dx, dy) pixels (y grows downwards, as in the DOM) in a view
 * `heightPx` tall. Identity for no movement. Apply as `delta.mul(current)` (a world-space turn).
 */
export function trackballDelta(dx: number, dy: number, heightPx: number, basis: ScreenBasis): Quaternion {
  const distance = Math.hypot(dx, dy);
  if (!(distance > 0) || !(heightPx > 0)) return Quaternion.identity();
  // Dragging right turns about screen-up; dragging down turns about screen-right (the near side moves with the pointer).
  const axis = basis.up.scale(dx).add(basis.right.scale(dy));
  return Quaternion.fromAxisAngle(axis, (Math.PI * distance) / heightPx);
}

/** The rotation an arrow key asks for (5°, 15° with Shift), or null for other keys. */
export function trackballKey(key: string, shift: boolean, basis: ScreenBasis): Quaternion | null {
  const step = ((shift ? 15 : 5) * Math.PI) / 180;
  switch (key) {
    case 'ArrowLeft':
      return Quaternion.fromAxisAngle(basis.up, -step);
    case 'ArrowRight':
      return Quaternion.fromAxisAngle(basis.up, step);
    case 'ArrowUp':
      return Quaternion.fromAxisAngle(basis.right, -step);
    case 'ArrowDown':
      return Quaternion.fromAxisAngle(basis.right, step);
    default:
      return null;
  }
}

/** Options of `attachTrackball`. */
export interface TrackballOptions {
  /** The camera's screen basis (recomputed by the caller if the camera moves). */
  readonly basis: () => ScreenBasis;
  /** Called with each world-space delta; the demo composes it with its state and re-renders. */
  readonly onRotate: (delta: Quaternion) => void;
  /** Accessible name of the draggable view, e.g. "Quaternion-controlled aircraft: drag or use arrow keys". */
  readonly label: string;
  /** Adds listeners that the caller's stage removes on dispose. */
  readonly listen: (target: HTMLElement, type: string, handler: (event: Event) => void) => void;
  /**
   * Words shown over the view, e.g. "Drag to turn the aircraft": dragging this view turns the object,
   * unlike the other 3D views, where a drag turns the camera. None where the caption says it already.
   */
  readonly hint?: string;
}

/**
 * Makes `element` a trackball: pointer drag (mouse, pen, touch) and arrow keys rotate. The element
 * becomes focusable with role "application"-free semantics: a labelled group with tabindex 0. The
 * view leaves the stage's orbit (orbit.ts): its camera stays where the demo put it.
 */
export function attachTrackball(element: HTMLElement, options: TrackballOptions): void {
  // Dragging this view turns the object, not the camera: it is a control, off the stage's orbit.
  leaveOrbit(element);
  element.tabIndex = 0;
  element.dataset.drag = 'trackball';
  element.setAttribute('role', 'group');
  element.setAttribute('aria-label', options.label);
  // The accessible name says it; the words are for the eye (placed by CSS, avoided by the labels).
  if (options.hint) element.append(h('span', { class: 'demo-view-chip demo-control-hint', 'aria-hidden': 'true' }, options.hint));
  let last: { x: number; y: number; id: number } | null = null;
  // The element's height, read when a drag starts: read on every move, it forced a layout whenever the
  // page had changed since the last frame (the demos write their readouts on each move).
  let height = 0;
  options.listen(element, 'pointerdown', (event) => {
    const e = event as PointerEvent;
    if (e.button !== 0) return;
    last = { x: e.clientX, y: e.clientY, id: e.pointerId };
    height = element.clientHeight;
    element.setPointerCapture?.(e.pointerId);
    e.preventDefault();
    element.focus({ preventScroll: true });
  });
  options.listen(element, 'pointermove', (event) => {
    const e = event as PointerEvent;
    if (!last || e.pointerId !== last.id) return;
    const delta = trackballDelta(e.clientX - last.x, e.clientY - last.y, height, options.basis());
    last = { x: e.clientX, y: e.clientY, id: e.pointerId };
    options.onRotate(delta);
  });
  const end = (event: Event): void => {
    const e = event as PointerEvent;
    if (last && e.pointerId === last.id) last = null;
  };
  options.listen(element, 'pointerup', end);
  options.listen(element, 'pointercancel', end);
  options.listen(element, 'keydown', (event) => {
    const e = event as KeyboardEvent;
    const delta = trackballKey(e.key, e.shiftKey, options.basis());
    if (!delta) return;
    e.preventDefault();
    options.onRotate(delta);
  });
}

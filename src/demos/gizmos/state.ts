/**
 * The state of the `gizmos` demo (slides 69–71) as pure functions: the model's transform
 * (translation, rotation quaternion, scale), the keyboard nudges that edit it without a mouse, and
 * the readouts (quaternion, Euler angles in degrees, matrix), all computed with src/math. The gizmo
 * (three.js's TransformControls) edits a three.js object; `fromThree`-style conversion into a
 * `Transform` happens in `gizmos.ts`, and everything shown is computed here.
 *
 * @module
 */
import { AXIS_COLOR } from '../../ui/palette';
import { Mat3, Quaternion, Vec3, degToRad, radToDeg, type EulerSequence, type QuaternionLike, type Vec3Like } from '../../math';
import { readChoice } from '../link-values';
import type { DemoStateModule, ParsedState } from '../types';

/** The three gizmos of slides 69–71. */
export const GIZMO_MODES = ['rotate', 'translate', 'scale'] as const;

/** One of `GIZMO_MODES`. */
export type GizmoMode = (typeof GIZMO_MODES)[number];

/** Button labels and keyboard shortcuts of the modes (W/E/R, as Unity, Blender-like editors and three.js's example). */
export const MODE_INFO: Readonly<Record<GizmoMode, { label: string; key: string }>> = {
  translate: { label: 'Translate', key: 'w' },
  rotate: { label: 'Rotate', key: 'e' },
  scale: { label: 'Scale', key: 'r' },
};

/** An axis letter. Colours follow the slides' convention: Red = X, Green = Y, Blue = Z. */
export type AxisName = 'x' | 'y' | 'z';

/** The axes in order. */
export const AXES: readonly AxisName[] = ['x', 'y', 'z'];

/** The axis colours (Red = X, Green = Y, Blue = Z), as CSS hex and three.js numbers. */
export const AXIS_COLORS: Readonly<Record<AxisName, { css: string; hex: number }>> = AXIS_COLOR;

/** The world or the model's own axes: the gizmo's "space" (three.js TransformControls `space`). */
export type Space = 'world' | 'local';

/** The model's transform: p' = position + R(q)·(scale ⊙ p). */
export interface Transform {
  readonly position: Vec3;
  readonly quaternion: Quaternion;
  readonly scale: Vec3;
}

/** The starting transform: at the origin, unrotated, unit scale. */
export function identityTransform(): Transform {
  return { position: new Vec3(0, 0, 0), quaternion: Quaternion.identity(), scale: new Vec3(1, 1, 1) };
}

/** Scale factors are kept in this range so the model never vanishes or mirrors (a gizmo drag can reach 0). */
export const MIN_SCALE = 0.1;
/** Upper limit of a scale factor. */
export const MAX_SCALE = 5;
/** Translations are kept within this distance of the origin per axis, so the model stays in view. */
export const MAX_OFFSET = 3;

/** The unit vector of an axis. */
export function axisVector(axis: AxisName): Vec3 {
  return axis === 'x' ? new Vec3(1, 0, 0) : axis === 'y' ? new Vec3(0, 1, 0) : new Vec3(0, 0, 1);
}

function checkAxis(axis: string, where: string): asserts axis is AxisName {
  if (axis !== 'x' && axis !== 'y' && axis !== 'z') throw new RangeError(`${where}: axis must be 'x', 'y' or 'z', got ${JSON.stringify(axis)}`);
}

function checkFinite(v: number, what: string, where: string): void {
  if (!Number.isFinite(v)) throw new RangeError(`${where}: ${what} must be a finite number, got ${v}`);
}

/**
 * The rotation turned further by `angleRad` about `axis`: about the world axis the new rotation is
 * r·q (applied after q, slide 54), about the model's own axis it is q·r (applied first, in the
 * model's frame). The result is renormalized so that many nudges do not drift off unit length.
 */
export function nudgeRotation(q: QuaternionLike, axis: AxisName, angleRad: number, space: Space): Quaternion {
  checkAxis(axis, 'nudgeRotation');
  checkFinite(angleRad, 'the angle', 'nudgeRotation');
  const r = Quaternion.fromAxisAngle(axisVector(axis), angleRad);
  const qq = Quaternion.from(q);
  return (space === 'world' ? r.mul(qq) : qq.mul(r)).normalize();
}

/** The position moved by `delta` along the world axis or the model's own (rotated) axis, clamped to ±`MAX_OFFSET`. */
export function nudgeTranslation(p: Vec3Like, axis: AxisName, delta: number, space: Space, q: QuaternionLike): Vec3 {
  checkAxis(axis, 'nudgeTranslation');
  checkFinite(delta, 'the distance', 'nudgeTranslation');
  const dir = space === 'world' ? axisVector(axis) : Quaternion.from(q).normalize().rotate(axisVector(axis));
  return clampPosition(Vec3.from(p).add(dir.scale(delta)));
}

/** Each coordinate clamped to ±`MAX_OFFSET`. */
export function clampPosition(p: Vec3Like): Vec3 {
  const c = (v: number): number => Math.min(MAX_OFFSET, Math.max(-MAX_OFFSET, v));
  return new Vec3(c(p.x), c(p.y), c(p.z));
}

/**
 * The scale multiplied by `factor` along one of the model's axes or all three (`'uniform'`, the
 * middle handle of slide 71), each factor clamped to [`MIN_SCALE`, `MAX_SCALE`].
 */
export function nudgeScale(s: Vec3Like, axis: AxisName | 'uniform', factor: number): Vec3 {
  if (axis !== 'uniform') checkAxis(axis, 'nudgeScale');
  if (!(factor > 0 && Number.isFinite(factor))) throw new RangeError(`nudgeScale: the factor must be a positive finite number, got ${factor}`);
  const k = (a: AxisName): number => (axis === 'uniform' || axis === a ? factor : 1);
  return clampScale(new Vec3(s.x * k('x'), s.y * k('y'), s.z * k('z')));
}

/** Each factor clamped to [`MIN_SCALE`, `MAX_SCALE`] (a NaN becomes 1). */
export function clampScale(s: Vec3Like): Vec3 {
  const c = (v: number): number => (Number.isNaN(v) ? 1 : Math.min(MAX_SCALE, Math.max(MIN_SCALE, v)));
  return new Vec3(c(s.x), c(s.y), c(s.z));
}

/** Euler sequences the readout offers, with the words that say what each means. */
export const EULER_CHOICES: readonly { seq: EulerSequence; label: string }[] = [
  { seq: 'XYZ', label: 'XYZ intrinsic (three.js default)' },
  { seq: 'YXZ', label: 'YXZ intrinsic (yaw, pitch, roll)' },
  { seq: 'ZYX', label: 'ZYX intrinsic' },
  { seq: 'xyz', label: 'xyz extrinsic' },
];

/** What the readouts show for a transform. */
export interface TransformReadout {
  /** The rotation quaternion, as stored (its sign is whatever the editing produced; −q is the same rotation). */
  readonly quaternion: Quaternion;
  /** |q|, which the gizmo keeps at 1. */
  readonly norm: number;
  /** Euler angles in degrees in the order of `sequence`'s letters. */
  readonly eulerDeg: [number, number, number];
  readonly sequence: EulerSequence;
  readonly gimbalLock: boolean;
  /** Axis–angle of the rotation: unit axis and angle in degrees in [0, 180]. */
  readonly axis: Vec3;
  readonly angleDeg: number;
  /** The 3×3 rotation matrix R(q) (columns = the model's rotated axes, slide 66). */
  readonly rotation: Mat3;
  /** The 4×4 model matrix [R·S | t; 0 0 0 1], row by row. */
  readonly matrix: number[][];
}

/** The readouts of `transform`, all from src/math; Euler angles in `sequence` (degrees). */
export function transformReadout(transform: Transform, sequence: EulerSequence): TransformReadout {
  const q = transform.quaternion;
  const norm = q.norm();
  const unit = q.normalize();
  const euler = unit.toEuler(sequence);
  const { axis, angle } = unit.toAxisAngle();
  const rotation = unit.toMatrix3();
  return {
    quaternion: q,
    norm,
    // `+ 0` turns −0 into 0, so the readout never shows "−0".
    eulerDeg: [radToDeg(euler.angles[0]) + 0, radToDeg(euler.angles[1]) + 0, radToDeg(euler.angles[2]) + 0],
    sequence,
    gimbalLock: euler.gimbalLock,
    axis,
    angleDeg: radToDeg(angle),
    rotation,
    matrix: modelMatrix(transform),
  };
}

/** The 4×4 model matrix [R(q)·diag(s) | t; 0 0 0 1] of a transform, row by row (three.js `compose` order: T·R·S). */
export function modelMatrix(transform: Transform): number[][] {
  const r = transform.quaternion.normalize().toMatrix3();
  const s = transform.scale, p = transform.position;
  const rows: number[][] = [];
  for (let i = 0; i < 3; i++) rows.push([r.get(i, 0) * s.x, r.get(i, 1) * s.y, r.get(i, 2) * s.z, [p.x, p.y, p.z][i]]);
  rows.push([0, 0, 0, 1]);
  return rows;
}

/**
 * The rotation given by Euler angles typed in degrees (the inspector's "see / set as Euler angles",
 * slide 72). `RangeError` naming the field when one is not a finite number.
 */
export function rotationFromEulerDeg(anglesDeg: readonly number[], sequence: EulerSequence): Quaternion {
  if (anglesDeg.length !== 3) throw new RangeError(`rotationFromEulerDeg: expected three angles, got ${anglesDeg.length}`);
  anglesDeg.forEach((v, i) => {
    if (!Number.isFinite(v)) throw new RangeError(`The ${['first', 'second', 'third'][i]} Euler angle (${sequence[i]}) must be a number of degrees`);
  });
  return Quaternion.fromEuler(anglesDeg.map(degToRad), sequence);
}


/** What a key pressed on the 3D view asks for (see `keyAction`). */
export type KeyAction =
  | { readonly kind: 'mode'; readonly mode: GizmoMode }
  | { readonly kind: 'space' }
  | { readonly kind: 'nudge'; readonly axis: AxisName | 'uniform'; readonly sign: 1 | -1 }
  | { readonly kind: 'reset' };

/**
 * The editor's keyboard map, so the gizmos work without a mouse: W / E / R pick translate / rotate /
 * scale (as in Unity and three.js's TransformControls example), Q toggles world / local axes,
 * ←/→ act on X, ↓/↑ on Y, Page Down/Page Up on Z (rotate: turn about that axis; translate: move
 * along it; scale: shrink/grow along it), − / + scale uniformly, Home resets. Other keys: null.
 */
export function keyAction(key: string): KeyAction | null {
  switch (key) {
    case 'w':
    case 'W':
      return { kind: 'mode', mode: 'translate' };
    case 'e':
    case 'E':
      return { kind: 'mode', mode: 'rotate' };
    case 'r':
    case 'R':
      return { kind: 'mode', mode: 'scale' };
    case 'q':
    case 'Q':
      return { kind: 'space' };
    case 'ArrowLeft':
      return { kind: 'nudge', axis: 'x', sign: -1 };
    case 'ArrowRight':
      return { kind: 'nudge', axis: 'x', sign: 1 };
    case 'ArrowDown':
      return { kind: 'nudge', axis: 'y', sign: -1 };
    case 'ArrowUp':
      return { kind: 'nudge', axis: 'y', sign: 1 };
    case 'PageDown':
      return { kind: 'nudge', axis: 'z', sign: -1 };
    case 'PageUp':
      return { kind: 'nudge', axis: 'z', sign: 1 };
    case '-':
    case '_':
      return { kind: 'nudge', axis: 'uniform', sign: -1 };
    case '+':
    case '=':
      return { kind: 'nudge', axis: 'uniform', sign: 1 };
    case 'Home':
      return { kind: 'reset' };
    default:
      return null;
  }
}

/** Step sizes of one nudge: degrees for rotation, scene units for translation, a factor for scale. */
export const NUDGE = { rotateDeg: 15, translate: 0.25, scaleFactor: 1.25 } as const;

/**
 * Applies one nudge to a transform in the given gizmo mode: rotate about / translate along / scale
 * along `axis` by one step in direction `sign`. Uniform nudges scale in every mode (the middle handle
 * of slide 71); in rotate and translate mode they scale too, so + / − always mean "bigger / smaller".
 */
export function applyNudge(transform: Transform, mode: GizmoMode, axis: AxisName | 'uniform', sign: 1 | -1, space: Space): Transform {
  if (axis === 'uniform' || mode === 'scale') {
    return { ...transform, scale: nudgeScale(transform.scale, axis, sign > 0 ? NUDGE.scaleFactor : 1 / NUDGE.scaleFactor) };
  }
  if (mode === 'rotate') {
    return { ...transform, quaternion: nudgeRotation(transform.quaternion, axis, sign * degToRad(NUDGE.rotateDeg), space) };
  }
  return { ...transform, position: nudgeTranslation(transform.position, axis, sign * NUDGE.translate, space, transform.quaternion) };
}

/** What a deep link can set: the gizmo's mode and space, and the sequence of the Euler readout. */
export interface GizmosState {
  readonly mode: GizmoMode;
  readonly space: Space;
  readonly sequence: EulerSequence;
}

/** Rotate, in world space, Euler angles XYZ. */
export function defaultGizmosState(): GizmosState {
  return { mode: 'rotate', space: 'world', sequence: 'XYZ' };
}

/** Reads `mode` (rotate | translate | scale), `space` (world | local), `euler` (one of EULER_CHOICES). */
export function parseGizmosState(query: Readonly<Record<string, string>>): ParsedState<GizmosState> {
  const problems: string[] = [];
  const defaults = defaultGizmosState();
  const state: GizmosState = {
    mode: readChoice(query, 'mode', GIZMO_MODES, problems) ?? defaults.mode,
    space: readChoice(query, 'space', ['world', 'local'] as const, problems) ?? defaults.space,
    sequence: readChoice(query, 'euler', EULER_CHOICES.map((c) => c.seq), problems) ?? defaults.sequence,
  };
  return { state, problems };
}

/** The deep-link contract of the demo: defaults and reader. */
export const gizmosState: DemoStateModule<GizmosState> = { defaults: defaultGizmosState, parse: parseGizmosState };

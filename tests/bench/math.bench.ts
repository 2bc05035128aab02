// `npm run bench`: src/math against gl-matrix and three.js on the same inputs.
// Each iteration runs the operation on N different inputs and sums one output component into a
// sink, the same for every library, so nothing can be optimized away and the work is identical.
// Peers use their fastest idiomatic form (write into a preallocated output); this module is
// measured both in its value style (a new object per call, the API the lecture uses) and with its
// *Into twins. The ratio table is printed by the last bench ("summary").
import { mat3, quat, vec3 } from 'gl-matrix';
import * as THREE from 'three';
import { bench, describe } from 'vitest';
import { Mat3, mulberry32, Quaternion as QuaternionImport, slerp as slerpImport, slerpInto as slerpIntoImport, Vec3, type EulerAngles } from '../../src/math';
import { N as N_IMPORT, printSummary, track } from './math-ratios';

// Every library function called in a loop is read once into a local const: Vitest's module runner
// reaches imports through getters, and that cost (tens of ns per access) is not the library's.
type Quaternion = QuaternionImport;
const Quaternion = QuaternionImport;
const slerp = slerpImport;
const slerpInto = slerpIntoImport;
// N too: every loop below tests k < N, and through the getter that test cost ~13 ns per input, the
// same for every library, which hid most of the differences between them (all ratios near 1).
const N = N_IMPORT;
const glQuatMultiply = quat.multiply, glTransformQuat = vec3.transformQuat, glSlerp = quat.slerp;
const glNormalize = quat.normalize, glSetAxisAngle = quat.setAxisAngle, glFromQuat = mat3.fromQuat, glFromEuler = quat.fromEuler;

// ---- the same inputs for everyone (deterministic) ----
const rand = mulberry32(20260101);
const range = (n: number) => Array.from({ length: n }, (_, k) => k);

const QA = range(N).map(() => Quaternion.random(rand));
const QB = range(N).map(() => Quaternion.random(rand));
const QS = range(N).map((k) => QA[k].scale(0.5 + 2 * rand())); // not unit, for normalize
const V = range(N).map(() => new Vec3(rand() * 20 - 10, rand() * 20 - 10, rand() * 20 - 10));
// Unit axes built the same way for every library (three.js and gl-matrix require unit axes).
const AXES = range(N).map(() => Vec3.from(new Vec3(rand() * 2 - 1, rand() * 2 - 1, rand() * 2 - 1).normalize()));
const ANG = range(N).map(() => (rand() * 2 - 1) * Math.PI);
const EUL: EulerAngles[] = range(N).map(() => [(rand() * 2 - 1) * Math.PI, (rand() - 0.5) * Math.PI, (rand() * 2 - 1) * Math.PI]);
const T = range(N).map(() => rand());

const tq = (q: Quaternion) => new THREE.Quaternion(q.x, q.y, q.z, q.w);
const TA = QA.map(tq), TB = QB.map(tq), TS = QS.map(tq);
const TV = V.map((v) => new THREE.Vector3(v.x, v.y, v.z));
const TAX = AXES.map((v) => new THREE.Vector3(v.x, v.y, v.z));
const TEUL = EUL.map(([a, b, c]) => new THREE.Euler(a, b, c, 'XYZ'));

const gq = (q: Quaternion) => quat.fromValues(q.x, q.y, q.z, q.w);
const GA = QA.map(gq), GB = QB.map(gq), GS = QS.map(gq);
const GV = V.map((v) => vec3.fromValues(v.x, v.y, v.z));
const GAX = AXES.map((v) => vec3.fromValues(v.x, v.y, v.z));
const DEG = 180 / Math.PI;
const GEUL = EUL.map(([a, b, c]) => [a * DEG, b * DEG, c * DEG] as const);

// ---- the libraries must agree, so that they do the same work (gl-matrix stores float32) ----
function agree(what: string, ours: ArrayLike<number>, theirs: ArrayLike<number>, eps = 1e-5): void {
  for (let k = 0; k < ours.length; k++) {
    if (!(Math.abs(ours[k] - theirs[k]) <= eps)) throw new Error(`bench inputs disagree on ${what}: ${Array.from(ours)} vs ${Array.from(theirs)}`);
  }
}
{
  const tqa = (q: THREE.Quaternion) => [q.x, q.y, q.z, q.w];
  const k = 7;
  const m4 = new THREE.Matrix4().makeRotationFromQuaternion(TA[k]).elements;
  agree('multiply', QA[k].mul(QB[k]).toArray(), tqa(new THREE.Quaternion().multiplyQuaternions(TA[k], TB[k])));
  agree('multiply', QA[k].mul(QB[k]).toArray(), quat.multiply(quat.create(), GA[k], GB[k]));
  agree('rotate', QA[k].rotate(V[k]).toArray(), TV[k].clone().applyQuaternion(TA[k]).toArray(), 1e-4);
  agree('rotate', QA[k].rotate(V[k]).toArray(), vec3.transformQuat(vec3.create(), GV[k], GA[k]), 1e-4);
  agree('slerp', slerp(QA[k], QB[k], T[k]).toArray(), tqa(new THREE.Quaternion().slerpQuaternions(TA[k], TB[k], T[k])));
  agree('slerp', slerp(QA[k], QB[k], T[k]).toArray(), quat.slerp(quat.create(), GA[k], GB[k], T[k]));
  agree('normalize', QS[k].normalize().toArray(), tqa(TS[k].clone().normalize()));
  agree('normalize', QS[k].normalize().toArray(), quat.normalize(quat.create(), GS[k]));
  agree('fromAxisAngle', Quaternion.fromAxisAngle(AXES[k], ANG[k]).toArray(), tqa(new THREE.Quaternion().setFromAxisAngle(TAX[k], ANG[k])));
  agree('fromAxisAngle', Quaternion.fromAxisAngle(AXES[k], ANG[k]).toArray(), quat.setAxisAngle(quat.create(), GAX[k], ANG[k]));
  const m = QA[k].toMatrix3();
  agree('toMatrix3', m.toArray(), [m4[0], m4[1], m4[2], m4[4], m4[5], m4[6], m4[8], m4[9], m4[10]]);
  agree('toMatrix3', m.toArray(), mat3.fromQuat(mat3.create(), GA[k]));
  agree('fromEuler', Quaternion.fromEuler(EUL[k], 'XYZ').toArray(), tqa(new THREE.Quaternion().setFromEuler(TEUL[k])));
  agree('fromEuler', Quaternion.fromEuler(EUL[k], 'XYZ').toArray(), quat.fromEuler(quat.create(), GEUL[k][0], GEUL[k][1], GEUL[k][2], 'xyz'));
}

// Module-level sink: the sums of every output component are stored, so no engine can drop any of the work.
export let sink = 0;
const sumQ = (q: { x: number; y: number; z: number; w: number }): number => q.x + q.y + q.z + q.w;
const sumV = (v: { x: number; y: number; z: number }): number => v.x + v.y + v.z;
const sum4 = (a: ArrayLike<number>): number => a[0] + a[1] + a[2] + a[3];
const sum3 = (a: ArrayLike<number>): number => a[0] + a[1] + a[2];
const sum9 = (a: ArrayLike<number>): number => a[0] + a[1] + a[2] + a[3] + a[4] + a[5] + a[6] + a[7] + a[8];
const sumM = (m: Mat3): number => m.xx + m.xy + m.xz + m.yx + m.yy + m.yz + m.zx + m.zy + m.zz;
const sumM4 = (e: ArrayLike<number>): number => e[0] + e[1] + e[2] + e[4] + e[5] + e[6] + e[8] + e[9] + e[10];

const qOut = new Quaternion(), vOut = new Vec3(), mOut = new Mat3();
const tqOut = new THREE.Quaternion(), tvOut = new THREE.Vector3(), tmOut = new THREE.Matrix4();
const gqOut = quat.create(), gvOut = vec3.create(), gmOut = mat3.create();

describe('multiply (Hamilton product a·b)', () => {
  bench('this module: a.mul(b)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumQ(QA[k].mul(QB[k]));
    sink += s;
  }, track('multiply', 'value'));
  bench('this module: Quaternion.mulInto(out, a, b)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumQ(Quaternion.mulInto(qOut, QA[k], QB[k]));
    sink += s;
  }, track('multiply', 'into'));
  bench('three.js: out.multiplyQuaternions(a, b)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumQ(tqOut.multiplyQuaternions(TA[k], TB[k]));
    sink += s;
  }, track('multiply', 'three'));
  bench('gl-matrix: quat.multiply(out, a, b)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sum4(glQuatMultiply(gqOut, GA[k], GB[k]));
    sink += s;
  }, track('multiply', 'gl'));
});

describe('rotate a vector (q v q̄)', () => {
  bench('this module: q.rotate(v)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumV(QA[k].rotate(V[k]));
    sink += s;
  }, track('rotate vector', 'value'));
  bench('this module: Quaternion.rotateInto(out, q, v)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumV(Quaternion.rotateInto(vOut, QA[k], V[k]));
    sink += s;
  }, track('rotate vector', 'into'));
  bench('three.js: out.copy(v).applyQuaternion(q)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumV(tvOut.copy(TV[k]).applyQuaternion(TA[k]));
    sink += s;
  }, track('rotate vector', 'three'));
  bench('gl-matrix: vec3.transformQuat(out, v, q)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sum3(glTransformQuat(gvOut, GV[k], GA[k]));
    sink += s;
  }, track('rotate vector', 'gl'));
});

describe('slerp', () => {
  bench('this module: slerp(a, b, t)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumQ(slerp(QA[k], QB[k], T[k]));
    sink += s;
  }, track('slerp', 'value'));
  bench('this module: slerpInto(out, a, b, t)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumQ(slerpInto(qOut, QA[k], QB[k], T[k]));
    sink += s;
  }, track('slerp', 'into'));
  bench('three.js: out.slerpQuaternions(a, b, t)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumQ(tqOut.slerpQuaternions(TA[k], TB[k], T[k]));
    sink += s;
  }, track('slerp', 'three'));
  bench('gl-matrix: quat.slerp(out, a, b, t)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sum4(glSlerp(gqOut, GA[k], GB[k], T[k]));
    sink += s;
  }, track('slerp', 'gl'));
});

describe('normalize', () => {
  bench('this module: q.normalize()', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumQ(QS[k].normalize());
    sink += s;
  }, track('normalize', 'value'));
  bench('this module: Quaternion.normalizeInto(out, q)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumQ(Quaternion.normalizeInto(qOut, QS[k]));
    sink += s;
  }, track('normalize', 'into'));
  bench('three.js: out.copy(q).normalize()', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumQ(tqOut.copy(TS[k]).normalize());
    sink += s;
  }, track('normalize', 'three'));
  bench('gl-matrix: quat.normalize(out, q)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sum4(glNormalize(gqOut, GS[k]));
    sink += s;
  }, track('normalize', 'gl'));
});

describe('fromAxisAngle', () => {
  bench('this module: Quaternion.fromAxisAngle(axis, angle)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumQ(Quaternion.fromAxisAngle(AXES[k], ANG[k]));
    sink += s;
  }, track('fromAxisAngle', 'value'));
  bench('this module: Quaternion.fromAxisAngleInto(out, axis, angle)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumQ(Quaternion.fromAxisAngleInto(qOut, AXES[k], ANG[k]));
    sink += s;
  }, track('fromAxisAngle', 'into'));
  bench('three.js: out.setFromAxisAngle(axis, angle)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumQ(tqOut.setFromAxisAngle(TAX[k], ANG[k]));
    sink += s;
  }, track('fromAxisAngle', 'three'));
  bench('gl-matrix: quat.setAxisAngle(out, axis, angle)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sum4(glSetAxisAngle(gqOut, GAX[k], ANG[k]));
    sink += s;
  }, track('fromAxisAngle', 'gl'));
});

describe('toMatrix3', () => {
  bench('this module: q.toMatrix3()', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumM(QA[k].toMatrix3());
    sink += s;
  }, track('toMatrix3', 'value'));
  bench('this module: Quaternion.toMatrix3Into(out, q)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumM(Quaternion.toMatrix3Into(mOut, QA[k]));
    sink += s;
  }, track('toMatrix3', 'into'));
  bench('three.js: out.makeRotationFromQuaternion(q) (Matrix4; three has no Matrix3 version)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumM4(tmOut.makeRotationFromQuaternion(TA[k]).elements);
    sink += s;
  }, track('toMatrix3', 'three'));
  bench('gl-matrix: mat3.fromQuat(out, q)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sum9(glFromQuat(gmOut, GA[k]));
    sink += s;
  }, track('toMatrix3', 'gl'));
});

describe("fromEuler ('XYZ')", () => {
  bench("this module: Quaternion.fromEuler(angles, 'XYZ')", () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumQ(Quaternion.fromEuler(EUL[k], 'XYZ'));
    sink += s;
  }, track('fromEuler', 'value'));
  bench("this module: Quaternion.fromEulerInto(out, angles, 'XYZ')", () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumQ(Quaternion.fromEulerInto(qOut, EUL[k], 'XYZ'));
    sink += s;
  }, track('fromEuler', 'into'));
  bench('three.js: out.setFromEuler(euler)', () => {
    let s = 0;
    for (let k = 0; k < N; k++) s += sumQ(tqOut.setFromEuler(TEUL[k]));
    sink += s;
  }, track('fromEuler', 'three'));
  bench("gl-matrix: quat.fromEuler(out, xDeg, yDeg, zDeg, 'xyz')", () => {
    let s = 0;
    for (let k = 0; k < N; k++) {
      const e = GEUL[k];
      s += sum4(glFromEuler(gqOut, e[0], e[1], e[2], 'xyz'));
    }
    sink += s;
  }, track('fromEuler', 'gl'));
});

// Runs last (file-level benches run after the groups): prints the ratio table.
bench('summary: ratio table (printed above)', () => {}, {
  time: 0,
  iterations: 1,
  warmupTime: 0,
  warmupIterations: 1,
  setup: (_task: unknown, mode: string) => {
    if (mode === 'warmup') printSummary();
  },
});

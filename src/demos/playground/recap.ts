/**
 * The recap table of slides 62–63, measured: storage per representation and operation counts for
 * apply (rotate a point), invert and compose.
 *
 * How the counts are obtained: each operation is written once below with a *counting arithmetic*
 * (`Counter`): every ×, ±, ÷, negation, √ and sin/cos/atan2 goes through it and is tallied. The
 * formulas are the ones `src/math` uses (quaternion rotate v + w t + q⃗ × t with t = 2 q⃗ × v,
 * Hamilton product, matrix–vector and matrix–matrix products, fromAxisAngle/toAxisAngle,
 * fromRotationVector/toRotationVector, Bernardes–Viollet `toEuler`) or, for Euler angles, the
 * textbook ones (three elementary turns; the product of three axis quaternions, which src/math's
 * closed form expands). The unit tests run every counted formula on random inputs and check it
 * returns the same numbers as `src/math`, so the counts describe formulas that really compute the
 * result. Known zeros and ±1 (e.g. the empty components of an axis quaternion) are skipped, as a
 * hand-expanded formula would; multiplying by a constant such as 2 or ½ counts as a product.
 * Branch-free paths are counted (no series near 0, no gimbal-lock branch), so the counts are the
 * same for every rotation except where noted.
 */
import { isIntrinsic, isProperEuler, type EulerSequence } from '../../math';

/** Tallies of one operation. */
export interface OpCounts {
  mul: number;
  add: number;
  div: number;
  neg: number;
  sqrt: number;
  trig: number;
}

const noCounts = (): OpCounts => ({ mul: 0, add: 0, div: 0, neg: 0, sqrt: 0, trig: 0 });

/** A counted number; `k` marks a structural 0, 1 or −1 (known before any input is seen). */
export class S {
  constructor(
    readonly v: number,
    readonly k: 0 | 1 | -1 | null = null,
  ) {}
}

const ZERO = new S(0, 0);
const ONE = new S(1, 1);

/** The counting arithmetic. */
export class Counter {
  readonly counts: OpCounts = noCounts();
  /** An input value (never structural). */
  x(v: number): S {
    return new S(v);
  }
  /** A structural constant 0, 1 or −1, or a numeric constant (like 2 or ½). */
  c(v: number): S {
    return v === 0 ? ZERO : v === 1 ? ONE : v === -1 ? new S(-1, -1) : new S(v);
  }
  mul(a: S, b: S): S {
    if (a.k === 0 || b.k === 0) return ZERO;
    if (a.k === 1) return b;
    if (b.k === 1) return a;
    if (a.k === -1) return this.neg(b);
    if (b.k === -1) return this.neg(a);
    this.counts.mul++;
    return new S(a.v * b.v);
  }
  add(a: S, b: S): S {
    if (a.k === 0) return b;
    if (b.k === 0) return a;
    this.counts.add++;
    return new S(a.v + b.v);
  }
  sub(a: S, b: S): S {
    if (b.k === 0) return a;
    if (a.k === 0) return this.neg(b);
    this.counts.add++;
    return new S(a.v - b.v);
  }
  neg(a: S): S {
    if (a.k === 0) return a;
    if (a.k !== null) return new S(-a.v, -a.k as 1 | -1);
    this.counts.neg++;
    return new S(-a.v);
  }
  div(a: S, b: S): S {
    if (a.k === 0) return ZERO;
    this.counts.div++;
    return new S(a.v / b.v);
  }
  sqrt(a: S): S {
    this.counts.sqrt++;
    return new S(Math.sqrt(a.v));
  }
  sin(a: S): S {
    if (a.k === 0) return ZERO;
    this.counts.trig++;
    return new S(Math.sin(a.v));
  }
  cos(a: S): S {
    if (a.k === 0) return ONE;
    this.counts.trig++;
    return new S(Math.cos(a.v));
  }
  atan2(a: S, b: S): S {
    this.counts.trig++;
    return new S(Math.atan2(a.v, b.v));
  }
  /** |a|: a sign-bit operation, free. */
  abs(a: S): S {
    return a.k === null ? new S(Math.abs(a.v)) : a.k === 0 ? ZERO : ONE;
  }
}

/** Counted vectors and quaternions. */
export type V3 = [S, S, S];
/** x, y, z, w. */
export type Q4 = [S, S, S, S];
/** 9 entries, column-major (xx, xy, xz, yx, …) as src/math's Mat3 fields. */
export type M9 = S[];

// ---------------------------------------------------------------- the counted formulas

/** src/math `Quaternion.rotate`: t = 2 q⃗ × v; v' = v + w t + q⃗ × t. */
export function rotateQ(c: Counter, q: Q4, v: V3): V3 {
  const [qx, qy, qz, qw] = q;
  const [vx, vy, vz] = v;
  const two = c.c(2);
  const tx = c.mul(two, c.sub(c.mul(qy, vz), c.mul(qz, vy)));
  const ty = c.mul(two, c.sub(c.mul(qz, vx), c.mul(qx, vz)));
  const tz = c.mul(two, c.sub(c.mul(qx, vy), c.mul(qy, vx)));
  return [
    c.sub(c.add(c.add(vx, c.mul(qw, tx)), c.mul(qy, tz)), c.mul(qz, ty)),
    c.sub(c.add(c.add(vy, c.mul(qw, ty)), c.mul(qz, tx)), c.mul(qx, tz)),
    c.sub(c.add(c.add(vz, c.mul(qw, tz)), c.mul(qx, ty)), c.mul(qy, tx)),
  ];
}

/** src/math `Quaternion.mul` (Hamilton product a·b, slide 52). */
export function mulQ(c: Counter, a: Q4, b: Q4): Q4 {
  const [ax, ay, az, aw] = a;
  const [bx, by, bz, bw] = b;
  const m = c.mul.bind(c);
  return [
    c.sub(c.add(c.add(m(aw, bx), m(ax, bw)), m(ay, bz)), m(az, by)),
    c.add(c.add(c.sub(m(aw, by), m(ax, bz)), m(ay, bw)), m(az, bx)),
    c.add(c.sub(c.add(m(aw, bz), m(ax, by)), m(ay, bx)), m(az, bw)),
    c.sub(c.sub(c.sub(m(aw, bw), m(ax, bx)), m(ay, by)), m(az, bz)),
  ];
}

/** Conjugate: flip the imaginary part (slide 48). */
export function conjugateQ(c: Counter, q: Q4): Q4 {
  return [c.neg(q[0]), c.neg(q[1]), c.neg(q[2]), q[3]];
}

/** Matrix × vector: three dot products of the rows with v (slide 62: "9 products"). */
export function mulMV(c: Counter, m: M9, v: V3): V3 {
  const out: S[] = [];
  for (let r = 0; r < 3; r++) {
    out.push(c.add(c.add(c.mul(m[r]!, v[0]), c.mul(m[3 + r]!, v[1])), c.mul(m[6 + r]!, v[2])));
  }
  return out as V3;
}

/** Matrix × matrix: nine dot products (slide 62). */
export function mulMM(c: Counter, a: M9, b: M9): M9 {
  const out: S[] = [];
  for (let col = 0; col < 3; col++) {
    const v = mulMV(c, a, [b[3 * col]!, b[3 * col + 1]!, b[3 * col + 2]!]);
    out.push(...v);
  }
  return out;
}

/** Transpose: three swaps, no arithmetic (slide 62). */
export function transposeM(m: M9): M9 {
  return [m[0]!, m[3]!, m[6]!, m[1]!, m[4]!, m[7]!, m[2]!, m[5]!, m[8]!];
}

function length3(c: Counter, v: V3): S {
  return c.sqrt(c.add(c.add(c.mul(v[0], v[0]), c.mul(v[1], v[1])), c.mul(v[2], v[2])));
}

/** src/math `fromAxisAngle`: normalize the axis, (sin(α/2) â, cos(α/2)). */
export function fromAxisAngleQ(c: Counter, axis: V3, angle: S): Q4 {
  const len = length3(c, axis);
  const h = c.mul(c.c(0.5), angle);
  const s = c.div(c.sin(h), len);
  return [c.mul(axis[0], s), c.mul(axis[1], s), c.mul(axis[2], s), c.cos(h)];
}

/** src/math `toAxisAngle`: angle = 2·atan2(|v|, |w|), axis = ±v/|v|. */
export function toAxisAngleQ(c: Counter, q: Q4): { axis: V3; angle: S } {
  const s = length3(c, [q[0], q[1], q[2]]);
  const angle = c.mul(c.c(2), c.atan2(s, c.abs(q[3])));
  const k = c.div(c.c(q[3].v < 0 ? -1 : 1), s);
  return { axis: [c.mul(q[0], k), c.mul(q[1], k), c.mul(q[2], k)], angle };
}

/** src/math `fromRotationVector` (closed form, θ not tiny). */
export function fromRotationVectorQ(c: Counter, v: V3): Q4 {
  const theta = length3(c, v);
  const h = c.mul(c.c(0.5), theta);
  const k = c.div(c.sin(h), theta);
  return [c.mul(v[0], k), c.mul(v[1], k), c.mul(v[2], k), c.cos(h)];
}

/** src/math `toRotationVector` (closed form, θ not tiny). */
export function toRotationVectorQ(c: Counter, q: Q4): V3 {
  const s = length3(c, [q[0], q[1], q[2]]);
  let k = c.div(c.mul(c.c(2), c.atan2(s, c.abs(q[3]))), s);
  if (q[3].v < 0) k = c.neg(k);
  return [c.mul(q[0], k), c.mul(q[1], k), c.mul(q[2], k)];
}

/** Rodrigues' formula for a unit axis k: v cos θ + (k × v) sin θ + k (k·v)(1 − cos θ). */
export function rodrigues(c: Counter, k: V3, theta: S, v: V3): V3 {
  const cs = c.cos(theta);
  const sn = c.sin(theta);
  const cross: V3 = [
    c.sub(c.mul(k[1], v[2]), c.mul(k[2], v[1])),
    c.sub(c.mul(k[2], v[0]), c.mul(k[0], v[2])),
    c.sub(c.mul(k[0], v[1]), c.mul(k[1], v[0])),
  ];
  const dot = c.add(c.add(c.mul(k[0], v[0]), c.mul(k[1], v[1])), c.mul(k[2], v[2]));
  const f = c.mul(dot, c.sub(ONE, cs));
  return [0, 1, 2].map((i) => c.add(c.add(c.mul(v[i]!, cs), c.mul(cross[i]!, sn)), c.mul(k[i]!, f))) as V3;
}

const AXIS: Readonly<Record<string, number>> = { x: 0, y: 1, z: 2, X: 0, Y: 1, Z: 2 };

/** One elementary turn of v about a coordinate axis (right-hand rule): 4 products, 2 sums. */
export function rotateAboutAxis(c: Counter, axis: number, angle: S, v: V3): V3 {
  const cs = c.cos(angle);
  const sn = c.sin(angle);
  const i = (axis + 1) % 3;
  const j = (axis + 2) % 3;
  const out = [...v] as V3;
  out[i] = c.sub(c.mul(cs, v[i]), c.mul(sn, v[j]));
  out[j] = c.add(c.mul(sn, v[i]), c.mul(cs, v[j]));
  return out;
}

/** The turns of an Euler sequence in the order they act on a point: [axis, angle index]. */
function actingOrder(seq: EulerSequence): [number, number][] {
  const axes = seq.split('').map((l) => AXIS[l]!);
  // Intrinsic 'ABC' = R_A·R_B·R_C: the point meets C first. Extrinsic 'abc' = R_c·R_b·R_a: a first.
  return isIntrinsic(seq) ? [[axes[2]!, 2], [axes[1]!, 1], [axes[0]!, 0]] : [[axes[0]!, 0], [axes[1]!, 1], [axes[2]!, 2]];
}

/** Applies Euler angles to a point as three elementary turns. */
export function applyEuler(c: Counter, angles: readonly S[], seq: EulerSequence, v: V3): V3 {
  let out = v;
  for (const [axis, k] of actingOrder(seq)) out = rotateAboutAxis(c, axis, angles[k]!, out);
  return out;
}

function axisQuaternion(c: Counter, axis: number, angle: S): Q4 {
  const h = c.mul(c.c(0.5), angle);
  const q: Q4 = [ZERO, ZERO, ZERO, c.cos(h)];
  q[axis] = c.sin(h);
  return q;
}

/** Euler angles → quaternion as the product of three axis quaternions (slides 54–55). */
export function fromEulerQ(c: Counter, angles: readonly S[], seq: EulerSequence): Q4 {
  const axes = seq.split('').map((l) => AXIS[l]!);
  const e = axes.map((axis, i) => axisQuaternion(c, axis, angles[i]!));
  // Intrinsic: e0·e1·e2; extrinsic: e2·e1·e0.
  return isIntrinsic(seq) ? mulQ(c, mulQ(c, e[0]!, e[1]!), e[2]!) : mulQ(c, mulQ(c, e[2]!, e[1]!), e[0]!);
}

function parity(a: number, b: number): number {
  return (b - a + 3) % 3 === 1 ? 1 : -1;
}

/** src/math `toEuler` (Bernardes–Viollet), general branch (not at gimbal lock). */
export function toEulerQ(c: Counter, q: Q4, seq: EulerSequence): S[] {
  const letters = seq.split('').map((l) => AXIS[l]!);
  const intrinsic = isIntrinsic(seq);
  const [p, qq, r] = intrinsic ? letters : [letters[2]!, letters[1]!, letters[0]!];
  const proper = isProperEuler(seq);
  const i = r!, j = qq!, k = p!;
  const comp = (n: number): S => q[n]!;
  const sign = c.c(parity(i, j));
  let a: S, b: S, cc: S, d: S;
  if (proper) {
    const m = 3 - i - j;
    a = q[3]; b = comp(i); cc = comp(j); d = c.mul(sign, comp(m));
  } else {
    a = c.sub(q[3], comp(j));
    b = c.add(comp(i), c.mul(sign, comp(k)));
    cc = c.add(comp(j), q[3]);
    d = c.sub(c.mul(sign, comp(k)), comp(i));
  }
  const hab = c.sqrt(c.add(c.mul(a, a), c.mul(b, b)));
  const hcd = c.sqrt(c.add(c.mul(cc, cc), c.mul(d, d)));
  const mid = c.mul(c.c(2), c.atan2(hcd, hab));
  const halfSum = c.atan2(b, a);
  const halfDiff = c.atan2(d, cc);
  const thirdSign = proper ? ONE : sign;
  const e0 = c.sub(halfSum, halfDiff);
  const e2 = c.mul(thirdSign, c.add(halfSum, halfDiff));
  const e1 = proper ? mid : c.sub(mid, c.c(Math.PI / 2));
  // Wrapping into (−π, π] is a comparison and at most one addition of 2π; not counted.
  const wrap = (s: S): S => new S(s.v > Math.PI ? s.v - 2 * Math.PI : s.v <= -Math.PI ? s.v + 2 * Math.PI : s.v);
  return intrinsic ? [wrap(e2), e1, wrap(e0)] : [wrap(e0), e1, wrap(e2)];
}

// ---------------------------------------------------------------- the table

/** One row of the recap. */
export interface RecapRow {
  readonly name: string;
  /** Scalars stored. */
  readonly scalars: number;
  /** Remark on storage (from the slides). */
  readonly storageNote: string;
  readonly apply: OpCounts;
  readonly applyHow: string;
  readonly invert: OpCounts;
  readonly invertHow: string;
  readonly compose: OpCounts;
  readonly composeHow: string;
}

function count(run: (c: Counter) => unknown): OpCounts {
  const c = new Counter();
  run(c);
  return c.counts;
}

const sample = {
  v: [0.3, -0.5, 0.8],
  axis: [0.48, 0.6, 0.64],
  angle: 1.1,
  angles: [0.4, -0.3, 1.2],
  properAngles: [0.4, 1.3, 1.2],
};

/**
 * The recap rows for an Euler sequence. Counts do not depend on the rotation (branch-free paths),
 * so the table is computed on fixed sample inputs.
 */
export function recapRows(seq: EulerSequence): RecapRow[] {
  const vec = (c: Counter, a: number[]): V3 => a.map((x) => c.x(x)) as V3;
  const unitQ = (c: Counter): Q4 => fromAxisAngleQ(c, vec(c, sample.axis), c.x(sample.angle));
  const eulerAngles = (c: Counter): S[] => (isProperEuler(seq) ? sample.properAngles : sample.angles).map((x) => c.x(x));
  const matrix = (c: Counter): M9 => Array.from({ length: 9 }, (_, i) => c.x(i / 10));
  const reversed = seq.split('').reverse().join('');
  return [
    {
      name: '3×3 matrix',
      scalars: 9,
      storageNote: 'can also hold scale and skew',
      apply: count((c) => mulMV(c, matrix(c), vec(c, sample.v))),
      applyHow: 'M·v: three dot products',
      invert: count((c) => transposeM(matrix(c))),
      invertHow: 'transpose: 3 swaps',
      compose: count((c) => mulMM(c, matrix(c), matrix(c))),
      composeHow: 'M·N: nine dot products',
    },
    {
      name: `Euler angles (${seq})`,
      scalars: 3,
      storageNote: 'even small integers (1 byte each at 1.4° steps)',
      apply: count((c) => applyEuler(c, eulerAngles(c), seq, vec(c, sample.v))),
      applyHow: 'three elementary turns (6 sin/cos)',
      invert: count((c) => eulerAngles(c).map((a) => c.neg(a))),
      invertHow: `negate and reverse: the order becomes '${reversed}' (to stay in '${seq}': convert, as in compose)`,
      compose: count((c) => toEulerQ(c, mulQ(c, fromEulerQ(c, eulerAngles(c), seq), fromEulerQ(c, eulerAngles(c), seq)), seq)),
      composeHow: 'no direct formula: to quaternions, multiply, back to angles',
    },
    {
      name: 'Axis + angle',
      scalars: 4,
      storageNote: 'or 3 (a unit axis needs only 2 numbers)',
      apply: count((c) => rodrigues(c, vec(c, sample.axis), c.x(sample.angle), vec(c, sample.v))),
      applyHow: "Rodrigues' formula (sin, cos)",
      invert: count((c) => c.neg(c.x(sample.angle))),
      invertHow: 'negate the angle (or flip the axis)',
      compose: count((c) => toAxisAngleQ(c, mulQ(c, fromAxisAngleQ(c, vec(c, sample.axis), c.x(sample.angle)), fromAxisAngleQ(c, vec(c, sample.axis), c.x(sample.angle))))),
      composeHow: 'to quaternions, multiply, back',
    },
    {
      name: 'Rotation vector',
      scalars: 3,
      storageNote: 'the most compact; angle = length',
      apply: count((c) => {
        const v = vec(c, sample.axis.map((a) => a * sample.angle));
        const theta = length3(c, v);
        const k = v.map((x) => c.div(x, theta)) as V3;
        rodrigues(c, k, theta, vec(c, sample.v));
      }),
      applyHow: 'length, normalize, then Rodrigues',
      invert: count((c) => vec(c, sample.axis).map((a) => c.neg(a))),
      invertHow: 'negate the vector',
      compose: count((c) => {
        const v = vec(c, sample.axis.map((a) => a * sample.angle));
        toRotationVectorQ(c, mulQ(c, fromRotationVectorQ(c, v), fromRotationVectorQ(c, v)));
      }),
      composeHow: 'to quaternions, multiply, back',
    },
    {
      name: 'Unit quaternion',
      scalars: 4,
      storageNote: 'or 3 ("smallest three", sign of w fixed)',
      apply: count((c) => rotateQ(c, unitQ(new Counter()), vec(c, sample.v))),
      applyHow: 'q·v·q̄ (slide 53), multiplied out',
      invert: count((c) => conjugateQ(c, unitQ(new Counter()))),
      invertHow: 'conjugate: flip the imaginary part',
      compose: count((c) => mulQ(c, unitQ(new Counter()), unitQ(new Counter()))),
      composeHow: 'one Hamilton product',
    },
  ];
}

/** A compact reading of counts, e.g. "16 ×, 12 ±" or "no arithmetic". */
export function formatCounts(k: OpCounts): string {
  const parts: string[] = [];
  if (k.mul) parts.push(`${k.mul} ×`);
  if (k.add) parts.push(`${k.add} ±`);
  if (k.div) parts.push(`${k.div} ÷`);
  if (k.neg) parts.push(`${k.neg} neg`);
  if (k.sqrt) parts.push(`${k.sqrt} √`);
  if (k.trig) parts.push(`${k.trig} trig`);
  return parts.length ? parts.join(', ') : 'no arithmetic';
}

import { describe, fmt } from './format.ts';
import { length3 as length3Import, rangeFactor as rangeFactorImport, Vec3 as Vec3Import, type Vec3Like } from './vec3.ts';

// Module-local aliases of the imports used in hot paths. Vitest's module runner (Vite SSR) and
// CommonJS interop reach an imported binding through a getter on an exports object on every use,
// which costs more than the arithmetic here; a local const is read once. Native ES modules and
// bundles (the site build) are unaffected either way.
type Vec3 = Vec3Import;
const Vec3 = Vec3Import;
const length3 = length3Import;
const rangeFactor = rangeFactorImport;

/**
 * 3×3 matrices, stored as their three columns: the X, Y and Z axes of the
 * local frame (slide 66: "its three columns are the X, Y, Z axes of the local
 * space"). A rotation matrix applies to a point with 9 products (slide 62).
 *
 * Field names say which axis and which component: `yx` is the x component of
 * the Y axis, i.e. the element at row 0, column 1. The constructor takes the
 * nine numbers column by column (as gl-matrix and WebGL store them).
 *
 * Value style: methods return new matrices; `Mat3.mulInto` / `Mat3.mulVec3Into`
 * are the allocation-free twins.
 *
 * @module
 */

/** Largest |MᵀM − I| entry accepted as "orthonormal" by `isRotation` by default. */
export const ORTHONORMAL_TOLERANCE = 1e-6;

/** A 3×3 matrix given by its columns (the local X, Y, Z axes, slide 66). */
export class Mat3 {
  /** X axis (column 0): x component, i.e. element (row 0, col 0). */
  declare xx: number;
  /** X axis (column 0): y component, element (1, 0). */
  declare xy: number;
  /** X axis (column 0): z component, element (2, 0). */
  declare xz: number;
  /** Y axis (column 1): x component, element (0, 1). */
  declare yx: number;
  /** Y axis (column 1): y component, element (1, 1). */
  declare yy: number;
  /** Y axis (column 1): z component, element (2, 1). */
  declare yz: number;
  /** Z axis (column 2): x component, element (0, 2). */
  declare zx: number;
  /** Z axis (column 2): y component, element (1, 2). */
  declare zy: number;
  /** Z axis (column 2): z component, element (2, 2). */
  declare zz: number;

  /** The matrix with columns (xx, xy, xz), (yx, yy, yz), (zx, zy, zz); defaults to the identity. */
  constructor(
    xx = 1, xy = 0, xz = 0,
    yx = 0, yy = 1, yz = 0,
    zx = 0, zy = 0, zz = 1,
  ) {
    this.xx = xx; this.xy = xy; this.xz = xz;
    this.yx = yx; this.yy = yy; this.yz = yz;
    this.zx = zx; this.zy = zy; this.zz = zz;
  }

  /** The identity matrix (no rotation). */
  static identity(): Mat3 {
    return new Mat3();
  }

  /** The matrix whose columns are the given axes (slide 66). */
  static fromColumns(xAxis: Vec3Like, yAxis: Vec3Like, zAxis: Vec3Like): Mat3 {
    return new Mat3(xAxis.x, xAxis.y, xAxis.z, yAxis.x, yAxis.y, yAxis.z, zAxis.x, zAxis.y, zAxis.z);
  }

  /**
   * The matrix from its rows as written on paper: `Mat3.fromRows([[a, b, c], [d, e, f], [g, h, i]])`.
   * `TypeError` unless given three rows of three numbers.
   */
  static fromRows(rows: ArrayLike<ArrayLike<number>>): Mat3 {
    if (rows == null || rows.length !== 3 || ![0, 1, 2].every((r) => rows[r] != null && rows[r].length === 3)) {
      throw new TypeError(`Mat3.fromRows: expected 3 rows of 3 numbers, got ${describe(rows)}`);
    }
    const [r0, r1, r2] = [rows[0], rows[1], rows[2]];
    return new Mat3(r0[0], r1[0], r2[0], r0[1], r1[1], r2[1], r0[2], r1[2], r2[2]);
  }

  /** The matrix from 9 numbers in column-major order (gl-matrix `mat3`, WebGL `uniformMatrix3fv`). */
  static fromArray(a: ArrayLike<number>): Mat3 {
    if (a == null || a.length !== 9) {
      throw new TypeError(`Mat3.fromArray: expected 9 numbers (column-major), got ${describe(a)}`);
    }
    return new Mat3(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8]);
  }

  /** The 9 numbers in column-major order (the X axis first). */
  toArray(): number[] {
    return [this.xx, this.xy, this.xz, this.yx, this.yy, this.yz, this.zx, this.zy, this.zz];
  }

  /** The rows as nested arrays, as written on paper. */
  toRows(): [[number, number, number], [number, number, number], [number, number, number]] {
    return [
      [this.xx, this.yx, this.zx],
      [this.xy, this.yy, this.zy],
      [this.xz, this.yz, this.zz],
    ];
  }

  /** Element at (row, col), both 0, 1 or 2; `RangeError` otherwise. */
  get(row: number, col: number): number {
    if (!(row === 0 || row === 1 || row === 2) || !(col === 0 || col === 1 || col === 2)) {
      throw new RangeError(`Mat3.get: row and col must be 0, 1 or 2, got (${row}, ${col})`);
    }
    switch (col * 3 + row) {
      case 0: return this.xx;
      case 1: return this.xy;
      case 2: return this.xz;
      case 3: return this.yx;
      case 4: return this.yy;
      case 5: return this.yz;
      case 6: return this.zx;
      case 7: return this.zy;
      case 8: return this.zz;
    }
    throw new RangeError(`Mat3.get: row and col must be 0, 1 or 2, got (${row}, ${col})`);
  }

  /** Column `col` (0, 1, 2) as a vector: the local X, Y or Z axis (slide 66). */
  column(col: number): Vec3 {
    if (col === 0) return new Vec3(this.xx, this.xy, this.xz);
    if (col === 1) return new Vec3(this.yx, this.yy, this.yz);
    if (col === 2) return new Vec3(this.zx, this.zy, this.zz);
    throw new RangeError(`Mat3.column: col must be 0, 1 or 2, got ${col}`);
  }

  /** Row `row` (0, 1, 2) as a vector. */
  row(row: number): Vec3 {
    if (row === 0) return new Vec3(this.xx, this.yx, this.zx);
    if (row === 1) return new Vec3(this.xy, this.yy, this.zy);
    if (row === 2) return new Vec3(this.xz, this.yz, this.zz);
    throw new RangeError(`Mat3.row: row must be 0, 1 or 2, got ${row}`);
  }

  /** The local X axis, column 0 (slide 66). */
  axisX(): Vec3 {
    return new Vec3(this.xx, this.xy, this.xz);
  }

  /** The local Y axis (up), column 1 (slide 66). */
  axisY(): Vec3 {
    return new Vec3(this.yx, this.yy, this.yz);
  }

  /** The local Z axis, column 2 (slide 66). */
  axisZ(): Vec3 {
    return new Vec3(this.zx, this.zy, this.zz);
  }

  /** Matrix product this·m: applies m first, then this (composition, slide 62). */
  mul(m: Mat3): Mat3 {
    return Mat3.mulInto(new Mat3(), this, m);
  }

  /** The matrix times the column vector v: 3 dot products, 9 products (slide 62). */
  mulVec3(v: Vec3Like): Vec3 {
    return Mat3.mulVec3Into(new Vec3(), this, v);
  }

  /** The transpose; for a rotation it is the inverse, "3 swaps" (slide 62). */
  transpose(): Mat3 {
    return new Mat3(this.xx, this.yx, this.zx, this.xy, this.yy, this.zy, this.xz, this.yz, this.zz);
  }

  /** Determinant: +1 for a rotation, −1 for a reflection, 0 for a singular matrix. */
  determinant(): number {
    // det = X · (Y × Z), the volume spanned by the three axes.
    return (
      this.xx * (this.yy * this.zz - this.zy * this.yz) +
      this.xy * (this.zx * this.yz - this.yx * this.zz) +
      this.xz * (this.yx * this.zy - this.zx * this.yy)
    );
  }

  /**
   * The largest |(MᵀM − I)ᵢⱼ|: 0 for an orthonormal matrix, and a measure of
   * the "free extra skew + scale" (slide 62) that accumulated products pick up.
   */
  orthonormalityError(): number {
    const ax = this.xx * this.xx + this.xy * this.xy + this.xz * this.xz - 1;
    const ay = this.yx * this.yx + this.yy * this.yy + this.yz * this.yz - 1;
    const az = this.zx * this.zx + this.zy * this.zy + this.zz * this.zz - 1;
    const xy = this.xx * this.yx + this.xy * this.yy + this.xz * this.yz;
    const xz = this.xx * this.zx + this.xy * this.zy + this.xz * this.zz;
    const yz = this.yx * this.zx + this.yy * this.zy + this.yz * this.zz;
    return Math.max(Math.abs(ax), Math.abs(ay), Math.abs(az), Math.abs(xy), Math.abs(xz), Math.abs(yz));
  }

  /** True for a rotation matrix: orthonormal within `eps` and determinant > 0. */
  isRotation(eps = ORTHONORMAL_TOLERANCE): boolean {
    return this.orthonormalityError() <= eps && this.determinant() > 0;
  }

  /**
   * The nearest-by-construction rotation (Gram–Schmidt): keeps the direction
   * of the X axis, makes Y perpendicular to it within the XY plane, and sets
   * Z = X × Y. Repairs the drift of long products of matrices (slide 60).
   * `RangeError` if X and Y are (nearly) parallel or zero.
   */
  orthonormalize(): Mat3 {
    const fx = rangeFactor(this.xx, this.xy, this.xz);
    const lx = length3(this.xx * fx, this.xy * fx, this.xz * fx);
    if (!(lx > 0 && lx < Infinity)) {
      throw new RangeError('Mat3.orthonormalize: the X axis (column 0) is zero or not finite');
    }
    const xx = (this.xx * fx) / lx, xy = (this.xy * fx) / lx, xz = (this.xz * fx) / lx;
    // Remove the X component from Y, twice for accuracy (Gram–Schmidt with reorthogonalization).
    const fy = rangeFactor(this.yx, this.yy, this.yz);
    let yx = this.yx * fy, yy = this.yy * fy, yz = this.yz * fy;
    const ly0 = length3(yx, yy, yz);
    for (let pass = 0; pass < 2; pass++) {
      const d = xx * yx + xy * yy + xz * yz;
      yx -= d * xx; yy -= d * xy; yz -= d * xz;
    }
    const ly = length3(yx, yy, yz);
    if (!(ly > 1e-12 * ly0 && ly > 0 && ly < Infinity)) {
      throw new RangeError('Mat3.orthonormalize: the Y axis (column 1) is zero or parallel to the X axis');
    }
    yx /= ly; yy /= ly; yz /= ly;
    return new Mat3(
      xx, xy, xz,
      yx, yy, yz,
      xy * yz - xz * yy, xz * yx - xx * yz, xx * yy - xy * yx,
    );
  }

  /** True when every element differs from m's by at most eps. */
  equals(m: Mat3, eps = 1e-12): boolean {
    return (
      Math.abs(this.xx - m.xx) <= eps && Math.abs(this.xy - m.xy) <= eps && Math.abs(this.xz - m.xz) <= eps &&
      Math.abs(this.yx - m.yx) <= eps && Math.abs(this.yy - m.yy) <= eps && Math.abs(this.yz - m.yz) <= eps &&
      Math.abs(this.zx - m.zx) <= eps && Math.abs(this.zy - m.zy) <= eps && Math.abs(this.zz - m.zz) <= eps
    );
  }

  /** A copy. */
  clone(): Mat3 {
    return new Mat3(this.xx, this.xy, this.xz, this.yx, this.yy, this.yz, this.zx, this.zy, this.zz);
  }

  /** The rows, e.g. `[[1, 0, 0], [0, 1, 0], [0, 0, 1]]`, up to `digits` decimals. */
  toString(digits = 4): string {
    return '[' + this.toRows().map((r) => '[' + r.map((v) => fmt(v, digits)).join(', ') + ']').join(', ') + ']';
  }

  /** LaTeX `\begin{pmatrix} … \end{pmatrix}` of the rows, up to `digits` decimals. */
  toLatex(digits = 4): string {
    const body = this.toRows().map((r) => r.map((v) => fmt(v, digits)).join(' & ')).join(' \\\\ ');
    return `\\begin{pmatrix} ${body} \\end{pmatrix}`;
  }

  // ---- allocation-free twins (write into `out`, return `out`; `out` may alias an input) ----

  /** out = a·b (apply b first, then a). */
  static mulInto(out: Mat3, a: Mat3, b: Mat3): Mat3 {
    const a00 = a.xx, a10 = a.xy, a20 = a.xz, a01 = a.yx, a11 = a.yy, a21 = a.yz, a02 = a.zx, a12 = a.zy, a22 = a.zz;
    const b00 = b.xx, b10 = b.xy, b20 = b.xz, b01 = b.yx, b11 = b.yy, b21 = b.yz, b02 = b.zx, b12 = b.zy, b22 = b.zz;
    out.xx = a00 * b00 + a01 * b10 + a02 * b20;
    out.xy = a10 * b00 + a11 * b10 + a12 * b20;
    out.xz = a20 * b00 + a21 * b10 + a22 * b20;
    out.yx = a00 * b01 + a01 * b11 + a02 * b21;
    out.yy = a10 * b01 + a11 * b11 + a12 * b21;
    out.yz = a20 * b01 + a21 * b11 + a22 * b21;
    out.zx = a00 * b02 + a01 * b12 + a02 * b22;
    out.zy = a10 * b02 + a11 * b12 + a12 * b22;
    out.zz = a20 * b02 + a21 * b12 + a22 * b22;
    return out;
  }

  /** out = m·v (safe when out aliases v). */
  static mulVec3Into<T extends Vec3>(out: T, m: Mat3, v: Vec3Like): T {
    const x = v.x, y = v.y, z = v.z;
    out.x = m.xx * x + m.yx * y + m.zx * z;
    out.y = m.xy * x + m.yy * y + m.zy * z;
    out.z = m.xz * x + m.yz * y + m.zz * z;
    return out;
  }
}

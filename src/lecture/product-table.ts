/**
 * The quaternion product table of slides 50–52 as data: every product of two units among i, j, k, 1,
 * the reason it holds (derived from Hamilton's i² = j² = k² = ijk = −1, slide 44), and the sixteen
 * terms of (e i + f j + g k + h)·(a i + b j + c k + d) grouped as in
 * (w⃗, h)·(v⃗, d) = (w⃗d + v⃗h + w⃗ × v⃗, hd − w⃗·v⃗). Pure: the widget in widgets.ts only displays it.
 */

/** A quaternion unit: the three imaginary units and the real 1. */
export type Unit = 'i' | 'j' | 'k' | '1';

/** The units in table order (the slides' order: imaginary parts first, real part last). */
export const UNITS: readonly Unit[] = ['i', 'j', 'k', '1'];

/** A signed unit, e.g. −k. */
export interface SignedUnit {
  readonly sign: 1 | -1;
  readonly unit: Unit;
}

const MINUS = '\u2212';

/** Text of a signed unit: `k`, `−k`, `1`, `−1`. */
export function signedUnitText(s: SignedUnit): string {
  return (s.sign < 0 ? MINUS : '') + s.unit;
}

/**
 * The product a·b of two units (Hamilton). Cyclic order i→j→k→i gives +: ij = k, jk = i, ki = j;
 * the reverse gives −: ji = −k, kj = −i, ik = −j; each imaginary unit squared is −1.
 */
export function unitProduct(a: Unit, b: Unit): SignedUnit {
  if (a === '1') return { sign: 1, unit: b };
  if (b === '1') return { sign: 1, unit: a };
  if (a === b) return { sign: -1, unit: '1' };
  const cycle = ['i', 'j', 'k'];
  const ia = cycle.indexOf(a);
  const ib = cycle.indexOf(b);
  const third = cycle[3 - ia - ib] as Unit;
  return { sign: (ib - ia + 3) % 3 === 1 ? 1 : -1, unit: third };
}

/** Why a·b is what it is, in steps a student can follow from i² = j² = k² = ijk = −1. */
export function unitProductReason(a: Unit, b: Unit): string {
  if (a === '1' && b === '1') return '1·1 = 1: the real unit times itself, as for real numbers.';
  if (a === '1' || b === '1') {
    const u = a === '1' ? b : a;
    return `1 is the real unit: multiplying by a real number changes nothing, so ${a}·${b} = ${u}.`;
  }
  if (a === b) return `Hamilton's rule: ${a}² = −1, just like i² = −1 for complex numbers.`;
  const key = a + b;
  const reasons: Record<string, string> = {
    ij: 'From ijk = −1, multiply on the right by k: ij·k² = −k. Since k² = −1, −ij = −k, so ij = k.',
    jk: 'From ijk = −1, multiply on the left by i: i²·jk = −i. Since i² = −1, −jk = −i, so jk = i.',
    ki: 'From ij = k, multiply on the left by k: kij = k² = −1. Multiply on the right by j: ki·j² = −j, so −ki = −j: ki = j.',
    ji: 'From jk = i, multiply on the left by j: j²k = ji, and j² = −1, so ji = −k. Swapping the factors flips the sign: the product is not commutative.',
    kj: 'From ij = k, multiply on the right by j: ij² = kj, and j² = −1, so kj = −i (while jk = +i).',
    ik: 'From jk = i, multiply on the right by k: jk² = ik, and k² = −1, so ik = −j (while ki = +j).',
  };
  return reasons[key] ?? '';
}

/** Rows and columns of the 16-term table: left factor (w⃗, h) = e i + f j + g k + h, right (v⃗, d) = a i + b j + c k + d. */
export const ROW_COEFFICIENTS = ['e', 'f', 'g', 'h'] as const;
export const COLUMN_COEFFICIENTS = ['a', 'b', 'c', 'd'] as const;

/** Where a term of the product ends up in (w⃗d + v⃗h + w⃗ × v⃗, hd − w⃗·v⃗). */
export type TermGroup = 'wd' | 'vh' | 'cross' | 'hd' | 'dot';

/** Labels of the groups, in the order of the result formula. */
export const TERM_GROUP_LABELS: Readonly<Record<TermGroup, string>> = {
  wd: 'w⃗d',
  vh: 'v⃗h',
  cross: 'w⃗ × v⃗',
  hd: 'hd',
  dot: '−w⃗·v⃗',
};

/** One of the sixteen terms of the product (row coefficient·row unit)·(column coefficient·column unit). */
export interface ProductTerm {
  readonly rowUnit: Unit;
  readonly columnUnit: Unit;
  /** The real coefficient, e.g. `be` (the seed's spelling: column letter first, `hd` for the real part). */
  readonly coefficient: string;
  readonly result: SignedUnit;
  readonly group: TermGroup;
  /** The term as text, e.g. `be k`, `−ae`, `hd`. */
  readonly text: string;
  /** The step from the two factors to the term, e.g. `(e i)·(b j) = be (i·j) = be k`. */
  readonly derivation: string;
}

function groupOf(row: Unit, column: Unit): TermGroup {
  if (row === '1' && column === '1') return 'hd';
  if (row === '1') return 'vh';
  if (column === '1') return 'wd';
  return row === column ? 'dot' : 'cross';
}

/** The term in row `r`, column `c` (0-based, in UNITS order) of the 16-term table. */
export function productTerm(r: number, c: number): ProductTerm {
  const rowUnit = UNITS[r];
  const columnUnit = UNITS[c];
  const rowCoef = ROW_COEFFICIENTS[r];
  const colCoef = COLUMN_COEFFICIENTS[c];
  const coefficient = rowUnit === '1' && columnUnit === '1' ? 'hd' : `${colCoef}${rowCoef}`;
  const result = unitProduct(rowUnit, columnUnit);
  const sign = result.sign < 0 ? MINUS : '';
  const text = result.unit === '1' ? `${sign}${coefficient}` : `${sign}${coefficient} ${result.unit}`;
  const factor = (coef: string, unit: Unit) => (unit === '1' ? coef : `${coef} ${unit}`);
  const unitsPart = rowUnit === '1' || columnUnit === '1' ? '' : ` (${rowUnit}·${columnUnit})`;
  const derivation = `(${factor(rowCoef, rowUnit)})·(${factor(colCoef, columnUnit)}) = ${coefficient}${unitsPart} = ${text}`;
  return { rowUnit, columnUnit, coefficient, result, group: groupOf(rowUnit, columnUnit), text, derivation };
}

/** Why a group collects the terms it does, shown when the student picks a group on slide 52. */
export const TERM_GROUP_REASONS: Readonly<Record<TermGroup, string>> = {
  wd: 'Last column: the imaginary units of the left factor times the real d: (e i + f j + g k)·d = w⃗d.',
  vh: 'Last row: the real h times the imaginary units of the right factor: h·(a i + b j + c k) = v⃗h.',
  cross: 'Two different imaginary units give ± the third: ij = k, jk = i, ki = j and the reverse with −. Collected per unit: (fc − gb) i + (ga − ec) j + (eb − fa) k, the cross product w⃗ × v⃗.',
  hd: 'The two real parts multiply as real numbers: hd.',
  dot: 'The diagonal: i² = j² = k² = −1 turns each product of equal units into a real: −(ea + fb + gc) = −w⃗·v⃗.',
};

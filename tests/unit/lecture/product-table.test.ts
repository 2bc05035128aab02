import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { Quaternion } from '../../../src/math';
import { UNITS, productTerm, signedUnitText, unitProduct, unitProductReason, type Unit } from '../../../src/lecture/product-table';

const asQuaternion = (u: Unit) => (u === 'i' ? new Quaternion(1, 0, 0, 0) : u === 'j' ? new Quaternion(0, 1, 0, 0) : u === 'k' ? new Quaternion(0, 0, 1, 0) : new Quaternion(0, 0, 0, 1));

describe('the product table of slides 50–52', () => {
  test('every unit product agrees with src/math\'s Hamilton product', () => {
    for (const a of UNITS)
      for (const b of UNITS) {
        const p = unitProduct(a, b);
        expect(asQuaternion(a).mul(asQuaternion(b)).equals(asQuaternion(p.unit).scale(p.sign)), `${a}·${b}`).toBe(true);
      }
  });
  test('the slides\' values: i·j = k, j·i = −k, i² = j² = k² = −1', () => {
    expect(signedUnitText(unitProduct('i', 'j'))).toBe('k');
    expect(signedUnitText(unitProduct('j', 'i'))).toBe('−k');
    for (const u of ['i', 'j', 'k'] as const) expect(signedUnitText(unitProduct(u, u))).toBe('−1');
  });
  test('every cell has a reason that ends in its own product', () => {
    for (const a of UNITS)
      for (const b of UNITS) {
        const reason = unitProductReason(a, b);
        expect(reason.length, `${a}·${b}`).toBeGreaterThan(20);
        const p = unitProduct(a, b);
        const result = signedUnitText(p).replace('−', '−');
        if (a !== '1' && b !== '1' && a !== b) expect(reason, `${a}·${b}`).toContain(`${a}${b} = ${result}`);
      }
  });
  test('the sixteen terms add up to the Hamilton product, for any coefficients', () => {
    const coef = fc.double({ min: -10, max: 10, noNaN: true });
    fc.assert(
      fc.property(fc.tuple(coef, coef, coef, coef), fc.tuple(coef, coef, coef, coef), ([e, f, g, h], [a, b, c, d]) => {
        const values: Record<string, number> = { a, b, c, d, e, f, g, h };
        const sum = { i: 0, j: 0, k: 0, '1': 0 };
        for (let r = 0; r < 4; r++)
          for (let col = 0; col < 4; col++) {
            const t = productTerm(r, col);
            const letters = t.coefficient.split('');
            sum[t.result.unit] += t.result.sign * values[letters[0]] * values[letters[1]];
          }
        const expected = new Quaternion(e, f, g, h).mul(new Quaternion(a, b, c, d));
        expect(new Quaternion(sum.i, sum.j, sum.k, sum['1']).equals(expected, 1e-9)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });
  test('terms are grouped as in (w⃗d + v⃗h + w⃗ × v⃗, hd − w⃗·v⃗)', () => {
    expect(productTerm(0, 0)).toMatchObject({ text: '−ae', group: 'dot' });
    expect(productTerm(0, 1)).toMatchObject({ text: 'be k', group: 'cross', derivation: '(e i)·(b j) = be (i·j) = be k' });
    expect(productTerm(0, 3)).toMatchObject({ text: 'de i', group: 'wd' });
    expect(productTerm(3, 0)).toMatchObject({ text: 'ah i', group: 'vh' });
    expect(productTerm(3, 3)).toMatchObject({ text: 'hd', group: 'hd' });
    const groups = Array.from({ length: 16 }, (_, i) => productTerm(Math.floor(i / 4), i % 4).group);
    expect(groups.filter((g) => g === 'cross')).toHaveLength(6);
    expect(groups.filter((g) => g === 'dot')).toHaveLength(3);
  });
});

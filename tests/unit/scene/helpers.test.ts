// @vitest-environment happy-dom
import { describe, expect, test, vi } from 'vitest';
import { Quaternion } from '../../../src/math';
import { formatNumber, slider } from '../../../src/scene/controls';
import { quaternionReadout } from '../../../src/scene/readouts';
import { createLayout } from '../../../src/scene/layout';
import { screenBasis, trackballDelta, trackballKey } from '../../../src/scene/trackball';
import { stateFromAttributes } from '../../../src/demos/element';

describe('trackball', () => {
  const basis = screenBasis({ x: 0, y: 0, z: 5 }); // camera on +Z looking at the origin
  test('the screen basis of a camera on +Z is right = +X, up = +Y', () => {
    expect(basis.right.x).toBeCloseTo(1, 12);
    expect(basis.up.y).toBeCloseTo(1, 12);
  });
  test('no movement gives the identity', () => {
    expect(trackballDelta(0, 0, 400, basis).equals(Quaternion.identity())).toBe(true);
  });
  test('dragging right by half the view height turns the near side (+Z) to the right (+X) by 90°', () => {
    const v = trackballDelta(200, 0, 400, basis).rotate({ x: 0, y: 0, z: 1 });
    expect(v.x).toBeCloseTo(1, 12);
    expect(v.z).toBeCloseTo(0, 12);
  });
  test('dragging down turns the top (+Y) towards the viewer (+Z)', () => {
    const v = trackballDelta(0, 200, 400, basis).rotate({ x: 0, y: 1, z: 0 });
    expect(v.z).toBeCloseTo(1, 12);
  });
  test('a full view height of drag is a half turn', () => {
    expect(trackballDelta(0, 400, 400, basis).toAxisAngle().angle).toBeCloseTo(Math.PI, 12);
  });
  test('arrow keys turn by 5°, 15° with Shift; other keys do nothing', () => {
    expect(trackballKey('ArrowLeft', false, basis)!.toAxisAngle().angle).toBeCloseTo((5 * Math.PI) / 180, 12);
    expect(trackballKey('ArrowUp', true, basis)!.toAxisAngle().angle).toBeCloseTo((15 * Math.PI) / 180, 12);
    expect(trackballKey('a', false, basis)).toBeNull();
  });
});

describe('controls and readouts', () => {
  test('formatNumber uses a true minus sign and never shows −0', () => {
    expect(formatNumber(-0.00001, 3)).toBe('0.000');
    expect(formatNumber(-1.5, 1)).toBe('−1.5');
    expect(formatNumber(2, 0)).toBe('2');
  });
  test('a slider shows its label, its value with the unit, and tells screen readers the unit in words', () => {
    const onInput = vi.fn();
    const s = slider({ label: 'Angle α', min: -180, max: 180, step: 1, value: 30, onInput });
    document.body.append(s.element);
    expect(s.element.querySelector('label')!.textContent).toBe('Angle α');
    expect(s.element.querySelector('label')!.getAttribute('for')).toBe(s.input.id);
    expect(s.element.querySelector('.demo-slider-value')!.textContent).toBe('30°');
    expect(s.input.getAttribute('aria-valuetext')).toBe('30 degrees');
    s.input.value = '-45';
    s.input.dispatchEvent(new Event('input'));
    expect(onInput).toHaveBeenCalledWith(-45);
    expect(s.element.querySelector('.demo-slider-value')!.textContent).toBe('−45°');
    s.set(10);
    expect(onInput).toHaveBeenCalledTimes(1);
    expect(s.value).toBe(10);
  });
  test('a quaternion readout labels its components x y z w in that order', () => {
    const r = quaternionReadout('q');
    r.setQuaternion(new Quaternion(0, Math.SQRT1_2, 0, Math.SQRT1_2));
    const labels = [...r.element.querySelectorAll('.demo-readout-label')].map((e) => e.textContent);
    expect(labels).toEqual(['x', 'y', 'z', 'w']);
    expect(r.element.textContent).toContain('y 0.7071');
  });
  test('the layout names its region and links the description to the figure', () => {
    const host = document.createElement('div');
    const layout = createLayout(host, { label: 'Test demo', embedded: true, viewCaptions: ['A', 'B'] });
    layout.describe('Two views.');
    expect(layout.views).toHaveLength(2);
    expect(layout.root.getAttribute('aria-label')).toBe('Test demo');
    const id = layout.figure.getAttribute('aria-describedby')!;
    expect(host.querySelector(`#${id}`)!.textContent).toBe('Two views.');
    layout.remove();
    expect(host.children).toHaveLength(0);
  });
});

describe('<rotation-demo> attributes', () => {
  test('every attribute but name, class, id, style, aria-* and data-* is demo state', () => {
    const el = document.createElement('div');
    for (const [k, v] of Object.entries({ name: 'gimbal-lock', seq: 'ZXZ', b: '0', class: 'x', 'aria-label': 'l', 'data-state': 'm' })) el.setAttribute(k, v);
    expect(stateFromAttributes(el)).toEqual({ seq: 'ZXZ', b: '0' });
  });
});

// @vitest-environment happy-dom
import { describe, expect, test } from 'vitest';
import { defineLectureWidgets } from '../../../src/lecture/widgets';
import { buildCalculator } from '../../../src/lecture/quaternion-calculator';

defineLectureWidgets();

function mount(html: string): HTMLElement {
  const host = document.createElement('div');
  document.body.replaceChildren(host);
  // Test fixture markup, built with DOM calls like the build-rendered slide HTML would produce.
  const template = document.createElement('template');
  template.content.append(...new DOMParser().parseFromString(html, 'text/html').body.childNodes);
  host.append(template.content);
  return host;
}

describe('<quaternion-product-table>', () => {
  test('units mode: 16 cells; focusing a cell explains it', () => {
    const host = mount('<quaternion-product-table mode="units"></quaternion-product-table>');
    const cells = [...host.querySelectorAll<HTMLButtonElement>('button.pt-cell')];
    expect(cells).toHaveLength(16);
    const ij = cells.find((c) => c.getAttribute('aria-label') === 'i·j = k')!;
    const ji = cells.find((c) => c.getAttribute('aria-label') === 'j·i = −k')!;
    expect(ij.textContent).toBe('k');
    ij.dispatchEvent(new Event('focus'));
    expect(host.querySelector('.pt-detail')!.textContent).toContain('i·j = k');
    expect(host.querySelector('.pt-detail')!.textContent).toContain('ijk = −1');
    ji.dispatchEvent(new Event('mouseenter'));
    expect(host.querySelector('.pt-detail-title')!.textContent).toBe('j·i = −k');
    expect(ji.classList.contains('active')).toBe(true);
    expect(ij.classList.contains('active')).toBe(false);
  });

  test('arrow keys move the focus between cells', () => {
    const host = mount('<quaternion-product-table mode="units"></quaternion-product-table>');
    const cell = (label: string) => [...host.querySelectorAll<HTMLButtonElement>('button.pt-cell')].find((c) => c.getAttribute('aria-label') === label)!;
    cell('i·j = k').focus();
    cell('i·j = k').dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowDown', bubbles: true }));
    expect(document.activeElement).toBe(cell('j·j = −1'));
    cell('j·j = −1').dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowLeft', bubbles: true }));
    expect(document.activeElement).toBe(cell('j·i = −k'));
    expect(host.querySelector('.pt-detail-title')!.textContent).toBe('j·i = −k');
  });

  test('groups mode: picking w⃗ × v⃗ highlights exactly the six cross-product terms', () => {
    const host = mount('<quaternion-product-table mode="groups"></quaternion-product-table>');
    const cross = [...host.querySelectorAll<HTMLButtonElement>('.pt-group')].find((b) => b.textContent === 'w⃗ × v⃗')!;
    cross.click();
    expect(cross.getAttribute('aria-pressed')).toBe('true');
    expect(host.querySelectorAll('td.in-group')).toHaveLength(6);
    expect(host.querySelector('.pt-detail')!.textContent).toContain('cross product');
    cross.click();
    expect(host.querySelectorAll('td.in-group')).toHaveLength(0);
  });
});

describe('<lecture-steps>', () => {
  test('reveals the list one step at a time, and Show all shows every step', () => {
    const host = mount('<lecture-steps><ol><li>one</li><li>two</li><li>three</li></ol></lecture-steps>');
    const items = [...host.querySelectorAll('li')];
    const [prev, next, all] = [...host.querySelectorAll('button')];
    expect(items.map((li) => li.hidden)).toEqual([false, true, true]);
    expect(prev.disabled).toBe(true);
    next.click();
    expect(items.map((li) => li.hidden)).toEqual([false, false, true]);
    expect(host.querySelector('.steps-status')!.textContent).toBe('Step 2 of 3');
    all.click();
    expect(items.every((li) => !li.hidden)).toBe(true);
    expect(next.disabled).toBe(true);
  });
});

describe('the quaternion calculator', () => {
  test('multiplies with src/math and shows both orders', () => {
    const host = document.createElement('div');
    document.body.replaceChildren(host);
    buildCalculator(host);
    const [p, q] = [...host.querySelectorAll('input')];
    p.value = 'i';
    q.value = 'j';
    p.dispatchEvent(new Event('input'));
    expect(host.querySelector('[data-testid="pq"]')!.textContent).toBe('k');
    expect(host.querySelector('[data-testid="qp"]')!.textContent).toBe('−k');
    expect(host.textContent).toContain('not commutative');
  });
  test('unreadable input is marked and explained, and no product is shown', () => {
    const host = document.createElement('div');
    document.body.replaceChildren(host);
    buildCalculator(host);
    const [p] = [...host.querySelectorAll('input')];
    p.value = '2x';
    p.dispatchEvent(new Event('input'));
    expect(p.getAttribute('aria-invalid')).toBe('true');
    expect(host.querySelector('.qcalc-msg')!.textContent).toMatch(/Cannot read this: unknown name "x" at character 2/);
    expect(host.querySelector('[data-testid="pq"]')).toBeNull();
  });
});

// @vitest-environment happy-dom
import { describe, expect, test } from 'vitest';
import { Quaternion } from '../../../../src/math';
import { mount } from '../../../../src/demos/playground/view';

// The page wiring without a browser (no WebGL here: the stage shows its message, the fields still work).

async function setup(state: Record<string, string>, embedded = false) {
  const host = document.createElement('div');
  document.body.append(host);
  // A 3D demo's mount waits for its stage's context to be prepared (none here) and for the next task.
  const handle = await mount(host, { embedded, state });
  const boxes = (id: string) => [...host.querySelectorAll<HTMLInputElement>(`fieldset[data-field="${id}"] input`)];
  const values = (id: string) => boxes(id).map((i) => i.value);
  const type = (id: string, index: number, text: string) => {
    const input = boxes(id)[index]!;
    input.value = text;
    input.dispatchEvent(new Event('input', { bubbles: true }));
  };
  return { host, handle, boxes, values, type };
}

describe('playground page wiring', () => {
  test('a valid edit in one field updates all the others', async () => {
    const p = await setup({ q: '0,0,0,1' });
    expect(p.values('rpy')).toEqual(['0', '0', '0']);
    p.type('rpy', 0, '90');
    expect(p.values('components')).toEqual(['0', '0.7071', '0', '0.7071']);
    expect(p.values('axisAngle')).toEqual(['0', '1', '0', '90']);
    expect(p.values('algebraic')).toEqual(['0.7071 j + 0.7071']);
    expect(p.host.querySelector('[data-engine="unreal"]')!.textContent).toContain('FRotator(0.0, -90.0, 0.0)');
    p.handle.dispose();
    expect(p.host.children).toHaveLength(0);
  });

  test('an invalid edit is marked and described in its field only', async () => {
    const p = await setup({ q: '0,0.70710678,0,0.70710678' });
    const before = p.values('matrix');
    p.type('axisAngle', 3, '9O');
    const box = p.boxes('axisAngle')[3]!;
    expect(box.getAttribute('aria-invalid')).toBe('true');
    const message = p.host.querySelector(`#${box.getAttribute('aria-describedby')}`)!;
    expect(message.textContent).toMatch(/angle: "9O" is not a number/);
    expect(p.values('matrix')).toEqual(before);
    p.handle.dispose();
  });

  test('untouched boxes keep their full precision, not the rounded text they show', async () => {
    const p = await setup({ q: '0.1,0.2,0.3,0.9' });
    const exact = Quaternion.fromArray([0.1, 0.2, 0.3, 0.9]).normalize().toMatrix3().toRows().flat();
    // Type the first entry to 12 decimals. Had the other eight been read from their 4-decimal text,
    // the matrix would be off by ~1e-4 and the field would say "Nearly a rotation"; with their exact
    // values it is a rotation to 1e-12 and no note appears.
    p.type('matrix', 0, exact[0]!.toFixed(12));
    const message = p.host.querySelector('fieldset[data-field="matrix"] .pg-message') as HTMLElement;
    expect(message.hidden).toBe(true);
    expect(message.textContent).toBe('');
    // Rounded text typed by hand in a second box does get the note.
    p.type('matrix', 1, p.values('matrix')[1]!.slice(0, -1));
    expect(message.textContent).toMatch(/Nearly a rotation/);
    p.handle.dispose();
  });

  test('embedded in a slide: engines folded away, the address left alone', async () => {
    const before = location.href;
    const p = await setup({ q: '0,1,0,0' }, true);
    expect(p.host.querySelector('details.pg-engines')).not.toBeNull();
    p.type('rpy', 0, '45');
    expect(location.href).toBe(before);
    p.handle.dispose();
  });
});

describe('dragging the model', () => {
  test('each move turns the model at once and writes every field at the end of that frame, as a typed edit would', async () => {
    const { vi } = await import('vitest');
    const frames: FrameRequestCallback[] = [];
    vi.stubGlobal('requestAnimationFrame', (cb: FrameRequestCallback) => frames.push(cb));
    vi.stubGlobal('cancelAnimationFrame', () => {});
    try {
      const p = await setup({ q: '0,0,0,1' });
      const runFrames = () => { for (const f of frames.splice(0)) f(16); };
      runFrames();
      const view = p.host.querySelector<HTMLElement>('[data-drag="trackball"]')!;
      Object.defineProperty(view, 'clientHeight', { value: 400 });
      const figure = view.closest<HTMLElement>('[data-model-quaternion]') ?? p.host.querySelector<HTMLElement>('[data-model-quaternion]')!;
      const pointer = (type: string, x: number, y: number) => view.dispatchEvent(new PointerEvent(type, { bubbles: true, button: 0, pointerId: 1, clientX: x, clientY: y }));
      pointer('pointerdown', 100, 100);
      pointer('pointermove', 140, 110);
      // The model follows the move now; the boxes wait for the frame.
      const q = figure.dataset.modelQuaternion!.split(',').map(Number);
      expect(q[3]).toBeLessThan(0.9999);
      expect(p.values('components')).toEqual(['0', '0', '0', '1']);
      pointer('pointermove', 180, 130); // a second move before the frame: the frame shows the latest
      expect(frames.length).toBeGreaterThan(0);
      runFrames();
      const latest = figure.dataset.modelQuaternion!.split(',').map(Number);
      const shown = p.values('components').map(Number);
      shown.forEach((v, i) => expect(Math.abs(v - latest[i]!)).toBeLessThanOrEqual(5e-5));
      // Every other field agrees with the components: the same as after typing them in.
      const afterDrag = ['axisAngle', 'rotationVector', 'euler', 'matrix', 'rpy', 'algebraic'].map((id) => p.values(id));
      p.type('components', 0, p.values('components')[0]!);
      expect(['axisAngle', 'rotationVector', 'euler', 'matrix', 'rpy', 'algebraic'].map((id) => p.values(id))).toEqual(afterDrag);
      pointer('pointerup', 180, 130);
      p.handle.dispose();
    } finally {
      vi.unstubAllGlobals();
    }
  });
});

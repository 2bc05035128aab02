// @vitest-environment happy-dom
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { PerspectiveCamera } from 'three';
import { Vec3 } from '../../../src/math';
import {
  KEY_STEP,
  KEY_STEP_SHIFT,
  MAX_ELEVATION,
  OrbitModel,
  anglesOf,
  clampElevation,
  createOrbit,
  directionOf,
  leaveOrbit,
  recordPose,
  type OrbitAngles,
} from '../../../src/scene/orbit';

const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
const elevation = fc.double({ min: -MAX_ELEVATION, max: MAX_ELEVATION, noNaN: true });
const home = fc.record({ azimuth: angle, elevation });
/** A drag of up to a view height in each direction, in a view 100…900 px tall. */
const drag = fc.record({ dx: fc.double({ min: -900, max: 900, noNaN: true }), dy: fc.double({ min: -900, max: 900, noNaN: true }), height: fc.double({ min: 100, max: 900, noNaN: true }) });
const KEYS = ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown'] as const;
const step = fc.oneof(
  drag.map((d) => ({ kind: 'drag' as const, ...d })),
  fc.record({ kind: fc.constant('key' as const), key: fc.constantFrom(...KEYS), shift: fc.boolean() }),
);

/** The angle between two directions, radians. */
const apart = (a: OrbitAngles, b: OrbitAngles): number => directionOf(a).angleTo(directionOf(b));

describe('orbit angles', () => {
  test('directionOf is a unit vector with the elevation as its height and the azimuth from +Z towards +X', () => {
    const d = directionOf({ azimuth: Math.PI / 2, elevation: Math.PI / 6 });
    expect(d.x).toBeCloseTo(Math.cos(Math.PI / 6), 12);
    expect(d.y).toBeCloseTo(0.5, 12);
    expect(d.z).toBeCloseTo(0, 12);
    expect(directionOf({ azimuth: 0, elevation: 0 }).equals(new Vec3(0, 0, 1), 1e-12)).toBe(true);
  });

  test('anglesOf inverts directionOf (any direction short of the poles)', () => {
    fc.assert(
      fc.property(home, (a) => {
        const back = anglesOf(directionOf(a).scale(3.7));
        expect(back.azimuth).toBeCloseTo(a.azimuth, 9);
        expect(back.elevation).toBeCloseTo(a.elevation, 9);
      }),
    );
  });

  test('clampElevation keeps the camera short of the poles', () => {
    expect(clampElevation(2)).toBe(MAX_ELEVATION);
    expect(clampElevation(-2)).toBe(-MAX_ELEVATION);
    expect(clampElevation(0.3)).toBe(0.3);
  });
});

describe('OrbitModel', () => {
  test('the elevation stays within ±MAX_ELEVATION whatever the drags and keys', () => {
    fc.assert(
      fc.property(home, fc.array(step, { maxLength: 30 }), (h, steps) => {
        const model = new OrbitModel(h);
        for (const s of steps) {
          if (s.kind === 'drag') model.drag(s.dx, s.dy, s.height);
          else model.key(s.key, s.shift);
          expect(Math.abs(model.current.elevation)).toBeLessThanOrEqual(MAX_ELEVATION + 1e-12);
          expect(Math.abs(model.current.azimuth)).toBeLessThanOrEqual(Math.PI + 1e-12);
        }
      }),
    );
  });

  test('Reset (and the Home key) returns exactly to the default camera direction', () => {
    fc.assert(
      fc.property(home, fc.array(step, { minLength: 1, maxLength: 20 }), fc.boolean(), (h, steps, byKey) => {
        const model = new OrbitModel(h);
        for (const s of steps) {
          if (s.kind === 'drag') model.drag(s.dx, s.dy, s.height);
          else model.key(s.key, s.shift);
        }
        if (byKey) expect(model.key('Home')).toBe(true);
        else model.reset();
        expect(model.current).toEqual(model.home);
        expect(model.turned).toBe(false);
        expect(model.directionFor(h).equals(directionOf(h), 1e-12)).toBe(true);
      }),
    );
  });

  test('a drag then the opposite drag comes back to the start (when the first stays clear of the clamp)', () => {
    fc.assert(
      fc.property(home, drag, (h, d) => {
        const model = new OrbitModel(h);
        const wanted = h.elevation + (Math.PI * d.dy) / d.height;
        fc.pre(Math.abs(wanted) < MAX_ELEVATION - 1e-9);
        model.drag(d.dx, d.dy, d.height);
        model.drag(-d.dx, -d.dy, d.height);
        expect(apart(model.current, model.home)).toBeLessThan(1e-9);
      }),
    );
  });

  test('a sideways drag turns about world up only (the camera keeps its height); 180° per view height', () => {
    fc.assert(
      fc.property(home, fc.double({ min: -400, max: 400, noNaN: true }), (h, dx) => {
        const model = new OrbitModel(h);
        model.drag(dx, 0, 400);
        expect(model.current.elevation).toBeCloseTo(model.home.elevation, 12);
        expect(directionOf(model.current).y).toBeCloseTo(directionOf(model.home).y, 12);
        expect(Math.abs(Math.cos(model.turn.azimuth) - Math.cos((Math.PI * dx) / 400))).toBeLessThan(1e-9);
      }),
    );
  });

  test('dragging right swings the scene right: the camera goes round to the left (azimuth down)', () => {
    const model = new OrbitModel({ azimuth: 0, elevation: 0 });
    model.drag(100, 0, 400);
    expect(model.turn.azimuth).toBeCloseTo(-Math.PI / 4, 12);
    model.drag(0, 100, 400); // dragging down raises the camera
    expect(model.current.elevation).toBeCloseTo(Math.PI / 4, 12);
  });

  test('arrow keys step 5° (15° with Shift) as a drag that way would, and undo each other', () => {
    const model = new OrbitModel({ azimuth: 0.2, elevation: 0.1 });
    expect(model.key('ArrowLeft')).toBe(true);
    expect(model.turn.azimuth).toBeCloseTo(KEY_STEP, 12);
    expect(model.key('ArrowRight', true)).toBe(true);
    expect(model.turn.azimuth).toBeCloseTo(KEY_STEP - KEY_STEP_SHIFT, 12);
    expect(model.key('ArrowDown')).toBe(true);
    expect(model.turn.elevation).toBeCloseTo(KEY_STEP, 12);
    expect(model.key('ArrowUp')).toBe(true);
    expect(model.key('ArrowLeft', true)).toBe(true);
    expect(model.key('ArrowRight')).toBe(true);
    expect(model.turned).toBe(false);
    expect(model.key('a')).toBe(false);
    expect(model.key('Enter')).toBe(false);
  });

  test('a new home keeps the turn on top of it, clamped', () => {
    const model = new OrbitModel({ azimuth: 0, elevation: 0 });
    model.turnBy(0.5, 0.4);
    model.setHome({ azimuth: 1, elevation: 1.2 });
    expect(model.current.azimuth).toBeCloseTo(1.5, 12);
    expect(model.current.elevation).toBe(MAX_ELEVATION);
  });
});

describe('createOrbit (the controller on the views)', () => {
  function setup(count = 2) {
    let renders = 0;
    const removers: (() => void)[] = [];
    const orbit = createOrbit({
      requestRender: () => void renders++,
      listen: (target, type, handler, options) => {
        target.addEventListener(type, handler, options);
        removers.push(() => target.removeEventListener(type, handler, options));
      },
    });
    const views = Array.from({ length: count }, (_, i) => {
      const element = document.createElement('div');
      element.innerHTML = `<span class="demo-view-caption">View ${i + 1}</span>`;
      Object.defineProperty(element, 'clientHeight', { value: 400 });
      document.body.append(element);
      const camera = new PerspectiveCamera();
      camera.position.set(0, 0, 5);
      recordPose(camera, { position: { x: 0, y: 0, z: 5 }, target: { x: 0, y: 0, z: 0 } });
      const view = { element, camera };
      orbit.add(view);
      return view;
    });
    return { orbit, views, renders: () => renders };
  }
  const pointer = (type: string, x: number, y: number) => new PointerEvent(type, { clientX: x, clientY: y, pointerId: 1, button: 0, pointerType: 'mouse', bubbles: true });

  test('the first view is the one tab stop, named with how to turn it; the others can be dragged', () => {
    const { views } = setup(2);
    expect(views[0]!.element.tabIndex).toBe(0);
    expect(views[0]!.element.getAttribute('aria-label')).toMatch(/^View 1: drag, or use the arrow keys, to turn the view.*Home.*all 2 views turn together/);
    expect(views[1]!.element.hasAttribute('tabindex')).toBe(false);
    expect(views.map((v) => v.element.dataset.orbit)).toEqual(['home', 'home']);
  });

  test('a drag on any view turns the cameras of all of them about their target, and asks for a frame', () => {
    const { orbit, views, renders } = setup(2);
    const before = renders();
    views[1]!.element.dispatchEvent(pointer('pointerdown', 100, 100));
    views[1]!.element.dispatchEvent(pointer('pointermove', 200, 100));
    views[1]!.element.dispatchEvent(pointer('pointerup', 200, 100));
    expect(renders()).toBeGreaterThan(before);
    for (const view of views) {
      orbit.aim(view);
      expect(view.element.dataset.orbit).toBe('turned');
      // 100 px of 400: 45° about world up, at the same distance and height.
      expect(view.camera.position.length()).toBeCloseTo(5, 9);
      expect(view.camera.position.y).toBeCloseTo(0, 9);
      expect(view.camera.position.x).toBeCloseTo(-5 * Math.SQRT1_2, 9);
    }
    expect(views[0]!.element.dataset.orbitTurn).toBe('-45.0,0.0');
  });

  test('the Reset view button shows once turned, and puts every camera back where the demo placed it', () => {
    const { orbit, views } = setup(2);
    const reset = views[0]!.element.querySelector<HTMLButtonElement>('.demo-orbit-reset')!;
    expect(reset.hidden).toBe(true);
    views[0]!.element.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowDown', bubbles: true }));
    expect(reset.hidden).toBe(false);
    orbit.aim(views[0]!);
    expect(views[0]!.camera.position.y).toBeGreaterThan(0.1);
    reset.click();
    expect(reset.hidden).toBe(true);
    for (const view of views) {
      orbit.aim(view);
      expect(view.camera.position.distanceTo({ x: 0, y: 0, z: 5 } as never)).toBeLessThan(1e-9);
      expect(view.element.dataset.orbit).toBe('home');
    }
  });

  test('a view that becomes a control (leaveOrbit) no longer turns, and the next view takes the keys', () => {
    const { orbit, views } = setup(2);
    leaveOrbit(views[0]!.element);
    expect(views[0]!.element.hasAttribute('tabindex')).toBe(false);
    expect(views[0]!.element.querySelector('.demo-orbit-reset')).toBeNull();
    expect(views[1]!.element.querySelector('.demo-orbit-reset')).not.toBeNull();
    expect(views[1]!.element.tabIndex).toBe(0);
    views[1]!.element.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowLeft', bubbles: true }));
    orbit.aim(views[0]!);
    expect(views[0]!.camera.position.z).toBeCloseTo(5, 12);
    orbit.aim(views[1]!);
    expect(views[1]!.camera.position.x).toBeGreaterThan(0.1);
  });

  test('a new pose from the demo (placeCamera again) is the new home, and the turn stays on top of it', () => {
    const { orbit, views } = setup(1);
    const view = views[0]!;
    orbit.aim(view);
    view.element.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowLeft', shiftKey: true, bubbles: true }));
    recordPose(view.camera, { position: { x: 5, y: 0, z: 0 }, target: { x: 0, y: 0, z: 0 } });
    orbit.aim(view);
    // From +X, 15° further round to the left (towards −Z).
    const d = view.camera.position.clone().normalize();
    expect(d.x).toBeCloseTo(Math.cos((15 * Math.PI) / 180), 9);
    expect(d.z).toBeCloseTo(-Math.sin((15 * Math.PI) / 180), 9);
  });
});

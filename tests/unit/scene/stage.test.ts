// @vitest-environment happy-dom
import { afterEach, beforeEach, describe, expect, test, vi } from 'vitest';
import { BoxGeometry, CanvasTexture, Group, Mesh, MeshStandardMaterial } from 'three';
import { createStage, demoStats, disposeObject, NO_WEBGL_MESSAGE } from '../../../src/scene/stage';

describe('createStage without WebGL (happy-dom has none)', () => {
  let frames: FrameRequestCallback[];
  beforeEach(() => {
    frames = [];
    vi.stubGlobal('requestAnimationFrame', (cb: FrameRequestCallback) => frames.push(cb));
    vi.stubGlobal('cancelAnimationFrame', () => {});
    // The probe must see "no context" exactly as a browser with WebGL disabled does.
    vi.spyOn(HTMLCanvasElement.prototype, 'getContext').mockReturnValue(null);
  });
  afterEach(() => {
    vi.unstubAllGlobals();
    vi.restoreAllMocks();
  });

  test('says in words that WebGL is missing, with role=status, and does not throw', () => {
    const figure = document.createElement('div');
    const stage = createStage(figure, { label: 'test figure' });
    expect(stage.available).toBe(false);
    expect(stage.renderer).toBeNull();
    const status = figure.querySelector('[role="status"]');
    expect(status?.textContent).toBe(NO_WEBGL_MESSAGE);
    expect(figure.querySelector('canvas')).toBeNull();
    expect(figure.dataset.context).toBe('none');
    stage.dispose();
    expect(figure.querySelector('[role="status"]')).toBeNull();
  });

  test('requestRender coalesces many calls into one animation frame', () => {
    const stage = createStage(document.createElement('div'), { label: 'x' });
    stage.requestRender();
    stage.requestRender();
    stage.requestRender();
    expect(frames).toHaveLength(1);
    frames.shift()!(16);
    expect(frames).toHaveLength(0); // nothing changed: no further frames
    stage.requestRender();
    expect(frames).toHaveLength(1);
    stage.dispose();
  });

  test('afterDraw asks for a frame and runs once at its end, also without WebGL; dispose drops it', () => {
    const stage = createStage(document.createElement('div'), { label: 'x' });
    const calls: string[] = [];
    stage.afterDraw(() => calls.push('a'));
    stage.afterDraw(() => {
      calls.push('b');
      stage.afterDraw(() => calls.push('c')); // asked for during a frame: the next frame's
    });
    expect(frames).toHaveLength(1);
    frames.shift()!(16);
    expect(calls).toEqual(['a', 'b']);
    expect(frames).toHaveLength(1);
    frames.shift()!(32);
    expect(calls).toEqual(['a', 'b', 'c']);
    expect(frames).toHaveLength(0);
    stage.afterDraw(() => calls.push('never'));
    stage.dispose();
    for (const f of frames.splice(0)) f(48);
    stage.afterDraw(() => calls.push('never'));
    expect(calls).toEqual(['a', 'b', 'c']);
  });

  test('animate runs its step every frame until it returns false, then stops asking for frames', () => {
    const stage = createStage(document.createElement('div'), { label: 'x' });
    let calls = 0;
    stage.animate(() => ++calls < 3);
    for (let t = 16; frames.length > 0; t += 16) frames.shift()!(t);
    expect(calls).toBe(3);
    expect(frames).toHaveLength(0);
    stage.dispose();
  });

  test('an animation step that asks for a render still draws once per frame (no doubling)', () => {
    const stage = createStage(document.createElement('div'), { label: 'x' });
    let calls = 0;
    stage.animate(() => {
      stage.requestRender();
      stage.requestRender();
      return ++calls < 5;
    });
    for (let t = 16; frames.length > 0; t += 16) {
      expect(frames).toHaveLength(1);
      frames.shift()!(t);
    }
    expect(calls).toBe(5);
    stage.dispose();
  });

  test('the stop function of animate ends the animation', () => {
    const stage = createStage(document.createElement('div'), { label: 'x' });
    let calls = 0;
    const stop = stage.animate(() => {
      calls++;
      return true;
    });
    frames.shift()!(16);
    stop();
    while (frames.length) frames.shift()!(32);
    expect(calls).toBe(1);
    stage.dispose();
  });

  test('dispose removes listeners registered with listen and disposes tracked resources', () => {
    const stage = createStage(document.createElement('div'), { label: 'x' });
    const target = document.createElement('button');
    const handler = vi.fn();
    stage.listen(target, 'click', handler);
    const resource = { dispose: vi.fn() };
    stage.track(resource);
    target.click();
    stage.dispose();
    target.click();
    expect(handler).toHaveBeenCalledTimes(1);
    expect(resource.dispose).toHaveBeenCalledTimes(1);
  });

  test('after dispose, requestRender asks for no frame', () => {
    const stage = createStage(document.createElement('div'), { label: 'x' });
    stage.dispose();
    stage.requestRender();
    expect(frames).toHaveLength(0);
  });

  test('views get a scene and a camera', () => {
    const figure = document.createElement('div');
    const stage = createStage(figure, { label: 'x' });
    const view = stage.addView(figure.appendChild(document.createElement('div')));
    expect(view.scene.isScene).toBe(true);
    expect(view.camera.isPerspectiveCamera).toBe(true);
    stage.dispose();
  });

  test('demoStats is shared on window for the benchmarks', () => {
    expect(window.__demoStats).toBe(demoStats());
    expect(demoStats().frames).toBeGreaterThanOrEqual(0);
  });
});

describe('disposeObject', () => {
  test('disposes every geometry, material and texture below the root', () => {
    const texture = new CanvasTexture(document.createElement('canvas'));
    const material = new MeshStandardMaterial({ map: texture });
    const geometry = new BoxGeometry();
    const group = new Group();
    group.add(new Group().add(new Mesh(geometry, material)));
    const disposed: string[] = [];
    geometry.addEventListener('dispose', () => disposed.push('geometry'));
    material.addEventListener('dispose', () => disposed.push('material'));
    texture.addEventListener('dispose', () => disposed.push('texture'));
    disposeObject(group);
    expect(disposed.sort()).toEqual(['geometry', 'material', 'texture']);
  });
});

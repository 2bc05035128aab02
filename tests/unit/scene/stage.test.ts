// @vitest-environment happy-dom
import { afterEach, beforeEach, describe, expect, test, vi } from 'vitest';
import { BoxGeometry, CanvasTexture, Group, Mesh, MeshStandardMaterial } from 'three';
import {
  createStage,
  demoStats,
  disposeObject,
  NO_WEBGL_MESSAGE,
  prepareStage,
  SHADER_LINK_MS,
  SHADER_POLL_MS,
  SHADER_WAIT_MS,
  waitForShaders,
} from '../../../src/scene/stage';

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

  test('prepareStage without WebGL holds nothing: the stage after it still says WebGL is missing', () => {
    const live = demoStats().liveContexts;
    prepareStage();
    expect(demoStats().liveContexts).toBe(live);
    const figure = document.createElement('div');
    const stage = createStage(figure, { label: 'x' });
    expect(stage.available).toBe(false);
    expect(figure.querySelector('[role="status"]')?.textContent).toBe(NO_WEBGL_MESSAGE);
    stage.dispose();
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

describe('waitForShaders (no KHR_parallel_shader_compile: the links are not reported)', () => {
  /** A WebGL 2 stand-in whose fence signals when `signal()` is called. */
  function fakeGl() {
    let signalled = false;
    let lost = false;
    const calls: string[] = [];
    const gl = {
      SYNC_GPU_COMMANDS_COMPLETE: 0x9117,
      SYNC_STATUS: 0x9114,
      SIGNALED: 0x9119,
      UNSIGNALED: 0x9118,
      fenceSync: () => (calls.push('fenceSync'), { fence: true }),
      flush: () => void calls.push('flush'),
      getSyncParameter: () => (signalled ? 0x9119 : 0x9118),
      deleteSync: () => void calls.push('deleteSync'),
      isContextLost: () => lost,
    };
    return { gl: gl as unknown as WebGL2RenderingContext, calls, signal: () => (signalled = true), lose: () => (lost = true) };
  }
  beforeEach(() => void vi.useFakeTimers());
  afterEach(() => void vi.useRealTimers());

  test('waits for the fence, then SHADER_LINK_MS per program, then calls done once and frees the fence', () => {
    const { gl, calls, signal } = fakeGl();
    const done = vi.fn();
    waitForShaders(gl, 4, done);
    expect(calls).toEqual(['fenceSync', 'flush']);
    vi.advanceTimersByTime(200);
    expect(done).not.toHaveBeenCalled(); // the fence has not signalled
    signal();
    vi.advanceTimersByTime(SHADER_POLL_MS);
    vi.advanceTimersByTime(4 * SHADER_LINK_MS - SHADER_POLL_MS);
    expect(done).not.toHaveBeenCalled(); // the links' time is not over yet
    vi.advanceTimersByTime(2 * SHADER_POLL_MS);
    expect(done).toHaveBeenCalledTimes(1);
    expect(calls).toEqual(['fenceSync', 'flush', 'deleteSync']);
    vi.advanceTimersByTime(SHADER_WAIT_MS);
    expect(done).toHaveBeenCalledTimes(1);
  });

  test('never waits longer than SHADER_WAIT_MS in all, even if the fence never signals', () => {
    const { gl } = fakeGl();
    const done = vi.fn();
    waitForShaders(gl, 50, done);
    vi.advanceTimersByTime(SHADER_WAIT_MS - SHADER_POLL_MS);
    expect(done).not.toHaveBeenCalled();
    vi.advanceTimersByTime(2 * SHADER_POLL_MS);
    expect(done).toHaveBeenCalledTimes(1);
  });

  test('a lost context ends the wait at the next poll, without touching the fence', () => {
    const { gl, calls, lose } = fakeGl();
    const done = vi.fn();
    waitForShaders(gl, 6, done);
    lose();
    vi.advanceTimersByTime(SHADER_POLL_MS);
    expect(done).toHaveBeenCalledTimes(1);
    expect(calls).not.toContain('deleteSync');
  });
});

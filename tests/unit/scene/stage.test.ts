// @vitest-environment happy-dom
import { afterEach, beforeEach, describe, expect, test, vi } from 'vitest';
import { BoxGeometry, CanvasTexture, Group, Mesh, MeshStandardMaterial } from 'three';
import {
  createStage,
  demoStats,
  disposeObject,
  NO_WEBGL_MESSAGE,
  prepareStage,
  runSlice,
  SHADER_LINK_MS,
  SHADER_POLL_MS,
  SHADER_WAIT_MS,
  waitForShaders,
  wantsAntialias,
  NO_MSAA_FROM_PIXEL_RATIO,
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

  test('prepareStage opens the context at once and sets up the renderer in the next task; a second call meanwhile opens nothing more', async () => {
    // A stand-in context that records what three.js asks of it (three.js cannot set up on it, so no
    // renderer is kept: the point here is when it is asked).
    const asked: string[] = [];
    const fakeGl = new Proxy({}, { get: (_target, key) => (asked.push(String(key)), () => null) });
    const getContext = vi.spyOn(HTMLCanvasElement.prototype, 'getContext').mockReturnValue(fakeGl as unknown as RenderingContext);
    const live = demoStats().liveContexts;
    const first = prepareStage();
    expect(getContext).toHaveBeenCalledTimes(1);
    expect(getContext.mock.calls[0]![0]).toBe('webgl2');
    expect(asked).toEqual([]); // the renderer waits for the next task
    const second = prepareStage();
    expect(second).toBe(first);
    expect(getContext).toHaveBeenCalledTimes(1);
    await Promise.resolve();
    expect(asked).toEqual([]); // not a microtask later either
    await first;
    expect(asked.length).toBeGreaterThan(0); // three.js's WebGLRenderer was set up on the context
    expect(demoStats().liveContexts).toBe(live); // it failed on the stand-in, so nothing is held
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

describe('runSlice (the work of the first picture in short tasks)', () => {
  test('runs items in order until the budget is spent, at least one per call, and says when the queue is empty', () => {
    let clock = 0;
    const now = (): number => clock;
    const queue = [5, 5, 5, 5, 30, 1];
    const ran: number[] = [];
    const run = (cost: number): void => {
      ran.push(cost);
      clock += cost;
    };
    expect(runSlice(queue, run, 12, now)).toBe(false);
    expect(ran).toEqual([5, 5, 5]); // 15 ms ≥ 12: stop
    expect(runSlice(queue, run, 12, now)).toBe(false);
    expect(ran).toEqual([5, 5, 5, 5, 30]); // 5, then 35 ≥ 12
    expect(runSlice(queue, run, 12, now)).toBe(true);
    expect(ran).toEqual([5, 5, 5, 5, 30, 1]);
  });

  test('one item longer than the budget still runs, alone', () => {
    let clock = 0;
    const queue = ['slow', 'next'];
    const ran: string[] = [];
    expect(runSlice(queue, (item) => (ran.push(item), (clock += 50)), 12, () => clock)).toBe(false);
    expect(ran).toEqual(['slow']);
  });

  test('an empty queue is done and runs nothing', () => {
    const run = vi.fn();
    expect(runSlice([], run, 12, () => 0)).toBe(true);
    expect(run).not.toHaveBeenCalled();
  });
});

describe('wantsAntialias (multisampling only where a screen shows the steps)', () => {
  test('multisampled below 1.5 device pixels per CSS pixel, not from there up', () => {
    expect(NO_MSAA_FROM_PIXEL_RATIO).toBe(1.5);
    expect(wantsAntialias(1)).toBe(true);
    expect(wantsAntialias(1.25)).toBe(true);
    expect(wantsAntialias(1.49)).toBe(true);
    expect(wantsAntialias(1.5)).toBe(false);
    expect(wantsAntialias(1.75)).toBe(false);
    expect(wantsAntialias(3)).toBe(false);
  });
  test('a ratio the browser does not report (NaN) keeps multisampling', () => {
    expect(wantsAntialias(Number.NaN)).toBe(true);
  });
});

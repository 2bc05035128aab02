/**
 * The three.js stage every 3D demo shares (DESIGN.md, "Three.js stage rules": one context per stage, render on demand, dispose).
 *
 * One stage = one `WebGLRenderer` = one WebGL context, created when the demo is mounted (the
 * `<rotation-demo>` element mounts only while visible) and destroyed by `dispose()`
 * (`renderer.dispose()` + `forceContextLoss()`), so walking the slides never exceeds Chromium's 16
 * live contexts. A stage can draw several *views* (scene + camera + DOM element) into its one canvas
 * with the scissor test, like three.js's "multiple elements" example, so a side-by-side demo still
 * costs one context.
 *
 * Frames are drawn on demand only: `requestRender()` coalesces any number of calls into one
 * `requestAnimationFrame`; nothing runs while nothing changes. `animate()` runs a callback every frame
 * for play buttons and stops when it returns false.
 *
 * Without WebGL (or while the context is lost) the stage shows a message in words with
 * `role="status"`; the demo's DOM readouts keep working because they never depend on the renderer.
 *
 * three.js only draws: orientations come from `src/math` quaternions (see `setQuaternion`).
 */
import { placeLabels } from './labels';
import { createOrbit, recordPose, POSE_KEY, type CameraPose, type Orbit } from './orbit';
import { clearOfChips } from './clear-of-chips';
import { frameDt } from './timeline';
import {
  Color,
  Mesh,
  Object3D,
  PerspectiveCamera,
  Scene,
  Vector2,
  Vector3,
  WebGLRenderer,
  type Camera,
  type Material,
  type Texture,
} from 'three';
import type { QuaternionLike } from '../math';
import { h } from '../ui/dom';
import { nextTask } from '../ui/next-task';
import './demo.css';

/** Highest device pixel ratio the stage renders at: sharper costs fill rate for little gain. */
export const MAX_PIXEL_RATIO = 2;

/**
 * From this device pixel ratio up, the drawing buffer has no multisampling: each edge step is at
 * most 1/1.5 of a CSS pixel there, which a phone's screen shows little of, while a multisampled
 * buffer costs in every allocation and every frame. Measured in headless Chromium with SwiftShader on
 * an idle page: allocating the buffer of a phone's figure (661×924 device pixels) blocked the main
 * thread 29–49 ms multisampled against 4–12 ms without (1200×900: 83–112 against 26–40 ms).
 */
export const NO_MSAA_FROM_PIXEL_RATIO = 1.5;

/** Whether a stage on a screen of this device pixel ratio asks for a multisampled drawing buffer. */
export function wantsAntialias(devicePixelRatio: number): boolean {
  return !(devicePixelRatio >= NO_MSAA_FROM_PIXEL_RATIO);
}

/** Before the first picture (see `shadersReady` in createStage): the main-thread time one frame spends handing shaders over or taking up compiled ones (12 ms stays under the 50 ms long-task line at Lighthouse's 4× slower phone CPU), */
export const SHADER_SLICE_MS = 12;
/** how often the compile fence is asked, */
export const SHADER_POLL_MS = 10;
/** how long the picture lets each new program link after the fence (see `waitForShaders`), */
export const SHADER_LINK_MS = 30;
/** and the longest the picture waits in all. */
export const SHADER_WAIT_MS = 1000;

/**
 * Calls `done` once the GPU has run every command issued so far (a fence) and then `programs` ×
 * SHADER_LINK_MS more, or after SHADER_WAIT_MS in all, or at once when the context is lost; never blocks.
 *
 * Why the extra wait: the fence covers the compile commands but not the link, which ANGLE finishes on
 * its own threads. Without KHR_parallel_shader_compile nothing says when a link is done without
 * blocking, and the first program taken up then waits for all of them on the main thread. Measured in
 * headless Chromium with SwiftShader at 1350×940, three loads each of slerp-nlerp, gizmos,
 * double-cover and hypersphere (4–8 programs): with the fence alone, the longest `getUniforms`
 * blocked 56–619 ms in 11 of 12 loads; with 30 ms per program after it, under 14 ms in 11 of 12 (one
 * 63 ms); 45 ms per program did no better. The picture comes hardly later: the main thread would
 * have spent most of that time waiting.
 */
export function waitForShaders(gl: WebGL2RenderingContext, programs: number, done: () => void): void {
  const fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
  gl.flush();
  const started = performance.now();
  let signalledAt = fence ? 0 : started;
  const poll = (): void => {
    const now = performance.now();
    const lost = gl.isContextLost();
    if (!signalledAt && (lost || gl.getSyncParameter(fence!, gl.SYNC_STATUS) === gl.SIGNALED)) signalledAt = now;
    const linked = signalledAt > 0 && now - signalledAt >= programs * SHADER_LINK_MS;
    if (!lost && !linked && now - started < SHADER_WAIT_MS) return void setTimeout(poll, SHADER_POLL_MS);
    if (fence && !lost) gl.deleteSync(fence);
    done();
  };
  setTimeout(poll, SHADER_POLL_MS);
}

/**
 * Takes items off the front of `queue` and runs them until it is empty or `budgetMs` has passed (at
 * least one item, so a slow one still moves on); true once the queue is empty.
 */
export function runSlice<T>(queue: T[], run: (item: T) => void, budgetMs = SHADER_SLICE_MS, now: () => number = () => performance.now()): boolean {
  const start = now();
  do {
    if (queue.length === 0) break;
    run(queue.shift()!);
  } while (now() - start < budgetMs);
  return queue.length === 0;
}

/** Counters for tests and the site benchmark, on `window.__demoStats`. */
export interface DemoStats {
  /** Frames drawn by all stages since the page loaded (the idle benchmark expects this to stay put). */
  frames: number;
  /** Duration of the last frame's `renderer.render` calls, in milliseconds. */
  lastFrameMs: number;
  /** Stages that currently hold a WebGL context. */
  liveContexts: number;
  /** Stages created since the page loaded. */
  created: number;
  /** Stages disposed since the page loaded. */
  disposed: number;
  /**
   * `renderer.info.memory` of the most recently disposed stage, read after its scenes were freed and
   * before the context was dropped: both numbers must be 0, otherwise something leaked.
   */
  lastDisposedMemory: { geometries: number; textures: number } | null;
}

declare global {
  interface Window {
    __demoStats?: DemoStats;
  }
}

/** The shared counters (created on first use). */
export function demoStats(): DemoStats {
  if (typeof window === 'undefined') {
    return { frames: 0, lastFrameMs: 0, liveContexts: 0, created: 0, disposed: 0, lastDisposedMemory: null };
  }
  window.__demoStats ??= { frames: 0, lastFrameMs: 0, liveContexts: 0, created: 0, disposed: 0, lastDisposedMemory: null };
  return window.__demoStats;
}

/** One scene seen by one camera inside one DOM element of the figure. */
export interface StageView {
  readonly scene: Scene;
  readonly camera: PerspectiveCamera;
  /** The element whose on-screen rectangle this view draws into (pointer handlers go here). */
  readonly element: HTMLElement;
  /**
   * If set, before each frame the camera keeps its direction from the origin but moves so that a
   * sphere of this radius around the origin fits the view (narrow phone views stay uncropped).
   */
  fitRadius?: number;
  /**
   * If set, before each frame the camera keeps its viewing direction but moves and re-aims so that
   * these points (the content, in world space) fill the view in both directions, centred: no empty
   * band above or below a scene that is not a ball around the origin. Wins over `fitRadius`.
   */
  fitPoints?: () => readonly { x: number; y: number; z: number }[];
}

/** Options of `Stage.addView`. */
export interface ViewOptions {
  readonly fov?: number;
  readonly background?: number;
  /** See `StageView.fitRadius`. */
  readonly fitRadius?: number;
  /** See `StageView.fitPoints`. */
  readonly fitPoints?: () => readonly { x: number; y: number; z: number }[];
  /**
   * False for a view that is itself the control (dragging it turns the object, as gizmos' handles do):
   * it stays off the stage's orbit. By default every view orbits (`src/scene/orbit.ts`); a view given
   * to `attachTrackball` leaves the orbit by itself.
   */
  readonly orbit?: boolean;
}

/** Options of `createStage`. */
export interface StageOptions {
  /** What the figure shows, for the canvas's accessible name (the demo's text description says more). */
  readonly label: string;
  /** Background colour of the 3D views; defaults to the page's `--demo-bg` CSS variable look. */
  readonly background?: number;
}

/** What `createStage` returns. */
export interface Stage {
  /** The figure element: a positioned box holding the canvas, the views and the status message. */
  readonly root: HTMLElement;
  /** The renderer, or null when WebGL is unavailable (check `available`). */
  readonly renderer: WebGLRenderer | null;
  /** True when a WebGL context was created (it may still be lost for a while: see `contextLost`). */
  readonly available: boolean;
  /** True while the context is lost (between `webglcontextlost` and `webglcontextrestored`). */
  readonly contextLost: boolean;
  /** True when the user asked for reduced motion: demos jump instead of animating on their own. */
  readonly reducedMotion: boolean;
  /**
   * Settles once the first picture is on the canvas (its first frame drawn), or at once when there is
   * no WebGL (the figure says so in words instead): until then the demo shows a placeholder, not the
   * blank canvas. Never rejects; stays pending for a stage disposed before its first frame.
   */
  readonly firstFrame: Promise<void>;
  /**
   * Adds a view: a scene and a camera drawn into `element` (a child of `root` placed by CSS).
   * The camera's aspect follows the element's size. The view orbits (drag, touch, arrow keys) with the
   * stage's other views unless `options.orbit` is false.
   */
  addView(element: HTMLElement, options?: ViewOptions): StageView;
  /** Asks for one frame; many calls before the next animation frame draw once. */
  requestRender(): void;
  /**
   * Asks for one frame and calls `callback` once at its end, after the views are drawn (or in their
   * place when there is no WebGL or the context is lost). DOM writes made there come after the frame's
   * layout reads (the canvas and view sizes), so they do not force a layout inside the frame: the
   * browser lays the page out once, after the frame's script. Dropped by `dispose()`.
   */
  afterDraw(callback: () => void): void;
  /**
   * Calls `step(dtMs)` every animation frame until it returns false or the returned stop function is
   * called; each step is followed by a render. Used by play buttons only (nothing starts by itself).
   */
  animate(step: (dtMs: number) => boolean): () => void;
  /** Registers a resource (geometry, material, texture, controls…) to be disposed with the stage. */
  track<T extends { dispose(): void }>(resource: T): T;
  /** Adds an event listener that `dispose()` removes. */
  listen(target: EventTarget, type: string, handler: (event: Event) => void, options?: AddEventListenerOptions): void;
  /** Frees everything: the scenes' geometries, materials and textures, tracked resources, listeners, the context. */
  dispose(): void;
}

/** Sets a three.js object's orientation from a `src/math` quaternion (three.js never computes it). */
export function setQuaternion(object: Object3D, q: QuaternionLike): void {
  object.quaternion.set(q.x, q.y, q.z, q.w);
}

/** The words shown when there is no WebGL; tests look for them. */
export const NO_WEBGL_MESSAGE =
  'This 3D view needs WebGL, which this browser has turned off or does not support. The numbers and controls below still work.';
/** The words shown while the context is lost. */
export const CONTEXT_LOST_MESSAGE = 'The 3D view was interrupted (the graphics context was lost). It comes back by itself when the browser restores it.';

/** A WebGL 2 context and its renderer, on their canvas. */
interface OpenedRenderer {
  readonly canvas: HTMLCanvasElement;
  readonly gl: WebGL2RenderingContext;
  readonly renderer: WebGLRenderer;
}

/**
 * A WebGL 2 context on `canvas`, or null where WebGL 2 is missing. The context is got here, so a
 * browser without WebGL gives null instead of three.js logging an error and throwing (three.js 0.187
 * needs WebGL 2).
 */
function openContext(canvas: HTMLCanvasElement): WebGL2RenderingContext | null {
  try {
    const antialias = wantsAntialias(typeof window === 'undefined' ? 1 : window.devicePixelRatio || 1);
    return canvas.getContext('webgl2', { antialias, alpha: false, powerPreference: 'default' });
  } catch {
    return null;
  }
}

/**
 * A renderer on the context `gl` of `canvas`, or null if three.js cannot set up on it. The drawing
 * buffer keeps the canvas's default size until the first frame sizes it (`resize` in createStage):
 * sizing it here too would allocate it twice.
 */
function rendererOn(canvas: HTMLCanvasElement, gl: WebGL2RenderingContext): OpenedRenderer | null {
  try {
    // Multisampling is the context's attribute (openContext); three.js reads its own option only for an
    // output buffer of another type than bytes, which the stage does not use.
    const renderer = new WebGLRenderer({ canvas, context: gl });
    renderer.setScissorTest(true);
    renderer.autoClear = true;
    // Asked here, in the renderer's own task, and remembered by three.js: the first getExtension call
    // for each waits for the GPU process, 30–330 ms a load when it came in the first picture's frames
    // (the first picture's check, the first texture upload), behind other GPU work.
    renderer.extensions.has('KHR_parallel_shader_compile');
    renderer.extensions.has('EXT_texture_filter_anisotropic');
    demoStats().liveContexts++;
    return { canvas, gl, renderer };
  } catch {
    return null;
  }
}

/** openContext then rendererOn, in one task (for a stage made without prepareStage). */
function openRenderer(canvas: HTMLCanvasElement): OpenedRenderer | null {
  const gl = openContext(canvas);
  return gl ? rendererOn(canvas, gl) : null;
}

/** The renderer prepareStage made, until a stage takes it. */
let spare: OpenedRenderer | null = null;

function takeSpare(): OpenedRenderer | null {
  const taken = spare;
  spare = null;
  if (taken && taken.gl.isContextLost()) {
    demoStats().liveContexts--;
    return null;
  }
  return taken;
}

/** The preparation under way, so that a second call waits for it instead of opening another context. */
let preparing: Promise<void> | null = null;

/**
 * Opens the next stage's WebGL context now, and its renderer in the next task, so that building the
 * demo (after the returned promise) pays for neither. Measured in headless Chromium with SwiftShader
 * at a phone's size on gizmos: the context took about 30 ms and three.js's renderer 17 ms of what
 * was one 54–72 ms task (and before that, of the mount task). The next `createStage` takes it; at
 * most one is held (a second call keeps the first), and it counts as a live context.
 */
export function prepareStage(): Promise<void> {
  if (spare && !spare.gl.isContextLost()) return Promise.resolve();
  if (spare) takeSpare();
  if (typeof document === 'undefined') return Promise.resolve();
  preparing ??= (async () => {
    const canvas = document.createElement('canvas');
    const gl = openContext(canvas);
    if (gl) {
      await nextTask();
      spare = rendererOn(canvas, gl);
    }
  })().finally(() => {
    preparing = null;
  });
  return preparing;
}

/**
 * Creates a stage inside `root` (the demo's figure element). Never throws when WebGL is missing:
 * `available` is false and the figure says so in words.
 */
export function createStage(root: HTMLElement, options: StageOptions): Stage {
  const stats = demoStats();
  const views: StageView[] = [];
  const resources: { dispose(): void }[] = [];
  const listeners: (() => void)[] = [];
  const animations = new Set<(dtMs: number) => boolean>();
  const afterDrawCallbacks: (() => void)[] = [];
  let frameRequest = 0;
  let lastTime = 0;
  let disposed = false;
  let contextLost = false;

  root.classList.add('demo-stage');
  const status = h('p', { class: 'demo-stage-status', role: 'status', hidden: true });
  let canvas = h('canvas', { class: 'demo-canvas', role: 'img', 'aria-label': options.label });
  root.prepend(canvas);
  root.append(status);

  const showStatus = (text: string | null): void => {
    status.hidden = text === null;
    status.textContent = text ?? '';
    root.classList.toggle('demo-stage--no-webgl', text !== null);
  };

  let firstFrameDrawn!: () => void;
  const firstFrame = new Promise<void>((resolve) => (firstFrameDrawn = resolve));

  const sizeScratch = new Vector2();
  const reduceQuery = typeof matchMedia === 'function' ? matchMedia('(prefers-reduced-motion: reduce)') : null;

  const opened = takeSpare() ?? openRenderer(canvas);
  const renderer: WebGLRenderer | null = opened?.renderer ?? null;
  const gl: WebGL2RenderingContext | null = opened?.gl ?? null;
  if (opened && opened.canvas !== canvas) {
    // The spare's canvas takes the place and the name of the one made here.
    for (const name of ['class', 'role', 'aria-label']) opened.canvas.setAttribute(name, canvas.getAttribute(name)!);
    canvas.replaceWith(opened.canvas);
    canvas = opened.canvas;
  }
  if (opened) stats.created++;
  if (!renderer) {
    canvas.remove();
    showStatus(NO_WEBGL_MESSAGE);
    firstFrameDrawn();
  }

  const listen: Stage['listen'] = (target, type, handler, opts) => {
    target.addEventListener(type, handler, opts);
    listeners.push(() => target.removeEventListener(type, handler, opts));
  };

  if (renderer) {
    listen(canvas, 'webglcontextlost', () => {
      contextLost = true;
      showStatus(CONTEXT_LOST_MESSAGE);
      root.dataset.context = 'lost';
    });
    listen(canvas, 'webglcontextrestored', () => {
      contextLost = false;
      // The restored context has no programs: prepare them in slices again.
      firstPicture = 'preparing';
      pendingPrograms = [];
      programsBefore = null;
      compiled = new WeakSet();
      uploaded = new WeakSet();
      gpuCaughtUp = false;
      waitingForShaders = false;
      showStatus(null);
      root.dataset.context = 'ok';
      resize();
      requestRender();
    });
    root.dataset.context = 'ok';
  } else {
    root.dataset.context = 'none';
  }

  /** Sizes the drawing buffer to the root; true if it changed. */
  function resize(): boolean {
    if (!renderer) return false;
    const width = root.clientWidth;
    const height = root.clientHeight;
    if (width === 0 || height === 0) return false;
    const ratio = Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO);
    const size = renderer.getSize(sizeScratch);
    if (size.x === width && size.y === height && renderer.getPixelRatio() === ratio) return false; // resizing clears the buffer
    // Size and ratio in one call: setPixelRatio then setSize would allocate the drawing buffer twice.
    renderer.setDrawingBufferSize(width, height, ratio);
    return true;
  }

  function draw(now: number): void {
    if (disposed) return;
    if (renderer && !contextLost && firstPicture === 'preparing' && !shadersReady()) {
      // While the fence is pending, its callback asks for the next frame (a render asked for meanwhile waits for it).
      frameRequest = waitingForShaders ? 0 : requestAnimationFrame(draw);
      return;
    }
    // The first frame of an animation has no previous one: count it as one frame at 60 fps.
    const dt = lastTime ? frameDt(now, lastTime) : 16;
    lastTime = now;
    // Steps call requestRender(); frameRequest is still set here, so those calls schedule nothing and
    // this frame draws once. The next frame is asked for only while an animation runs.
    for (const step of [...animations]) if (!step(dt)) animations.delete(step);
    frameRequest = animations.size > 0 ? requestAnimationFrame(draw) : 0;
    if (animations.size === 0) lastTime = 0;
    if (renderer && !contextLost) drawViews(renderer);
    // Callbacks asked for during these run after the next frame.
    for (const callback of afterDrawCallbacks.splice(0)) callback();
  }

  function drawViews(renderer: WebGLRenderer): void {
    // The demo may have been built before its element was in the page (the <rotation-demo> element
    // mounts off-screen, then swaps it in): size the drawing buffer here rather than trusting that the
    // ResizeObserver ran first.
    resize();
    const start = performance.now();
    // Clear the whole canvas first: gaps between views show the page's panel colour, not black.
    renderer.setScissor(0, 0, root.clientWidth, root.clientHeight);
    renderer.setViewport(0, 0, root.clientWidth, root.clientHeight);
    renderer.setClearColor(options.background ?? 0xf4f5f7, 1);
    renderer.clear();
    const rootRect = root.getBoundingClientRect();
    const height = root.clientHeight;
    for (const view of views) {
      const rect = view.element.getBoundingClientRect();
      const left = rect.left - rootRect.left - root.clientLeft;
      const top = rect.top - rootRect.top - root.clientTop;
      if (rect.width <= 0 || rect.height <= 0) continue;
      const bottom = height - top - rect.height;
      view.camera.aspect = rect.width / rect.height;
      // The orbit turns the camera about its target first; the fit then keeps that direction.
      const aimed = orbit?.aim(view) ?? false;
      if (view.fitPoints) fitCameraToPoints(view.camera, view.fitPoints());
      else if (view.fitRadius) fitCamera(view.camera, view.fitRadius);
      keepClearOfChips(view, rect.width, rect.height, aimed);
      view.camera.updateProjectionMatrix();
      renderer.setViewport(left, bottom, rect.width, rect.height);
      renderer.setScissor(left, bottom, rect.width, rect.height);
      placeLabels(view.scene, view.camera, view.element, rect.width, rect.height);
      renderer.render(view.scene, view.camera);
    }
    stats.frames++;
    stats.lastFrameMs = performance.now() - start;
    root.dataset.frames = String(Number(root.dataset.frames ?? 0) + 1);
    firstFrameDrawn();
    const memory = renderer.info.memory;
    root.dataset.geometries = String(memory.geometries);
    root.dataset.textures = String(memory.textures);
  }

  // The first picture is prepared in short tasks instead of one long one. The first frames size the
  // drawing buffer, upload the textures, and hand the scenes' shaders to the GPU process, a few objects a frame
  // (as many as fit in SHADER_SLICE_MS: three.js builds each new program's source on the main
  // thread, 38 ms for gizmos' eight at a phone's size in one task), and the GPU process compiles and
  // links them on its own threads. The picture then waits, off the main thread, for a fence placed
  // after those commands and a time for the links to finish (waitForShaders), and each next frame
  // takes up as many programs as fit in SHADER_SLICE_MS before the first draw. Drawing at once made
  // the first render wait for the whole compile inside one task: 250–800 ms with SwiftShader. Where
  // the browser reports shader completion itself (KHR_parallel_shader_compile, on most GPUs),
  // three.js's compileAsync does the waiting.
  // `firstPicture` is done once every drawn object (each one with a material) of the views has been
  // compiled and taken up, one object at a time (a top-level group, such as the aircraft, would be
  // compiled whole: all its programs in one task). Objects are looked for again each frame, so one
  // added while the picture is prepared is prepared too.
  let firstPicture: 'preparing' | 'done' = 'preparing';
  let waitingForShaders = false;
  let pendingPrograms: { getUniforms(): unknown }[] = [];
  let programsBefore: Set<unknown> | null = null;
  let compiled = new WeakSet<Object3D>();
  let uploaded = new WeakSet<Texture>();
  let resizeFrames = 0;
  let gpuCaughtUp = false;
  function shadersReady(): boolean {
    if (!renderer || !gl) return true;
    if (waitingForShaders) return false;
    const done = (): void => {
      waitingForShaders = false;
      gpuCaughtUp = true;
      requestRender();
    };
    // A new drawing buffer (and the layout read for its size) is a frame's work of its own, twice at
    // most: a figure whose size keeps changing must not hold the picture back. It comes first, in the
    // first frame after the build, before that frame's paint gives the GPU process the new page to
    // raster: allocating the buffer waits on the main thread for whatever the GPU process is doing.
    if (resize() && resizeFrames++ < 2) {
      gpuCaughtUp = false;
      return false;
    }
    if (renderer.extensions.has('KHR_parallel_shader_compile')) {
      const known = new Set(renderer.info.programs ?? []);
      const compiledAsync = views.map((view) => renderer.compileAsync(view.scene, view.camera));
      firstPicture = 'done';
      if (!(renderer.info.programs ?? []).some((program) => !known.has(program))) return true;
      waitingForShaders = true;
      void Promise.all(compiledAsync).then(done, done);
      return false;
    }
    // Programs compiled and waited for are taken up first, in slices.
    if (!runSlice(pendingPrograms, (program) => program.getUniforms())) return false;
    const queue: { object: Object3D; view: StageView }[] = [];
    const textures: Texture[] = [];
    for (const view of views) {
      view.scene.traverse((object) => {
        if (!(object as Partial<Mesh>).material || compiled.has(object)) return;
        queue.push({ object, view });
        const map = ((object as Partial<Mesh>).material as { map?: Texture | null }).map;
        if (map && !uploaded.has(map)) textures.push(map);
      });
    }
    // Textures (a label's letters) go up before any shader is handed over: uploading a canvas waits on
    // the main thread for the GPU process to finish the commands before it, so behind a compile it
    // blocked for the compile's length (initTexture 30–340 ms a load with SwiftShader at a phone's
    // size, against 4–14 ms for all of them now). For the same reason each slice of uploads starts
    // once a fence says the GPU process has caught up (after the buffer's allocation, the last
    // slice): a wait that blocks nothing. Handing shaders over does not wait, so the compile's
    // frames need no fence.
    if (textures.length > 0) {
      if (!gpuCaughtUp) {
        waitingForShaders = true;
        waitForShaders(gl, 0, done);
        return false;
      }
      runSlice(textures, (map) => {
        uploaded.add(map);
        renderer.initTexture(map);
      });
      gpuCaughtUp = false;
      return false;
    }
    if (queue.length === 0 && !programsBefore) {
      firstPicture = 'done';
      return true;
    }
    programsBefore ??= new Set(renderer.info.programs ?? []);
    // The view's scene as the target: each object is compiled with that scene's lights.
    const all = runSlice(queue, ({ object, view }) => {
      compiled.add(object);
      renderer.compile(object, view.camera, view.scene);
    });
    if (!all) return false; // more in the next frame
    const known = programsBefore;
    programsBefore = null;
    pendingPrograms = (renderer.info.programs ?? []).filter((program) => !known.has(program));
    if (pendingPrograms.length > 0) {
      waitingForShaders = true;
      waitForShaders(gl, pendingPrograms.length, done);
    }
    return false; // the next frame takes the programs up and looks for objects added meanwhile
  }

  function requestRender(): void {
    if (disposed || frameRequest) return;
    frameRequest = requestAnimationFrame(draw);
  }

  // The views' shared orbit, made with the first view that orbits.
  let orbit: Orbit | null = null;

  let resizeObserver: ResizeObserver | null = null;
  if (renderer && typeof ResizeObserver === 'function') {
    // The next frame sizes the drawing buffer (draw → resize): resizing here too would reallocate it
    // on every layout change while a demo builds its page, and each reallocation is slow.
    resizeObserver = new ResizeObserver(() => requestRender());
    resizeObserver.observe(root);
  }
  if (reduceQuery) {
    listen(reduceQuery, 'change', () => {
      root.dataset.reducedMotion = String(reduceQuery.matches);
    });
    root.dataset.reducedMotion = String(reduceQuery.matches);
  }
  // No resize() here: reading the root's size would lay the page out in the middle of the demo's
  // build (24 ms on gizmos at a phone's size); the first frame sizes the drawing buffer.

  const stage: Stage = {
    root,
    renderer,
    get available() {
      return renderer !== null;
    },
    get contextLost() {
      return contextLost;
    },
    get reducedMotion() {
      return reduceQuery?.matches ?? false;
    },
    firstFrame,
    addView(element, viewOptions) {
      const scene = new Scene();
      scene.background = new Color(viewOptions?.background ?? options.background ?? 0xf4f5f7);
      const camera = new PerspectiveCamera(viewOptions?.fov ?? 40, 1, 0.1, 100);
      const view: StageView = { scene, camera, element, fitRadius: viewOptions?.fitRadius, fitPoints: viewOptions?.fitPoints };
      views.push(view);
      // Without WebGL nothing is drawn to turn.
      if (renderer && viewOptions?.orbit !== false) (orbit ??= createOrbit({ requestRender, listen })).add(view);
      requestRender();
      return view;
    },
    requestRender,
    afterDraw(callback) {
      if (disposed) return;
      afterDrawCallbacks.push(callback);
      requestRender();
    },
    animate(step) {
      animations.add(step);
      requestRender();
      return () => {
        animations.delete(step);
      };
    },
    track(resource) {
      resources.push(resource);
      return resource;
    },
    listen,
    dispose() {
      if (disposed) return;
      disposed = true;
      if (frameRequest) cancelAnimationFrame(frameRequest);
      frameRequest = 0;
      animations.clear();
      afterDrawCallbacks.length = 0;
      resizeObserver?.disconnect();
      for (const remove of listeners.splice(0)) remove();
      // three.js 0.187 keeps one shared lookup texture of its own for physically based materials
      // (the DFG LUT); it is not ours to free, so leaks are counted against the textures we uploaded.
      const ownUploaded = renderer ? uploadedTextures(renderer, views) : 0;
      const internalTextures = renderer ? Math.max(0, renderer.info.memory.textures - ownUploaded) : 0;
      for (const view of views) disposeObject(view.scene);
      for (const resource of resources.splice(0)) resource.dispose();
      if (renderer) {
        const memory = renderer.info.memory;
        stats.lastDisposedMemory = { geometries: memory.geometries, textures: memory.textures - internalTextures };
        renderer.dispose();
        renderer.forceContextLoss();
        stats.liveContexts--;
        stats.disposed++;
      }
      views.length = 0;
      canvas.remove();
      status.remove();
      root.classList.remove('demo-stage', 'demo-stage--no-webgl');
    },
  };
  return stage;
}

// The contract reaches prepareStage through the createStage a 3D demo hands it (it imports only the
// stage's types, so that an SVG demo's chunk does not load three.js).
createStage.prepare = prepareStage;

/** How many textures of the views' scenes are on the GPU now. */
function uploadedTextures(renderer: WebGLRenderer, views: readonly StageView[]): number {
  const seen = new Set<Texture>();
  for (const view of views) {
    view.scene.traverse((object) => {
      const material = (object as Partial<Mesh>).material as Material | Material[] | undefined;
      for (const m of Array.isArray(material) ? material : material ? [material] : []) {
        for (const value of Object.values(m)) if (value && (value as Texture).isTexture) seen.add(value as Texture);
      }
    });
  }
  let uploaded = 0;
  for (const texture of seen) if ((renderer.properties.get(texture) as { __webglTexture?: unknown }).__webglTexture) uploaded++;
  return uploaded;
}

/**
 * Disposes every geometry, material and texture under `root` (three.js manual, "How to dispose of
 * objects"). Safe to call twice: three.js ignores a second dispose.
 */
export function disposeObject(root: Object3D): void {
  root.traverse((object) => {
    const mesh = object as Partial<Mesh> & { geometry?: { dispose(): void }; material?: Material | Material[] };
    mesh.geometry?.dispose();
    const materials = Array.isArray(mesh.material) ? mesh.material : mesh.material ? [mesh.material] : [];
    for (const material of materials) disposeMaterial(material);
  });
  const scene = root as Partial<Scene>;
  if (scene.background && (scene.background as Texture).isTexture) (scene.background as Texture).dispose();
}

function disposeMaterial(material: Material): void {
  for (const value of Object.values(material)) {
    if (value && typeof value === 'object' && (value as Texture).isTexture) (value as Texture).dispose();
  }
  material.dispose();
}

/** What a fitted picture keeps clear of: the view's caption and any chip marked `data-keep-clear` (always shown). */
const KEEP_CLEAR = '.demo-view-caption, [data-keep-clear]';

/**
 * Draws a view's content smaller and shifted (clearOfChips) where its caption or a lasting badge would
 * cover the top or bottom of it, as in a phone's narrow views. Only for a camera placed again before
 * every frame (by the fit or the orbit: `fitRadius`, or a pose from placeCamera), so nothing adds up.
 */
function keepClearOfChips(view: StageView, width: number, height: number, aimed: boolean): void {
  const camera = view.camera;
  const pose = camera.userData[POSE_KEY] as CameraPose | undefined;
  const target = view.fitPoints ? null : view.fitRadius ? { x: 0, y: 0, z: 0 } : aimed ? pose?.target : null;
  const chips = target ? view.element.querySelectorAll<HTMLElement>(KEEP_CLEAR) : [];
  const rects = [];
  if (chips.length > 0) {
    const box = view.element.getBoundingClientRect();
    for (const chip of chips) {
      if (!(chip.checkVisibility?.() ?? true)) continue;
      const r = chip.getBoundingClientRect();
      rects.push({ x: r.left - box.left, y: r.top - box.top, w: r.width, h: r.height });
    }
  }
  const fit = clearOfChips(width, height, rects);
  if (!target || (fit.scale === 1 && fit.shift === 0)) {
    if (camera.view) camera.clearViewOffset();
    return;
  }
  const p = camera.position;
  p.set(target.x + (p.x - target.x) / fit.scale, target.y + (p.y - target.y) / fit.scale, target.z + (p.z - target.z) / fit.scale);
  // A window above the picture's top shows the picture lower down.
  camera.setViewOffset(width, height, 0, -fit.shift, width, height);
}

/**
 * Moves a perspective camera along its line to the origin so that a sphere of `radius` fits both the
 * view's height and width (framing only: no lesson math).
 */
function fitCamera(camera: PerspectiveCamera, radius: number): void {
  const vertical = (camera.fov * Math.PI) / 180;
  const horizontal = 2 * Math.atan(Math.tan(vertical / 2) * camera.aspect);
  const distance = radius / Math.sin(Math.min(vertical, horizontal) / 2);
  const length = camera.position.length();
  if (length > 0) camera.position.multiplyScalar(distance / length);
  camera.lookAt(0, 0, 0);
}

/**
 * Keeps the camera's viewing direction and moves it so that `points` fit the view with a small margin,
 * centred on screen (in the plane facing the camera; perspective makes the centring approximate).
 */
export function fitCameraToPoints(camera: PerspectiveCamera, points: readonly { x: number; y: number; z: number }[], margin = 0.9): void {
  if (points.length === 0) return;
  const forward = camera.getWorldDirection(new Vector3());
  const back = forward.clone().negate();
  const right = new Vector3().crossVectors(forward, camera.up).normalize();
  const up = new Vector3().crossVectors(right, forward);
  let minR = Infinity, maxR = -Infinity, minU = Infinity, maxU = -Infinity;
  const p = new Vector3();
  for (const q of points) {
    p.set(q.x, q.y, q.z);
    const r = p.dot(right), u = p.dot(up);
    minR = Math.min(minR, r);
    maxR = Math.max(maxR, r);
    minU = Math.min(minU, u);
    maxU = Math.max(maxU, u);
  }
  const centre = right.clone().multiplyScalar((minR + maxR) / 2).addScaledVector(up, (minU + maxU) / 2);
  const tanV = Math.tan((camera.fov * Math.PI) / 360) * margin;
  const tanH = tanV * camera.aspect;
  let distance = 0;
  for (const q of points) {
    p.set(q.x, q.y, q.z).sub(centre);
    const depth = p.dot(back);
    distance = Math.max(distance, depth + Math.abs(p.dot(right)) / tanH, depth + Math.abs(p.dot(up)) / tanV);
  }
  camera.position.copy(centre).addScaledVector(back, distance);
  camera.lookAt(centre);
}

/**
 * Points `camera` at `target` from `position` (three.js positions the camera; no lesson math here).
 * The pose is recorded for the view's orbit, which turns the camera about `target` from there.
 */
export function placeCamera(camera: Camera, position: [number, number, number], target: [number, number, number] = [0, 0, 0]): void {
  camera.position.set(...position);
  camera.lookAt(...target);
  if ((camera as PerspectiveCamera).isPerspectiveCamera) recordPose(camera as PerspectiveCamera, { position: { x: position[0], y: position[1], z: position[2] }, target: { x: target[0], y: target[1], z: target[2] } });
}

/**
 * Getting a stage ready to draw without freezing the page: the first frame of a three.js scene
 * compiles every shader and uploads every texture, and reading a program's uniforms waits until the
 * GPU process has linked it. Done in one frame that is one long task (hundreds of ms with SwiftShader,
 * more on a slow phone), which is the page's total blocking time. Here the same work is cut into
 * slices, one per task, and the wait for the GPU process happens while the main thread is free.
 */
import type { Camera, Material, Mesh, Object3D, Scene, Texture, WebGLRenderer } from 'three';

/** Resolves in a new task, so the browser can paint and handle input in between. */
export function nextTask(): Promise<void> {
  return new Promise((resolve) => setTimeout(resolve, 0));
}

/**
 * Resolves once the GPU process has run every command issued so far (a WebGL 2 fence, polled
 * without blocking), or after `timeoutMs`, or at once if the context is lost.
 */
export function gpuCaughtUp(gl: WebGL2RenderingContext, timeoutMs = 10_000): Promise<void> {
  const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
  gl.flush();
  if (!sync) return nextTask();
  const start = performance.now();
  return new Promise((resolve) => {
    const poll = (): void => {
      if (gl.isContextLost() || gl.getSyncParameter(sync, gl.SYNC_STATUS) === gl.SIGNALED || performance.now() - start > timeoutMs) {
        gl.deleteSync(sync);
        resolve();
      } else setTimeout(poll, 8);
    };
    setTimeout(poll, 0);
  });
}

/** Every texture used by the materials under `root` (and the scene background, if it is one). */
export function texturesOf(root: Object3D): Set<Texture> {
  const found = new Set<Texture>();
  root.traverse((object) => {
    const material = (object as Partial<Mesh>).material as Material | Material[] | undefined;
    for (const m of Array.isArray(material) ? material : material ? [material] : []) {
      for (const value of Object.values(m)) if (value && (value as Texture).isTexture) found.add(value as Texture);
    }
  });
  const background = (root as Partial<Scene>).background;
  if (background && (background as Texture).isTexture) found.add(background as Texture);
  return found;
}

/**
 * Compiles the shaders and uploads the textures of `views`, one view per task; waits for the GPU
 * process to link the programs; then reads each program's uniforms, one per task (each read is then
 * quick). Stops early when `cancelled()` turns true (the stage was disposed or lost its context).
 * After it, the first `renderer.render` of these scenes has little left to do.
 */
export async function warmUp(
  renderer: WebGLRenderer,
  gl: WebGL2RenderingContext,
  views: readonly { scene: Scene; camera: Camera }[],
  cancelled: () => boolean,
): Promise<void> {
  for (const view of views) {
    renderer.compile(view.scene, view.camera);
    for (const texture of texturesOf(view.scene)) renderer.initTexture(texture);
    await nextTask();
    if (cancelled()) return;
  }
  await gpuCaughtUp(gl);
  for (const program of renderer.info.programs ?? []) {
    if (cancelled()) return;
    program.getUniforms();
    await nextTask();
  }
}

/**
 * The GPU warm-up worker (see gpu-warmup.ts): makes one WebGL 2 context on a 1×1 offscreen canvas
 * and asks it one question, which waits until the browser has connected
 * this page to the GPU process. Then it reports and the page ends it (the context goes with it).
 */
const canvas = new OffscreenCanvas(1, 1);
let ok = false;
try {
  const gl = canvas.getContext('webgl2');
  // A round trip to the GPU process: it returns once the connection and the context stand.
  ok = gl !== null && gl.getParameter(gl.MAX_TEXTURE_SIZE) > 0;
} catch {
  ok = false;
}
postMessage(ok);

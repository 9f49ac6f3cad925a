/**
 * Waiting for the GPU without blocking the page: a fence after the work, its status polled
 * between tasks (WebGL2 updates a sync's status only then, and the query never waits). What a
 * read-back or the next draw would otherwise wait for on the page's thread, such as
 * SwiftShader building a program's pipeline at its first draw, passes while the page goes on.
 */

/** Milliseconds between polls of a fence. */
export const FENCE_POLL_MS = 4;

/** Resolves once the GPU has done everything issued so far: a fence, polled every FENCE_POLL_MS (a lost context resolves at once). */
export async function gpuDone(gl: WebGL2RenderingContext): Promise<void> {
  const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
  if (!sync) return;
  gl.flush();
  try {
    while (!gl.isContextLost() && gl.getSyncParameter(sync, gl.SYNC_STATUS) !== gl.SIGNALED) await new Promise((r) => setTimeout(r, FENCE_POLL_MS));
  } finally {
    gl.deleteSync(sync);
  }
}

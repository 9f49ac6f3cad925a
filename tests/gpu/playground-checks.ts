/**
 * Fixture for tests/gpu/playground-checks.spec.ts: window.playgroundChecks runs the playground's
 * checks (src/gl/playground/checks.ts) on the GPU of one WebGL2 context that a three.js renderer
 * owns, as on a lesson page where every widget shares the page's context.
 *
 *   run(id, text)        -> CheckResult[] of exercise `id` on a GLSL text
 *   exercise(id)         -> { starter, solution, starterFails, checkCount }
 *   stateAfterChecks(id) -> the GL state before and after a check run, with odd state set first
 *   renderAround(id)     -> the pixels of a three.js draw before and after a check run
 *   probeTerms(text, args) -> the raw probe output (for the tolerance log)
 */
import * as THREE from 'three';
import { runChecks } from '../../src/gl/playground/checks';
import { composeReaderFiles } from '../../src/gl/playground/compose';
import { PlaygroundProbe, type TermArgs } from '../../src/gl/playground/probe';
import { exerciseById } from '../../src/widgets/playground/exercises/index';

const canvas = document.createElement('canvas');
canvas.width = 16;
canvas.height = 16;
document.body.append(canvas);
const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
const gl = renderer.getContext() as WebGL2RenderingContext;

function exercise(id: string) {
  const e = exerciseById(id);
  if (!e) throw new Error(`no exercise ${id}`);
  return e;
}

/** A small three.js scene: a red unlit quad, drawn through the renderer's own state cache. */
const scene = new THREE.Scene();
scene.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), new THREE.MeshBasicMaterial({ color: 0xff3300 })));
const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.1, 10);
camera.position.z = 1;

function drawAndRead(): number[] {
  renderer.setScissorTest(true);
  renderer.setScissor(0, 0, 8, 16);
  renderer.setClearColor(0x0000ff, 1);
  renderer.clear();
  renderer.render(scene, camera);
  const pixels = new Uint8Array(16 * 16 * 4);
  gl.readPixels(0, 0, 16, 16, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  return [...pixels];
}

function glState() {
  const p = (name: number) => gl.getParameter(name);
  return {
    framebuffer: p(gl.FRAMEBUFFER_BINDING) !== null,
    viewport: [...(p(gl.VIEWPORT) as Int32Array)],
    scissor: gl.isEnabled(gl.SCISSOR_TEST),
    blend: gl.isEnabled(gl.BLEND),
    depth: gl.isEnabled(gl.DEPTH_TEST),
    cull: gl.isEnabled(gl.CULL_FACE),
    program: p(gl.CURRENT_PROGRAM) !== null,
    vao: p(gl.VERTEX_ARRAY_BINDING) !== null,
    texture: p(gl.TEXTURE_BINDING_2D) !== null,
    activeTexture: p(gl.ACTIVE_TEXTURE) - gl.TEXTURE0,
    flipY: p(gl.UNPACK_FLIP_Y_WEBGL),
    alignment: p(gl.UNPACK_ALIGNMENT),
    colorMask: [...(p(gl.COLOR_WRITEMASK) as boolean[])],
  };
}

const api = {
  exercise: async (id: string) => {
    const e = exercise(id);
    return { starter: e.starter, solution: e.solution, starterFails: [...e.starterFails], checkCount: e.checks.length };
  },
  run: async (id: string, text: string) => runChecks(gl, exercise(id), text),
  stateAfterChecks: async (id: string) => {
    // Odd state, as another widget might leave it: its own framebuffer, scissor, blend, flip Y.
    const fbo = gl.createFramebuffer();
    const texture = gl.createTexture();
    gl.activeTexture(gl.TEXTURE3);
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 4, 4, 0, gl.RGBA, gl.UNSIGNED_BYTE, null);
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
    gl.activeTexture(gl.TEXTURE3);
    gl.viewport(1, 2, 3, 4);
    gl.enable(gl.SCISSOR_TEST);
    gl.enable(gl.BLEND);
    gl.enable(gl.CULL_FACE);
    gl.colorMask(true, false, true, false);
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, true);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    const before = glState();
    const results = await runChecks(gl, exercise(id), exercise(id).solution);
    const after = glState();
    const error = gl.getError();
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.deleteFramebuffer(fbo);
    gl.deleteTexture(texture);
    renderer.resetState();
    return { before, after, error, passed: results.every((r) => r.passed) };
  },
  renderAround: async (id: string) => {
    const before = drawAndRead();
    const results = await runChecks(gl, exercise(id), exercise(id).solution);
    const after = drawAndRead();
    return { before, after, passed: results.every((r) => r.passed) };
  },
  probeTerms: async (text: string, args: TermArgs[]) => {
    const probe = new PlaygroundProbe(gl, composeReaderFiles(text).files);
    try {
      return await probe.terms(args);
    } finally {
      probe.dispose();
    }
  },
};

declare global {
  interface Window {
    playgroundChecks: typeof api;
  }
}
window.playgroundChecks = api;
document.body.dataset.checks = 'ready';

/**
 * The site's material program (src/gl/material/programs.ts: getMaterialProgram + setMaterialUniforms,
 * shaders/material.vert + material.frag) on a sphere or plane through THREE.WebGLRenderer, for
 * the screenshot goldens in tests/gpu/material.spec.ts. The development check of uniform names
 * (src/gl/core/uniforms.ts) runs after every draw, as on the site.
 *
 *   materialPage.render(variant?: partial MaterialVariant, uniforms?: partial MaterialUniforms)
 *     -> { errors, programs (three's live programs), cached (materials built) }
 *   materialPage.pixels() -> RGBA bytes of the canvas, bottom row first, base64
 *   materialPage.drift() -> draws a program whose declaration drifted from its GLSL (one name
 *     renamed in GLSL only, one declared in TS only), for tests/gpu/uniforms.spec.ts
 */
import * as THREE from 'three';
import type { MaterialUniforms } from '../../src/gl/material/programs';
import { drawFullscreen } from '../../src/gl/core/fullscreenPass';
import { createProgram, installShaderErrorReporting } from '../../src/gl/core/programs';
import { buildShader, SHADER_FILES } from '../../src/gl/core/shaderLoader';
import { checkUniformsAfterRender, defineUniforms, float } from '../../src/gl/core/uniforms';
import { cachedMaterialCount, getMaterialProgram, setMaterialUniforms } from '../../src/gl/material/programs';
import type { MaterialVariant } from '../../src/gl/material/variants';
import { makeVariant } from '../../src/gl/material/variants';

const LIGHTS: MaterialUniforms['lights'] = [
  { direction: [-1, 1, 1.4], color: [1, 1, 1], intensity: Math.PI },
  // behind and to the right: grazing light on the rim, where G, F and the diffuse models differ
  { direction: [1.4, 0.6, -1], color: [0.7, 0.8, 1], intensity: 3 * Math.PI },
];

/**
 * The fixed scene of every golden, three views side by side, so that every model switch shows
 * in one of them: a red dielectric (diffuse models; geometry on the rim), a rough copper metal
 * (multi-scatter), and a black glossy dielectric without tone mapping, where only the specular
 * lobe lights the rim (Schlick vs exact Fresnel differ by a few percent at grazing angles).
 */
export const SCENE_VIEWS: readonly MaterialUniforms[] = [
  { albedo: [0.8, 0.25, 0.15], metallic: 0, roughness: 0.3, lights: LIGHTS, exposure: 0, toneMapping: 'aces' },
  { albedo: [0.95, 0.64, 0.54], metallic: 1, roughness: 0.7, lights: LIGHTS, exposure: 0, toneMapping: 'aces' },
  { albedo: [0, 0, 0], metallic: 0, roughness: 0.25, lights: LIGHTS, exposure: 0, toneMapping: 'none' },
];

const canvas = document.querySelector<HTMLCanvasElement>('#view')!;
const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(canvas.width, canvas.height, false);
renderer.setClearColor(0x000000, 1);
const errors: string[] = [];
installShaderErrorReporting(renderer, (m) => errors.push(m));

const camera = new THREE.PerspectiveCamera(30, 1, 0.1, 100);
camera.position.set(0, 0, 4.2);
camera.lookAt(0, 0, 0);
const sphere = new THREE.SphereGeometry(1, 96, 48);
const plane = new THREE.PlaneGeometry(2.6, 2.6);
const mesh = new THREE.Mesh<THREE.BufferGeometry, THREE.Material>(sphere);
checkUniformsAfterRender(mesh);
const scene = new THREE.Scene();
scene.add(mesh);

type PartialVariant = Parameters<typeof makeVariant>[0];

function render(partial: PartialVariant = {}, uniforms: Partial<MaterialUniforms> = {}) {
  const variant: MaterialVariant = makeVariant(partial);
  const material = getMaterialProgram(variant);
  if (variant.surface === 'plane') {
    mesh.geometry = plane;
    mesh.rotation.set(-1.1, 0, 0); // seen at a grazing angle, so Fresnel shows
  } else {
    mesh.geometry = sphere;
    mesh.rotation.set(0, 0, 0);
  }
  mesh.material = material;
  renderer.setScissorTest(true);
  const size = canvas.height;
  SCENE_VIEWS.forEach((view, k) => {
    setMaterialUniforms(material, { ...view, ...uniforms });
    renderer.setViewport(k * size, 0, size, size);
    renderer.setScissor(k * size, 0, size, size);
    renderer.render(scene, camera);
  });
  return { errors: [...errors], programs: renderer.info.programs?.length ?? -1, cached: cachedMaterialCount() };
}

/** The canvas as RGBA bytes, base64 (a JSON number array of 300k entries is slow to pass). */
function pixels(): string {
  const gl = renderer.getContext();
  const out = new Uint8Array(canvas.width * canvas.height * 4);
  gl.readPixels(0, 0, canvas.width, canvas.height, gl.RGBA, gl.UNSIGNED_BYTE, out);
  let binary = '';
  for (let k = 0; k < out.length; k += 0x8000) binary += String.fromCharCode(...out.subarray(k, k + 0x8000));
  return btoa(binary);
}

/** A fullscreen program declared with uKept and uOldName, whose GLSL has uKept and uRenamed. */
function drift(): void {
  const files = {
    ...SHADER_FILES,
    'test/drift.frag': 'uniform float uKept;\nuniform float uRenamed;\nout highp vec4 c;\nvoid main() { c = vec4(uKept + uRenamed); }\n',
  };
  const program = createProgram('uniform-drift test', {
    vertex: buildShader('fullscreen.vert', { stage: 'vertex', files }),
    fragment: buildShader('test/drift.frag', { stage: 'fragment', files }),
    uniforms: defineUniforms({ uKept: float(), uOldName: float() }),
    pass: true,
  });
  renderer.setViewport(0, 0, canvas.width, canvas.height);
  drawFullscreen(renderer, program.material, { target: null });
  drawFullscreen(renderer, program.material, { target: null }); // once per program: no second report
}

const api = { render, pixels, drift };
declare global {
  interface Window {
    materialPage: typeof api;
  }
}
window.materialPage = api;
document.body.dataset.ready = 'true';

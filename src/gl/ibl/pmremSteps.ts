/**
 * three.js's PMREMGenerator.fromEquirectangular, drawn in frame-sized steps. The generator
 * makes every level of its map in one call (4 to 10 s on SwiftShader, the page frozen). Here
 * the call runs with its `_renderCube` (one level of one target, six faces) recorded instead of
 * drawn, with each draw's uniform values; the recorded draws are then replayed a face, and a
 * band of rows (src/gl/core/gpuSteps.ts), at a time, as CubeCamera.update would draw them
 * (three.js r187, src/cameras/CubeCamera.js): the same programs, uniforms, cameras and targets,
 * so the same map (tests/e2e/ibl-widget.spec.ts compares it with a one-call PMREM).
 */
import type * as THREE from 'three';
import { drawInBands, syncRead, warmUp, type Rect } from '../core/gpuSteps';

/** The parts of PMREMGenerator (three.js r187) the replay uses. */
interface PmremInternals {
  _renderCube(target: THREE.WebGLRenderTarget, lod: number, material: THREE.ShaderMaterial): void;
  _boxMesh: THREE.Mesh;
  _cubeCamera: THREE.CubeCamera;
}

interface RecordedDraw {
  target: THREE.WebGLCubeRenderTarget;
  lod: number;
  material: THREE.ShaderMaterial;
  values: [string, unknown][];
}

/** A uniform's value at record time: numbers and textures as they are, vectors and matrices copied. */
function keep(value: unknown): unknown {
  const v = value as { isTexture?: boolean; clone?: () => unknown } | null;
  return v && typeof v === 'object' && !v.isTexture && typeof v.clone === 'function' ? v.clone() : value;
}

function internals(generator: THREE.PMREMGenerator): PmremInternals {
  const g = generator as unknown as PmremInternals;
  if (typeof g._renderCube !== 'function' || !g._boxMesh || !g._cubeCamera)
    throw new Error('three.js PMREMGenerator internals changed: src/gl/ibl/pmremSteps.ts needs updating');
  return g;
}

/** Run fromEquirectangular with its draws recorded, not made: the target, allocated, and what to draw into it. */
function recordPmrem(generator: THREE.PMREMGenerator, texture: THREE.Texture): { target: THREE.WebGLRenderTarget; draws: RecordedDraw[] } {
  const g = internals(generator);
  const draws: RecordedDraw[] = [];
  const own = Object.hasOwn(g, '_renderCube');
  g._renderCube = (target, lod, material) => {
    draws.push({ target: target as THREE.WebGLCubeRenderTarget, lod, material, values: Object.entries(material.uniforms).map(([k, u]) => [k, keep(u.value)]) });
  };
  try {
    return { target: generator.fromEquirectangular(texture), draws };
  } finally {
    if (!own) delete (g as Partial<PmremInternals>)._renderCube;
  }
}

/**
 * One face (or a band of it) of a recorded draw, as CubeCamera.update draws it. Mipmaps of a
 * target that generates them are made once, after the last band of the last face.
 */
function drawFace(renderer: THREE.WebGLRenderer, g: PmremInternals, d: RecordedDraw, face: number, band: Rect | null): void {
  for (const [k, v] of d.values) d.material.uniforms[k]!.value = v;
  g._boxMesh.material = d.material;
  const camera = g._cubeCamera;
  if (camera.parent === null) camera.updateMatrixWorld();
  if (camera.coordinateSystem !== renderer.coordinateSystem) {
    camera.coordinateSystem = renderer.coordinateSystem;
    camera.updateCoordinateSystem();
  }
  const size = d.target.width >> d.lod;
  const previous = { target: renderer.getRenderTarget(), face: renderer.getActiveCubeFace(), level: renderer.getActiveMipmapLevel(), xr: renderer.xr.enabled };
  const texture = d.target.texture;
  const autoUpdate = texture.mipmapsAutoUpdate;
  const last = face === 5 && (!band || band.y + band.height >= size);
  texture.mipmapsAutoUpdate = autoUpdate && last;
  renderer.xr.enabled = false;
  d.target.viewport.set(0, 0, size, size);
  if (band) d.target.scissor.set(band.x, band.y, band.width, band.height);
  d.target.scissorTest = band !== null;
  renderer.setRenderTarget(d.target, face, d.lod);
  renderer.render(g._boxMesh, camera.children[face] as THREE.Camera);
  d.target.scissorTest = false;
  d.target.viewport.set(0, 0, d.target.width, d.target.height);
  texture.mipmapsAutoUpdate = autoUpdate;
  renderer.setRenderTarget(previous.target, previous.face, previous.level);
  renderer.xr.enabled = previous.xr;
}

/** Have three.js compile and link a recorded draw's program, for its target, without drawing. */
function compileFor(renderer: THREE.WebGLRenderer, g: PmremInternals, d: RecordedDraw): void {
  const previous = renderer.getRenderTarget();
  g._boxMesh.material = d.material;
  renderer.setRenderTarget(d.target, 0, d.lod);
  renderer.compile(g._boxMesh, g._cubeCamera.children[0] as THREE.Camera);
  renderer.setRenderTarget(previous);
}

/**
 * three.js's PMREM of `texture`, step by step: returns its target and the GPU time of its draws
 * (ms, each band timed to a read-back). `blocking`: whole faces, no warm-up fences.
 */
export function* pmremInSteps(
  renderer: THREE.WebGLRenderer,
  generator: THREE.PMREMGenerator,
  texture: THREE.Texture,
  blocking: boolean,
): Generator<'step' | 'wait', { target: THREE.WebGLRenderTarget; ms: number }, void> {
  const g = internals(generator);
  const { target, draws } = recordPmrem(generator, texture);
  let ms = 0;
  for (const d of draws) {
    const size = d.target.width >> d.lod;
    yield* warmUp(
      renderer,
      d.material,
      (r) => drawFace(renderer, g, d, 0, r),
      () => compileFor(renderer, g, d),
      blocking,
    );
    for (let face = 0; face < 6; face++) {
      const timed = (band: Rect): number => {
        const t0 = performance.now();
        drawFace(renderer, g, d, face, band.height >= size ? null : band);
        syncRead(renderer, d.target, face);
        return performance.now() - t0;
      };
      ms += yield* drawInBands(`pmrem/${d.material.name || d.material.uuid}/${d.lod}`, size, size, 1, timed, blocking);
    }
  }
  (target.texture as THREE.Texture & { needsPMREMUpdate?: boolean }).needsPMREMUpdate = true;
  return { target, ms };
}

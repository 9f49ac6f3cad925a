/**
 * The TS energy table (src/brdf/integrate/energy.ts) as a float texture for the multi-scatter
 * lobe of shaders/brdf/evaluateBrdf.glsl.
 *
 * Layout: ENERGY_LUT_SIZE x ENERGY_LUT_SIZE RG32F, texel (i, j) = (E, 1 - E) of n.v node i and
 * roughness row j (the table's own layout), each rounded once from float64. The loss 1 - E is
 * stored because an fp32 E cannot resolve it at low roughness (1 - E is 1e-8 there, the fp32
 * spacing below 1 is 6e-8); shaders/brdf/integrate/energy.glsl interpolates both by hand with
 * texelFetch, so the filter mode does not matter (NEAREST keeps an RG32F texture complete
 * without OES_texture_float_linear).
 */
import * as THREE from 'three';
import type { GeometryModel } from '../../brdf/index';
import { ENERGY_LUT_SIZE, energyTable } from '../../brdf/index';
import { floatDataTexture } from '../core/targets';

/** The texel data: ENERGY_LUT_SIZE^2 (E, 1 - E) pairs, row j (roughness) after row j - 1. */
export function energyTextureData(geometry: GeometryModel): Float32Array {
  const table = energyTable(geometry);
  const n = table.size;
  if (n !== ENERGY_LUT_SIZE) throw new Error(`energy table is ${n} wide, the shaders expect ENERGY_LUT_SIZE = ${ENERGY_LUT_SIZE}`);
  const data = new Float32Array(n * n * 2);
  for (let k = 0; k < n * n; k++) {
    const E = table.E[k]!;
    data[k * 2] = E;
    data[k * 2 + 1] = 1 - E;
  }
  return data;
}

const threeTextures = new Map<GeometryModel, THREE.DataTexture>();

/** One three.js texture per geometry model, shared by every program (three uploads it per renderer). */
export function getEnergyTexture(geometry: GeometryModel): THREE.DataTexture {
  let texture = threeTextures.get(geometry);
  if (!texture) {
    texture = floatDataTexture(energyTextureData(geometry), ENERGY_LUT_SIZE, ENERGY_LUT_SIZE, THREE.RGFormat, { name: `energy-table/${geometry}` });
    threeTextures.set(geometry, texture);
  }
  return texture;
}

/** The same data as a raw WebGL2 texture (the probe and other non-three.js programs). */
export function createEnergyTexture(gl: WebGL2RenderingContext, geometry: GeometryModel): WebGLTexture {
  const texture = gl.createTexture();
  if (!texture) throw new Error('gl.createTexture returned null (context lost?)');
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 4);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RG32F, ENERGY_LUT_SIZE, ENERGY_LUT_SIZE, 0, gl.RG, gl.FLOAT, energyTextureData(geometry));
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  return texture;
}

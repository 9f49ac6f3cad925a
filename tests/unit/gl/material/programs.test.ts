import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { ENERGY_LUT_SIZE, energyTable } from '../../../../src/brdf/index';
import { energyTextureData, getEnergyTexture } from '../../../../src/gl/material/energyTexture';
import type { MaterialUniforms } from '../../../../src/gl/material/programs';
import { MAX_LIGHTS } from '../../../../src/gl/material/constants';
import {
  DEFAULT_MATERIAL_UNIFORMS,
  buildMaterialShaders,
  cachedMaterialCount,
  getMaterialProgram,
  setMaterialUniforms,
} from '../../../../src/gl/material/programs';
import { GLSL_VERSION_LINE } from '../../../../src/gl/core/shaderLoader';
import { makeVariant } from '../../../../src/gl/material/variants';

describe('getMaterialProgram', () => {
  it('shares one material between equal variants and builds one per distinct variant', () => {
    const a = getMaterialProgram(makeVariant({ geometry: 'smith-separable' }));
    const b = getMaterialProgram(makeVariant({ geometry: 'smith-separable' }));
    const c = getMaterialProgram(makeVariant({ geometry: 'smith-separable', view: 'G' }));
    expect(b).toBe(a);
    expect(c).not.toBe(a);
  });

  it('is a GLSL3 RawShaderMaterial whose sources leave #version to three.js and carry the variant', () => {
    const m = getMaterialProgram(makeVariant({ fresnel: 'exact', precision: 'mediump' }));
    expect(m).toBeInstanceOf(THREE.RawShaderMaterial);
    expect(m.glslVersion).toBe(THREE.GLSL3);
    expect(m.vertexShader).not.toContain('#version');
    expect(m.fragmentShader).not.toContain('#version');
    expect(m.fragmentShader).toContain('#define BRDF_FRESNEL FRESNEL_EXACT');
    expect(m.fragmentShader).toContain('precision mediump float;');
    expect(m.vertexShader).toContain('precision highp float;');
    expect(buildMaterialShaders(makeVariant()).fragment.code.startsWith(`${GLSL_VERSION_LINE}\n`)).toBe(true);
  });

  it('binds the energy texture of the variant geometry, only with multi-scatter', () => {
    const ms = getMaterialProgram(makeVariant({ geometry: 'smith-height-correlated', multiScatter: true }));
    expect(ms.uniforms.uEnergyTable!.value).toBe(getEnergyTexture('smith-height-correlated'));
    expect(getMaterialProgram(makeVariant()).uniforms.uEnergyTable).toBeUndefined();
  });
});

describe('setMaterialUniforms', () => {
  const values: MaterialUniforms = {
    albedo: [0.9, 0.5, 0.1],
    metallic: 0.25,
    roughness: 0.6,
    lights: [
      { direction: [0, 0, 2], color: [1, 0.5, 0.25], intensity: 4 },
      { direction: [1, 0, 0], color: [0, 1, 0], intensity: 2 },
    ],
    exposure: -1,
    toneMapping: 'reinhard',
  };

  it('writes every value, irradiance = color x intensity, and zeroes the unused lights', () => {
    const m = getMaterialProgram(makeVariant({ diffuse: 'burley' }));
    setMaterialUniforms(m, { ...values, lights: [...values.lights, ...values.lights] });
    setMaterialUniforms(m, values);
    const u = m.uniforms;
    expect((u.uAlbedo!.value as THREE.Vector3).toArray()).toEqual([0.9, 0.5, 0.1]);
    expect([u.uMetallic!.value, u.uRoughness!.value, u.uExposure!.value, u.uToneMapping!.value, u.uLightCount!.value]).toEqual([0.25, 0.6, -1, 1, 2]);
    const irradiance = (u.uLightIrradiance!.value as THREE.Vector3[]).map((x) => x.toArray());
    expect(irradiance).toEqual([
      [4, 2, 1],
      [0, 2, 0],
      [0, 0, 0],
      [0, 0, 0],
    ]);
    expect((u.uLightDirection!.value as THREE.Vector3[])[0]!.toArray()).toEqual([0, 0, 2]);
  });

  it('never builds a program: a slider only writes uniforms', () => {
    const m = getMaterialProgram(makeVariant({ diffuse: 'burley' }));
    const count = cachedMaterialCount();
    const fragment = m.fragmentShader;
    for (const roughness of [0, 0.3, 1]) setMaterialUniforms(m, { ...values, roughness, toneMapping: 'aces' });
    expect(cachedMaterialCount()).toBe(count);
    expect(m.fragmentShader).toBe(fragment);
  });

  it('refuses what the GPU must not see, naming the field', () => {
    const m = getMaterialProgram(makeVariant());
    const light = values.lights[0]!;
    expect(() => setMaterialUniforms(m, { ...values, lights: Array(MAX_LIGHTS + 1).fill(light) })).toThrow(/lights: at most 4/);
    expect(() => setMaterialUniforms(m, { ...values, roughness: NaN })).toThrow(/roughness/);
    expect(() => setMaterialUniforms(m, { ...values, albedo: [1, Infinity, 0] })).toThrow(/albedo\[1\]/);
    expect(() => setMaterialUniforms(m, { ...values, lights: [{ ...light, direction: [0, 0, 0] }] })).toThrow(/lights\[0\]\.direction: zero/);
    expect(() => setMaterialUniforms(m, { ...values, toneMapping: 'filmic' as never })).toThrow(/toneMapping/);
    expect(() => setMaterialUniforms(new THREE.ShaderMaterial(), DEFAULT_MATERIAL_UNIFORMS)).toThrow(TypeError);
  });
});

describe('energy texture', () => {
  it('holds (E, 1 - E) of the TS table, node (i, j) at texel (i, j), the loss rounded once from float64', () => {
    const table = energyTable('schlick-ggx');
    const data = energyTextureData('schlick-ggx');
    expect(data.length).toBe(ENERGY_LUT_SIZE * ENERGY_LUT_SIZE * 2);
    for (const [i, j] of [
      [0, 0],
      [5, 0],
      [0, 7],
      [ENERGY_LUT_SIZE - 1, ENERGY_LUT_SIZE - 1],
      [17, 30],
    ] as const) {
      const E = table.E[j * ENERGY_LUT_SIZE + i]!;
      expect(data[(j * ENERGY_LUT_SIZE + i) * 2]).toBe(Math.fround(E));
      expect(data[(j * ENERGY_LUT_SIZE + i) * 2 + 1]).toBe(Math.fround(1 - E));
    }
    // The point of storing the loss: near E = 1 it keeps digits an fp32 E has lost. The shipped
    // table's E are unorm16 (src/brdf/data/unorm16.ts): its smallest loss, one step (1.5e-5), rounded once.
    let k = -1;
    table.E.forEach((E, n) => {
      if (1 - E > 0 && (k < 0 || 1 - E < 1 - table.E[k]!)) k = n;
    });
    expect(1 - table.E[k]!).toBeLessThan(1e-4);
    expect(Math.abs(data[k * 2 + 1]! - (1 - table.E[k]!)) / (1 - table.E[k]!)).toBeLessThan(1e-7);
  });

  it('is an NxN RG float texture with nearest filtering, one per geometry', () => {
    const t = getEnergyTexture('smith-separable');
    expect([t.image.width, t.image.height, t.format, t.type, t.minFilter, t.magFilter, t.generateMipmaps]).toEqual([
      ENERGY_LUT_SIZE,
      ENERGY_LUT_SIZE,
      THREE.RGFormat,
      THREE.FloatType,
      THREE.NearestFilter,
      THREE.NearestFilter,
      false,
    ]);
    expect(getEnergyTexture('smith-separable')).toBe(t);
    expect(getEnergyTexture('schlick-ggx')).not.toBe(t);
  });
});

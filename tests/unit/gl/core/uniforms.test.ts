import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { GEOMETRY_MODELS } from '../../../../src/brdf/index';
import { createProgram, ProgramCache } from '../../../../src/gl/core/programs';
import { buildShader, type ShaderFileSet } from '../../../../src/gl/core/shaderLoader';
import {
  bool,
  declarationOf,
  defineUniforms,
  float,
  floatArray,
  int,
  sourceUniforms,
  texture,
  uniformDrift,
  vec2,
  vec3,
  vec3Array,
} from '../../../../src/gl/core/uniforms';
import { displayProgram, fastProgram, truthProgram } from '../../../../src/gl/furnace/view';
import { IBL_ENTRIES, iblProgram, type IblProgram } from '../../../../src/gl/ibl/programs';
import { getMaterialProgram } from '../../../../src/gl/material/programs';
import { makeVariant } from '../../../../src/gl/material/variants';

const BLOCK = defineUniforms({
  uRoughness: float(0.5),
  uCount: int(),
  uOn: bool(true),
  uSize: vec2(1, 2),
  uAlbedo: vec3(),
  uRows: floatArray(3, 7),
  uLights: vec3Array(2, (i) => [i, 0, 1]),
  uMap: texture(),
});

describe('defineUniforms', () => {
  it('makes fresh uniforms per material, each { value } of its declared type and initial value', () => {
    const a = BLOCK.create();
    const b = BLOCK.create();
    expect(a.uRoughness.value).toBe(0.5);
    expect(a.uOn.value).toBe(true);
    expect(a.uSize.value.toArray()).toEqual([1, 2]);
    expect(a.uRows.value).toEqual([7, 7, 7]);
    expect(a.uLights.value.map((v) => v.toArray())).toEqual([
      [0, 0, 1],
      [1, 0, 1],
    ]);
    expect(a.uMap.value).toBeNull();
    expect(a.uAlbedo.value).not.toBe(b.uAlbedo.value);
    expect(BLOCK.names).toEqual(['uRoughness', 'uCount', 'uOn', 'uSize', 'uAlbedo', 'uRows', 'uLights', 'uMap']);
  });

  it('writes plain inputs with set: arrays into vectors, short lists zero-filled', () => {
    const u = BLOCK.create();
    const albedo = u.uAlbedo.value;
    const map = new THREE.Texture();
    BLOCK.set(u, { uRoughness: 0.25, uAlbedo: [0.1, 0.2, 0.3], uRows: [1], uLights: [[4, 5, 6]], uMap: map });
    expect(u.uRoughness.value).toBe(0.25);
    expect(u.uAlbedo.value).toBe(albedo); // the same Vector3, set in place
    expect(albedo.toArray()).toEqual([0.1, 0.2, 0.3]);
    expect(u.uRows.value).toEqual([1, 0, 0]);
    expect(u.uLights.value.map((v) => v.toArray())).toEqual([
      [4, 5, 6],
      [0, 0, 0],
    ]);
    expect(u.uMap.value).toBe(map);
    expect(u.uCount.value).toBe(0);
  });

  it('types names and values: a misspelt name or a wrong type does not compile', () => {
    const u = BLOCK.create();
    const compileOnly = () => {
      // @ts-expect-error uRoughnes is not declared
      u.uRoughnes.value = 1;
      // @ts-expect-error uOn is a bool
      u.uOn.value = 1;
      // @ts-expect-error a vec3 is written with .set or through BLOCK.set
      u.uAlbedo.value = [1, 1, 1];
      // @ts-expect-error set takes three components for a vec3
      BLOCK.set(u, { uAlbedo: [1, 1] });
    };
    expect(typeof compileOnly).toBe('function');
  });

  it('gives the typed view of its own materials only; an extension is also its base', () => {
    const base = defineUniforms({ uA: float() });
    const more = base.extend({ uB: float(1) });
    const material = new THREE.RawShaderMaterial({ uniforms: more.create() as never });
    expect(more.of(material).uB.value).toBe(1);
    expect(base.of(material).uA.value).toBe(0);
    expect(() => more.of(new THREE.RawShaderMaterial({ uniforms: base.create() as never }))).toThrow(TypeError);
    expect(() => base.of(new THREE.ShaderMaterial())).toThrow(TypeError);
    expect(declarationOf(material)).toBe(more);
    expect(() => more.extend({ uA: float() })).toThrow(/uA is declared twice/);
  });
});

describe('the development check (drift between a declaration and its program)', () => {
  it('reads the uniform declarations of a GLSL source, comments aside', () => {
    const src = 'uniform highp sampler2D uMap; // uniform float uComment;\nuniform vec3 uLights[MAX];\n/* uniform int uBlock; */\nuniform   int uCount;';
    expect([...sourceUniforms(src)]).toEqual(['uMap', 'uLights', 'uCount']);
  });

  it('reports a declared name the GLSL lacks and an active uniform nobody declared, nothing else', () => {
    const source = new Set(['uKept', 'uRenamed', 'uOptimisedOut']);
    const active = new Set(['uKept', 'uRenamed', 'modelMatrix', 'cameraPosition']);
    expect(uniformDrift(['uKept', 'uOldName', 'uOptimisedOut'], source, active, '"p"')).toEqual([
      '[pbr] uniform uOldName declared but not in the program "p"',
      '[pbr] uniform uRenamed in the program but not declared "p"',
    ]);
  });

  it('finds no declared name missing from the GLSL of any program the site builds', () => {
    const materials: THREE.ShaderMaterial[] = [
      getMaterialProgram(makeVariant()),
      getMaterialProgram(makeVariant({ multiScatter: true, view: 'F', normalMap: 'tangent', surface: 'plane' })),
      ...GEOMETRY_MODELS.flatMap((geometry) => (Object.keys(IBL_ENTRIES) as IblProgram[]).map((p) => iblProgram(p, geometry).material)),
      ...[false, true].flatMap((multiScatter) => [
        truthProgram({ geometry: 'schlick-ggx', multiScatter }).material,
        fastProgram({ geometry: 'schlick-ggx', multiScatter }).material,
      ]),
      displayProgram().material,
    ];
    const drift = materials.flatMap((m) => {
      const source = new Set([...sourceUniforms(m.vertexShader), ...sourceUniforms(m.fragmentShader)]);
      return uniformDrift(declarationOf(m)!.names, source, new Set(), m.name);
    });
    expect(drift).toEqual([]);
  });
});

describe('ProgramCache and createProgram', () => {
  const files: ShaderFileSet = {
    'v.vert': 'void main() { gl_Position = vec4(0.0); }',
    'f.frag': 'uniform float uA;\nout highp vec4 c;\nvoid main() { c = vec4(uA); }',
  };
  const vertex = buildShader('v.vert', { stage: 'vertex', files });
  const fragment = buildShader('f.frag', { stage: 'fragment', files });
  const block = defineUniforms({ uA: float(2) });

  it('builds each key once and counts keys by prefix', () => {
    const cache = new ProgramCache();
    let builds = 0;
    const make = (name: string) => {
      builds++;
      return createProgram(name, { vertex, fragment, uniforms: block });
    };
    const a = cache.get('test a', make);
    expect(cache.get('test a', make)).toBe(a);
    cache.get('test b', make);
    cache.get('other', make);
    expect(builds).toBe(3);
    expect([cache.count('test '), cache.count()]).toEqual([2, 3]);
    expect(a.material.name).toBe('test a');
  });

  it('makes a GLSL3 RawShaderMaterial of the loader bodies whose uniforms are the typed object; a pass neither blends nor tests depth', () => {
    const p = createProgram('p', { vertex, fragment, uniforms: block, pass: true });
    expect(p.material).toBeInstanceOf(THREE.RawShaderMaterial);
    expect(p.material.glslVersion).toBe(THREE.GLSL3);
    expect(p.material.fragmentShader).toBe(fragment.body);
    expect(p.material.uniforms).toBe(p.uniforms);
    expect(p.uniforms.uA.value).toBe(2);
    expect([p.material.blending, p.material.depthTest, p.material.depthWrite]).toEqual([THREE.NoBlending, false, false]);
    const scene = createProgram('s', { vertex, fragment, uniforms: block });
    expect([scene.material.blending, scene.material.depthTest]).toEqual([THREE.NormalBlending, true]);
  });
});

/**
 * Programs as three.js materials, and the page's one cache of them.
 *
 *   const program = programCache.get(`pbr-ibl prefilter/${geometry}`, (name) => createProgram(name, {
 *     vertex, fragment,           // BuiltShader, from src/gl/core/shaderLoader.ts
 *     uniforms: PREFILTER,        // a declaration, src/gl/core/uniforms.ts
 *     pass: true,                 // a fullscreen pass: no blending, no depth
 *   }));
 *   program.uniforms.uRoughness.value = r;   // typed; the same object as program.material.uniforms
 *   drawFullscreen(renderer, program.material, { target });
 *
 * Every program is a RawShaderMaterial with glslVersion GLSL3: three.js then prepends exactly
 * `#version 300 es` and two `#define SHADER_*` lines, so it gets the loader's `body` (the source
 * without #version). ShaderMaterial would prepend its own prelude (precision statements from the
 * renderer, ~40 lines of defines and colour-space helpers) and fight the mediump variants.
 * Compile errors are reported as shaders/<file>:<line> by installShaderErrorReporting.
 *
 * The cache key names the program (`pbr-material BRDF_DIFFUSE=...`, `pbr-furnace truth/...`,
 * `dfg-lut ...`, `pbr-ibl ...`) and is the material's name: equal keys share one material and
 * one compiled program, page-wide. A slider never changes a key, so it never compiles anything.
 */
import * as THREE from 'three';
import type { BuiltShader } from './shaderLoader';
import { SHADER_HEADER_MARKER, shaderCompileError, translateShaderLog } from './shaderLoader';
import type { UniformBlock, UniformSpecs, Uniforms } from './uniforms';

export interface ProgramSpec<S extends UniformSpecs> {
  vertex: BuiltShader;
  fragment: BuiltShader;
  uniforms: UniformBlock<S>;
  /** A fullscreen pass (src/gl/core/fullscreenPass.ts): no blending, no depth test or write. */
  pass?: boolean;
}

export interface Program<S extends UniformSpecs> {
  readonly material: THREE.RawShaderMaterial;
  /** material.uniforms, typed by the declaration. */
  readonly uniforms: Uniforms<S>;
}

/** A material from loader-built shaders and a uniform declaration; `name` becomes the material's name. */
export function createProgram<S extends UniformSpecs>(name: string, spec: ProgramSpec<S>): Program<S> {
  const uniforms = spec.uniforms.create();
  const material = new THREE.RawShaderMaterial({
    name,
    glslVersion: THREE.GLSL3,
    vertexShader: spec.vertex.body,
    fragmentShader: spec.fragment.body,
    uniforms: uniforms as unknown as Record<string, THREE.IUniform>,
    ...(spec.pass ? { blending: THREE.NoBlending, depthTest: false, depthWrite: false } : {}),
  });
  return { material, uniforms };
}

export class ProgramCache {
  private readonly programs = new Map<string, Program<UniformSpecs>>();

  /** The program of `key`, made by `create(key)` on first use. */
  get<S extends UniformSpecs>(key: string, create: (name: string) => Program<S>): Program<S> {
    let program = this.programs.get(key);
    if (!program) {
      program = create(key) as unknown as Program<UniformSpecs>;
      this.programs.set(key, program);
    }
    return program as unknown as Program<S>;
  }

  /** Programs made so far whose key starts with `prefix` (all without one). */
  count(prefix = ''): number {
    let n = 0;
    for (const key of this.programs.keys()) if (key.startsWith(prefix)) n++;
    return n;
  }
}

/** The page's programs: material, furnace, IBL and DFG LUT alike. */
export const programCache = new ProgramCache();

/**
 * Make a renderer report GLSL compile errors of loader-built shaders as shaders/<file>:<line>
 * (three.js would print lines of the concatenated source). Shaders not built by the loader are
 * reported with their raw log. `report` defaults to console.error.
 */
export function installShaderErrorReporting(renderer: THREE.WebGLRenderer, report: (message: string, error?: Error) => void = (m) => console.error(m)): void {
  renderer.debug.checkShaderErrors = true;
  renderer.debug.onShaderError = (gl, program, vertexShader, fragmentShader) => {
    for (const shader of [vertexShader, fragmentShader]) {
      if (gl.getShaderParameter(shader, gl.COMPILE_STATUS)) continue;
      const log = gl.getShaderInfoLog(shader) ?? '';
      const source = gl.getShaderSource(shader) ?? '';
      const marker = source.split('\n').find((line) => line.startsWith(SHADER_HEADER_MARKER));
      if (marker === undefined) {
        report(`three.js shader failed to compile:\n${log}`);
        continue;
      }
      const error = shaderCompileError(marker.slice(SHADER_HEADER_MARKER.length).trim(), log);
      report(error.message, error);
    }
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
      const log = gl.getProgramInfoLog(program) ?? '';
      if (log.trim()) report(`program failed to link:\n${translateShaderLog(log)}`);
    }
  };
}

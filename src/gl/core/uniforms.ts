/**
 * Typed uniforms. A program declares its uniforms once,
 *
 *   const PREFILTER = defineUniforms({ uEnvironment: texture<THREE.CubeTexture>(), uRoughness: float(), uFis: bool(true) });
 *
 * and gets, for each material, the uniforms object three.js holds (`PREFILTER.create()`) and a
 * typed view of it (`PREFILTER.of(material)`): `u.uRoughness.value = r` is a number, `u.uFis`
 * a boolean, `u.uEnvironment.value` a cube texture or null, so a misspelt name or a wrong type
 * is a compile error instead of an `undefined!.value` at run time. `set` writes several at once
 * and takes plain arrays for vectors.
 *
 * In development (import.meta.env.DEV), checkProgramUniforms compares a program's declaration
 * with what its GLSL declares and what the compiled program has active, after the program's
 * first draw, and warns about names that drifted apart (src/gl/core/programs.ts calls it).
 */
import * as THREE from 'three';

/** One uniform of a declaration: its GLSL type (for messages), a fresh value, and how a plain input is written. */
export interface UniformType<T, In = T> {
  readonly glsl: string;
  create(): T;
  assign(uniform: { value: T }, input: In): void;
}

const scalar = <T>(glsl: string, init: T): UniformType<T> => ({
  glsl,
  create: () => init,
  assign: (u, x) => (u.value = x),
});

export const float = (init = 0): UniformType<number> => scalar('float', init);
export const int = (init = 0): UniformType<number> => scalar('int', init);
export const uint = (init = 0): UniformType<number> => scalar('uint', init);
export const bool = (init = false): UniformType<boolean> => scalar('bool', init);

export const vec2 = (x = 0, y = 0): UniformType<THREE.Vector2, readonly [number, number]> => ({
  glsl: 'vec2',
  create: () => new THREE.Vector2(x, y),
  assign: (u, v) => void u.value.set(v[0], v[1]),
});

export const vec3 = (x = 0, y = 0, z = 0): UniformType<THREE.Vector3, readonly [number, number, number]> => ({
  glsl: 'vec3',
  create: () => new THREE.Vector3(x, y, z),
  assign: (u, v) => void u.value.set(v[0], v[1], v[2]),
});

/** `float name[length]`; `set` copies the first `length` inputs and zeroes the rest. */
export const floatArray = (length: number, init = 0): UniformType<number[], readonly number[]> => ({
  glsl: `float[${length}]`,
  create: () => new Array<number>(length).fill(init),
  assign: (u, xs) => {
    for (let i = 0; i < length; i++) u.value[i] = xs[i] ?? 0;
  },
});

/** `vec3 name[length]`, each element from `init(i)` (default zero); `set` zeroes elements past the input. */
export const vec3Array = (
  length: number,
  init: (i: number) => readonly [number, number, number] = () => [0, 0, 0],
): UniformType<THREE.Vector3[], readonly (readonly [number, number, number])[]> => ({
  glsl: `vec3[${length}]`,
  create: () => Array.from({ length }, (_, i) => new THREE.Vector3(...init(i))),
  assign: (u, vs) => {
    u.value.forEach((e, i) => {
      const v = vs[i];
      if (v) e.set(v[0], v[1], v[2]);
      else e.set(0, 0, 0);
    });
  },
});

/** A sampler (sampler2D, samplerCube): a three.js texture, null until bound. */
export const texture = <T extends THREE.Texture = THREE.Texture>(): UniformType<T | null> => scalar('sampler', null);

/** A declaration: uniform name -> type (assign is a method, so any UniformType fits). */
export type UniformSpecs = Readonly<Record<string, UniformType<unknown, never>>>;
type ValueOf<U> = U extends UniformType<infer T, infer _In> ? T : never;
type InputOf<U> = U extends UniformType<infer _T, infer In> ? In : never;

/** The uniforms object of a material: `{ uName: { value } }`, typed per name. */
export type Uniforms<S extends UniformSpecs> = { readonly [K in keyof S]: { value: ValueOf<S[K]> } };
/** Plain inputs for `set`: numbers, booleans, textures, [x, y, z] for vectors. */
export type UniformInputs<S extends UniformSpecs> = { [K in keyof S]?: InputOf<S[K]> };

/** Which declaration made each uniforms object (the typed view and the development check read it). */
const declarations = new WeakMap<object, UniformBlock<UniformSpecs>>();

export class UniformBlock<S extends UniformSpecs> {
  constructor(
    readonly specs: S,
    private readonly parent: UniformBlock<UniformSpecs> | null = null,
  ) {}

  /** The declared names, in declaration order. */
  get names(): string[] {
    return Object.keys(this.specs);
  }

  /** Fresh uniforms for one material (three.js keeps this object as material.uniforms). */
  create(): Uniforms<S> {
    const out: Record<string, { value: unknown }> = {};
    for (const [name, spec] of Object.entries(this.specs)) out[name] = { value: spec.create() };
    declarations.set(out, this as unknown as UniformBlock<UniformSpecs>);
    return out as Uniforms<S>;
  }

  /** This declaration and `more` (a program variant with extra uniforms, say). */
  extend<T extends UniformSpecs>(more: T): UniformBlock<S & T> {
    for (const name of Object.keys(more)) if (name in this.specs) throw new Error(`uniform ${name} is declared twice`);
    return new UniformBlock({ ...this.specs, ...more } as S & T, this as unknown as UniformBlock<UniformSpecs>);
  }

  /** Whether `uniforms` was made by this declaration or one extended from it. */
  declares(uniforms: object): boolean {
    for (let b = declarations.get(uniforms) ?? null; b; b = b.parent) if (b === (this as unknown)) return true;
    return false;
  }

  /** The typed uniforms of a material made with `create()` (a TypeError for any other material). */
  of(material: THREE.ShaderMaterial): Uniforms<S> {
    if (!this.declares(material.uniforms))
      throw new TypeError(`${material.name || 'material'}: its uniforms are not of this declaration (${this.names.join(', ')})`);
    return material.uniforms as unknown as Uniforms<S>;
  }

  /** Write several uniforms from plain inputs. */
  set(uniforms: Uniforms<S>, inputs: UniformInputs<S>): void {
    for (const name of Object.keys(inputs) as (keyof S & string)[]) {
      const input = inputs[name];
      if (input === undefined) continue;
      (this.specs[name] as UniformType<unknown, unknown>).assign(uniforms[name] as { value: unknown }, input);
    }
  }
}

export function defineUniforms<S extends UniformSpecs>(specs: S): UniformBlock<S> {
  return new UniformBlock(specs);
}

/** The declaration a material's uniforms were made by, if any. */
export function declarationOf(material: THREE.Material): UniformBlock<UniformSpecs> | undefined {
  const uniforms = (material as THREE.ShaderMaterial).uniforms;
  return uniforms ? declarations.get(uniforms) : undefined;
}

// ---------------------------------------------------------------------------------------------
// The development check: declared names against the program

/** Uniforms three.js sets by itself on every program (WebGLRenderer, p_uniforms.setValue). */
const THREE_BUILTINS: ReadonlySet<string> = new Set([
  'modelMatrix',
  'modelViewMatrix',
  'projectionMatrix',
  'viewMatrix',
  'normalMatrix',
  'cameraPosition',
  'isOrthographic',
]);

/** `uniform <type> uName` (or `uName[N]`) declarations in a GLSL source, preprocessor branches included. */
export function sourceUniforms(source: string): Set<string> {
  const out = new Set<string>();
  const code = source.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');
  for (const m of code.matchAll(/\buniform\s+(?:(?:highp|mediump|lowp)\s+)?\w+\s+(\w+)/g)) out.add(m[1]!);
  return out;
}

/** Names of a linked program's active uniforms (`uLights[0]` -> `uLights`). */
export function activeUniforms(gl: WebGL2RenderingContext, program: WebGLProgram): Set<string> {
  const out = new Set<string>();
  const count = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number;
  for (let i = 0; i < count; i++) {
    const name = gl.getActiveUniform(program, i)?.name;
    if (name) out.add(name.replace(/[[.].*$/, ''));
  }
  return out;
}

/**
 * What drifted between a declaration and a program: a declared name that neither stage's
 * source declares (a uniform a variant's preprocessor or the compiler removed is still in the
 * source, so it is not reported), and an active uniform the declaration lacks (three.js's own
 * matrices and camera position aside). Messages as console.warn prints them.
 */
export function uniformDrift(declared: readonly string[], source: ReadonlySet<string>, active: ReadonlySet<string>, program: string): string[] {
  const out: string[] = [];
  const names = new Set(declared);
  for (const name of declared) if (!source.has(name) && !active.has(name)) out.push(`[pbr] uniform ${name} declared but not in the program ${program}`);
  for (const name of active) if (!names.has(name) && !THREE_BUILTINS.has(name)) out.push(`[pbr] uniform ${name} in the program but not declared ${program}`);
  return out;
}

const checked = new WeakSet<object>();

/**
 * After a draw with `material`: compare its declaration with its compiled program, once per
 * program, and console.warn each drifted name. Development builds only; a material without a
 * declaration (three.js's own) is skipped.
 */
export function checkProgramUniforms(renderer: THREE.WebGLRenderer, material: THREE.Material): void {
  if (!import.meta.env.DEV) return;
  const block = declarationOf(material);
  const program = (renderer.properties.get(material) as { currentProgram?: { program: WebGLProgram } } | undefined)?.currentProgram;
  if (!block || !program || checked.has(program)) return;
  checked.add(program);
  const shader = material as THREE.ShaderMaterial;
  const source = new Set([...sourceUniforms(shader.vertexShader), ...sourceUniforms(shader.fragmentShader)]);
  const active = activeUniforms(renderer.getContext() as WebGL2RenderingContext, program.program);
  for (const message of uniformDrift(block.names, source, active, `"${material.name}"`)) console.warn(message);
}

/** Run checkProgramUniforms after every draw of `object` (its onAfterRender), in development builds. */
export function checkUniformsAfterRender(object: THREE.Object3D): void {
  if (!import.meta.env.DEV) return;
  object.onAfterRender = (renderer, _scene, _camera, _geometry, material) => checkProgramUniforms(renderer, material);
}

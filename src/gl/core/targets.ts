/**
 * Float render targets and float data textures, made one way everywhere: RGBA, no colour space
 * (the values are radiance or table entries, never sRGB), no mipmaps unless a chain is asked
 * for, clamped at the edges, no stencil.
 *
 * Filtering: 'nearest' for what is read with texelFetch or at texel centres (running sums,
 * tables interpolated by hand), 'linear' for what is sampled between texels. RGBA32F is
 * linearly filterable only with OES_texture_float_linear; `filterableFloatType` picks RGBA16F
 * (always filterable) where it is missing.
 */
import * as THREE from 'three';

export type TargetFilter = 'nearest' | 'linear';

export interface FloatTargetOptions {
  /** The texture's name (shows in three.js's and the browser's GPU inspectors). */
  name: string;
  /** Default 'nearest'. */
  filter?: TargetFilter;
  /** THREE.FloatType (default) or THREE.HalfFloatType (see filterableFloatType). */
  type?: typeof THREE.FloatType | typeof THREE.HalfFloatType;
  /** A depth buffer (for rasterised scenes; fullscreen passes need none). Default false. */
  depth?: boolean;
}

const filterOf = (f: TargetFilter = 'nearest') => (f === 'linear' ? THREE.LinearFilter : THREE.NearestFilter);

/** RGBA32F where linear filtering of it is supported, else RGBA16F. */
export function filterableFloatType(renderer: THREE.WebGLRenderer): typeof THREE.FloatType | typeof THREE.HalfFloatType {
  return renderer.extensions.has('OES_texture_float_linear') ? THREE.FloatType : THREE.HalfFloatType;
}

/** A width x height RGBA float render target. */
export function floatTarget(width: number, height: number, o: FloatTargetOptions): THREE.WebGLRenderTarget {
  const filter = filterOf(o.filter);
  const target = new THREE.WebGLRenderTarget(width, height, {
    type: o.type ?? THREE.FloatType,
    format: THREE.RGBAFormat,
    minFilter: filter,
    magFilter: filter,
    wrapS: THREE.ClampToEdgeWrapping,
    wrapT: THREE.ClampToEdgeWrapping,
    generateMipmaps: false,
    depthBuffer: o.depth ?? false,
    stencilBuffer: false,
  });
  target.texture.name = o.name;
  target.texture.colorSpace = THREE.NoColorSpace;
  return target;
}

/**
 * A size x size RGBA32F cube target, bilinear; with `levels`, a mip chain of that many levels
 * that the caller renders level by level (trilinear sampling between them).
 */
export function floatCubeTarget(size: number, o: { name: string; levels?: number }): THREE.WebGLCubeRenderTarget {
  const target = new THREE.WebGLCubeRenderTarget(size, {
    type: THREE.FloatType,
    format: THREE.RGBAFormat,
    depthBuffer: false,
    generateMipmaps: false,
    minFilter: o.levels === undefined ? THREE.LinearFilter : THREE.LinearMipmapLinearFilter,
    magFilter: THREE.LinearFilter,
  });
  // A custom mip chain: three.js makes one framebuffer per level and limits TEXTURE_MAX_LEVEL.
  if (o.levels !== undefined) (target.texture as unknown as { mipmaps: unknown[] }).mipmaps = Array.from({ length: o.levels }, () => ({}));
  target.texture.name = o.name;
  target.texture.colorSpace = THREE.NoColorSpace;
  return target;
}

/** Float data uploaded once (tables, images): width x height texels of `format`, bottom row first. */
export function floatDataTexture(
  data: Float32Array,
  width: number,
  height: number,
  format: THREE.PixelFormat,
  o: { name: string; filter?: TargetFilter },
): THREE.DataTexture {
  const t = new THREE.DataTexture(data, width, height, format, THREE.FloatType);
  t.minFilter = filterOf(o.filter);
  t.magFilter = filterOf(o.filter);
  t.wrapS = THREE.ClampToEdgeWrapping;
  t.wrapT = THREE.ClampToEdgeWrapping;
  t.generateMipmaps = false;
  t.flipY = false;
  t.colorSpace = THREE.NoColorSpace;
  t.name = o.name;
  t.needsUpdate = true;
  return t;
}

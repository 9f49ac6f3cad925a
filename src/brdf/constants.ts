/**
 * The one definition of every constant the reference BRDF and the GLSL twins share.
 * GLSL receives these as generated `#define`s (src/gl), never as repeated literals.
 */

/** pi, to float64. */
export const PI = Math.PI;

/** 1 / pi: the Lambertian normalisation (Lambert 1760; every PBR text). */
export const INV_PI = 1 / Math.PI;

/**
 * Smallest perceptual roughness honoured. Roughness is exact down to this value and clamped to it
 * below: at r = 0 the GGX NDF is a delta (0/0 at the peak). 0.01 gives alpha = 1e-4 and
 * alpha^2 = 1e-8, comfortably inside fp32 (min normal 1.2e-38).
 */
export const MIN_ROUGHNESS = 0.01;

/**
 * Smallest perceptual roughness for half-precision (mediump) evaluation: alpha^2 = r^4 must stay a
 * normal fp16 number (>= 6.1e-5), so r >= 0.089 (Filament, shaders/src/common_material.fs,
 * MIN_PERCEPTUAL_ROUGHNESS on mobile).
 */
export const MIN_ROUGHNESS_MEDIUMP = 0.089;

/** Largest finite IEEE half: D and intermediate products are clamped to it in mediump (Filament). */
export const MEDIUMP_FLT_MAX = 65504;

/** F0 of a typical dielectric, IOR 1.5: ((1.5 - 1) / (1.5 + 1))^2 = 0.04 (glTF 2.0, appendix B). */
export const DIELECTRIC_F0 = 0.04;

/**
 * Squared length of v + l at or below which the half vector is undefined (l = -v): the BRDF is
 * then zero. Tiny, so it only catches exact or near-exact cancellation.
 */
export const HALF_VECTOR_MIN_LENGTH_SQ = 1e-12;

/**
 * Smallest n.v at which tables (split-sum LUT, energy table) are generated: the row for n.v = 0
 * is evaluated here, since the BRDF itself is zero at n.v = 0 while its albedo has a finite limit.
 */
export const TABLE_MIN_NDOTV = 1e-4;

/** Side of the directional-albedo table E(n.v, roughness) used by multi-scatter compensation. */
export const ENERGY_LUT_SIZE = 48;

/**
 * Warp of the energy table's n.v axis: u = mu (1 + w) / (mu + w), w = ENERGY_U_WARP alpha
 * (src/brdf/integrate/energy.ts; 0.5 measured best of 0.1 to 1 for the 48-node table).
 */
export const ENERGY_U_WARP = 0.5;

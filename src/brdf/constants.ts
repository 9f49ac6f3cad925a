/**
 * The one definition of every constant the reference BRDF and the GLSL twins share.
 * GLSL receives these as generated `#define`s (src/gl), never as repeated literals.
 */

/** pi, to float64. */
export const PI = Math.PI;

/** 1 / pi: the Lambertian normalisation (Lambert 1760; every PBR text). */
export const INV_PI = 1 / Math.PI;

/**
 * Smallest perceptual roughness honoured (alphaFromRoughness, src/brdf/roughness.ts). Roughness is
 * exact down to this value and clamped to it below: at r = 0 the GGX NDF is a delta (0/0 at the
 * peak). 0.01 gives alpha = 1e-4 and alpha^2 = 1e-8, comfortably inside fp32 (min normal 1.2e-38).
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

/**
 * Bisection steps that find, along one ray of the visible-normal disk, where the reflected
 * direction crosses the horizon (splitSumClipped, src/brdf/integrate/splitSum.ts). 12 steps put
 * the end of the ray within 2^-12 of the crossing, where the integrand is already ~0 (G -> 0 at
 * n.l = 0), so more steps buy little and fewer leave the kink inside the Gauss rule.
 */
export const SPLIT_SUM_HORIZON_STEPS = 12;

/**
 * The fitted dominant direction of the split sum (src/brdf/integrate/dominantDirection.ts):
 * the true lobe is sampled by splitSumClipped's rule at this order (order^2 points); the mix
 * factor t is found by a scan of SCAN + 1 equally spaced values in [0, BRACKET x the centroid's t]
 * (the optimum lies between the mirror and the centroid, so a bracket a quarter beyond the
 * centroid leaves a margin), then golden-section steps around the best of them (bracket shrunk
 * to 2 / SCAN x 0.618^STEPS = 2e-3 of the search range). How close the fit comes to the L2
 * optimum is tested in tests/unit/brdf/exact.test.ts and, for the GLSL twin, tests/gpu/lut.spec.ts.
 */
export const DOMINANT_DIRECTION_ORDER = 6;
export const DOMINANT_DIRECTION_BRACKET = 1.25;
export const DOMINANT_DIRECTION_SCAN = 8;
export const DOMINANT_DIRECTION_STEPS = 10;
/** 1 / golden ratio, (sqrt(5) - 1) / 2: the interval kept by each golden-section step (Kiefer 1953). */
export const GOLDEN_SECTION = (Math.sqrt(5) - 1) / 2;
/**
 * Smallest angle between v and n (radians) at which the dominant direction is fitted: at n.v = 1,
 * R = n and every t gives the same direction (the fit is undefined); t has a smooth limit there,
 * which the view 1.4 degrees from the normal (n.v = cos 0.025 = 0.9997) stands for.
 */
export const DOMINANT_DIRECTION_MIN_VIEW_ANGLE = 0.025;

/** Side of the directional-albedo table E(n.v, roughness) used by multi-scatter compensation. */
export const ENERGY_LUT_SIZE = 48;

/**
 * Warp of the energy table's n.v axis: u = mu (1 + w) / (mu + w), w = ENERGY_U_WARP alpha
 * (src/brdf/integrate/energy.ts): w sets where the table spends its nodes, on the scale
 * mu ~ alpha of E's grazing fall-off (the table's accuracy is tested in tests/unit/brdf/exact.test.ts).
 */
export const ENERGY_U_WARP = 0.5;

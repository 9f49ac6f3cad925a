import type { Vec3 } from './vec3';
import { add, cross, dot, lengthSq, mix, normalize } from './vec3';
import type { Material } from './models';
import type { BrdfValue } from './evaluateBrdf';
import { MIN_ROUGHNESS } from './constants';
import { Fd_Lambert } from './Fd_Lambert';
import { alphaFromRoughness } from './roughness';

/**
 * The classic, unnormalised Blinn-Phong highlight (n.h)^s, as legacy fixed-function lighting
 * used it: Blinn 1977, "Models of Light Reflection for Computer Synthesized Pictures", eq. 2
 * (the H-vector form of Phong 1975). Used as a specular "BRDF" it is not normalised: its
 * reflected energy depends on s and can exceed 1, which lesson 2 measures. Twin of BlinnPhong in
 * shaders/brdf/BlinnPhong.glsl, with its arguments: NxH2 = |n x h|^2 (as D_GGX takes it) gives
 * (n.h)^s = exp(s ln(1 - NxH2) / 2) without the rounding of n.h that pow(n.h, s) multiplies by s
 * (s = 2 / r^4 is 2e8 at roughness 0.01); beyond 45 degrees (NxH2 > 1/2), where 1 - NxH2 would
 * cancel instead, pow(n.h, s) is the accurate form.
 */
export function BlinnPhong(NdotH: number, NxH2: number, shininess: number): number {
  if (NdotH <= 0) return 0;
  if (NxH2 > 0.5) return NdotH ** shininess;
  return Math.exp(0.5 * shininess * Math.log1p(-NxH2));
}

/**
 * Blinn-Phong exponent that matches a microfacet width: s = 2 / alpha^2 - 2
 * (Walter, Marschner, Li, Torrance 2007, "Microfacet Models for Refraction through Rough
 * Surfaces", sec. 5.2, the Phong-Beckmann correspondence), clamped at 0; alpha from
 * alphaFromRoughness (roughness.ts).
 */
export function shininessFromRoughness(roughness: number): number {
  const alpha = alphaFromRoughness(roughness);
  return Math.max(0, 2 / (alpha * alpha) - 2);
}

/**
 * The legacy model's specular colour k_s: a white highlight on dielectrics (k_s = 1, as
 * fixed-function lighting had it) and the albedo on metals: mix(1, albedo, metallic).
 */
export function blinnPhongSpecularColor(m: Material): Vec3 {
  const t = Math.min(1, Math.max(0, m.metallic));
  return [mix(1, m.albedo[0], t), mix(1, m.albedo[1], t), mix(1, m.albedo[2], t)];
}

/**
 * The legacy Blinn-Phong "BRDF" that lesson 2 measures: Lambert diffuse (1 - metallic) albedo / pi
 * plus k_s (n.h)^s with s = shininessFromRoughness(roughness); no Fresnel and no masking (the
 * legacy model has neither), so it is not energy conserving. Zero below the horizon. Twin of
 * evaluateBlinnPhong in shaders/brdf/BlinnPhong.glsl.
 */
export function evaluateBlinnPhong(m: Material, n: Vec3, v: Vec3, l: Vec3): BrdfValue {
  const zero: BrdfValue = { diffuse: [0, 0, 0], specular: [0, 0, 0] };
  const nn = normalize(n);
  const vv = normalize(v);
  const ll = normalize(l);
  if (!nn || !vv || !ll || !(dot(nn, vv) > 0) || !(dot(nn, ll) > 0)) return zero;
  const h = normalize(add(vv, ll));
  if (!h) return zero;
  const highlight = BlinnPhong(dot(nn, h), lengthSq(cross(nn, h)), shininessFromRoughness(Math.max(m.roughness, MIN_ROUGHNESS)));
  const ks = blinnPhongSpecularColor(m);
  const fd = Fd_Lambert() * (1 - Math.min(1, Math.max(0, m.metallic)));
  return {
    diffuse: [m.albedo[0] * fd, m.albedo[1] * fd, m.albedo[2] * fd],
    specular: [ks[0] * highlight, ks[1] * highlight, ks[2] * highlight],
  };
}

import type { Vec3 } from './vec3';
import { add, dot, mix, normalize } from './vec3';
import type { Material } from './models';
import type { BrdfValue } from './evaluateBrdf';
import { MIN_ROUGHNESS } from './constants';
import { Fd_Lambert } from './Fd_Lambert';

/**
 * The classic, unnormalised Blinn-Phong highlight (n.h)^s, as legacy fixed-function lighting
 * used it: Blinn 1977, "Models of Light Reflection for Computer Synthesized Pictures", eq. 2
 * (the H-vector form of Phong 1975). Used as a specular "BRDF" it is not normalised: its
 * reflected energy depends on s and can exceed 1, which lesson 2 measures.
 */
export function BlinnPhong(NdotH: number, shininess: number): number {
  return NdotH > 0 ? Math.pow(NdotH, shininess) : 0;
}

/**
 * Blinn-Phong exponent that matches a microfacet width: s = 2 / alpha^2 - 2
 * (Walter, Marschner, Li, Torrance 2007, "Microfacet Models for Refraction through Rough
 * Surfaces", sec. 5.2, the Phong-Beckmann correspondence), clamped at 0.
 */
export function shininessFromRoughness(roughness: number): number {
  const alpha = roughness * roughness;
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
 * legacy model has neither), so it is not energy conserving. Zero below the horizon.
 */
export function evaluateBlinnPhong(m: Material, n: Vec3, v: Vec3, l: Vec3): BrdfValue {
  const zero: BrdfValue = { diffuse: [0, 0, 0], specular: [0, 0, 0] };
  const nn = normalize(n), vv = normalize(v), ll = normalize(l);
  if (!nn || !vv || !ll || !(dot(nn, vv) > 0) || !(dot(nn, ll) > 0)) return zero;
  const h = normalize(add(vv, ll));
  if (!h) return zero;
  const highlight = BlinnPhong(dot(nn, h), shininessFromRoughness(Math.max(m.roughness, MIN_ROUGHNESS)));
  const ks = blinnPhongSpecularColor(m);
  const fd = Fd_Lambert() * (1 - Math.min(1, Math.max(0, m.metallic)));
  return {
    diffuse: [m.albedo[0] * fd, m.albedo[1] * fd, m.albedo[2] * fd],
    specular: [ks[0] * highlight, ks[1] * highlight, ks[2] * highlight],
  };
}

/**
 * Schlick's approximation of the Smith G1 term, fitted to GGX.
 * Karis 2013, "Real Shading in Unreal Engine 4", eq. 4 (Schlick 1994 with k remapped):
 * G1(mu) = mu / (mu (1 - k) + k). We use k = alpha / 2 (Karis' choice for IBL; the seed model),
 * with which Schlick-GGX equals exact separable Smith at alpha = 1.
 */
export function G1_SchlickGGX(NdotX: number, k: number): number {
  return NdotX / (NdotX * (1 - k) + k);
}

/** k of Schlick-GGX for a given alpha: alpha / 2 (Karis 2013, for IBL). */
export function k_SchlickGGX(alpha: number): number {
  return alpha / 2;
}

/** Separable Schlick-GGX G(v, l) = G1(v) G1(l) (Karis 2013, eq. 4). */
export function G_SchlickGGX(NdotV: number, NdotL: number, alpha: number): number {
  const k = k_SchlickGGX(alpha);
  return G1_SchlickGGX(NdotV, k) * G1_SchlickGGX(NdotL, k);
}

/**
 * Visibility V = G / (4 n.v n.l) for Schlick-GGX, with the cosines cancelled analytically:
 * V = 1 / (4 (n.v (1 - k) + k) (n.l (1 - k) + k)). Finite as n.v or n.l -> 0.
 */
export function V_SchlickGGX(NdotV: number, NdotL: number, alpha: number): number {
  const k = k_SchlickGGX(alpha);
  return 1 / (4 * (NdotV * (1 - k) + k) * (NdotL * (1 - k) + k));
}

// The fitted dominant direction of the split sum: the t for which the prefilter's head-on lobe
// K_d, d = normalize(mix(R, n, t)), is closest in L2 to the true lobe w = f (n.l) / E(v).
// Twin of dominantDirectionMix in src/brdf/integrate/dominantDirection.ts (the derivation is
// there): maximise C(t) = sum_k w_k D(h_k) (d.l_k)+ over the points of splitSumClipped's rule
// at DOMINANT_DIRECTION_ORDER, by a scan and golden-section search. Needs splitSum.glsl
// (visibleRayEnd, clippedRulePoint; alphaFromRoughness by its roughness.glsl), D_GGX.glsl and the defines
// DOMINANT_DIRECTION_GL_NODES / _WEIGHTS (the Gauss-Legendre rule on [0, 1], generated from the
// TS rule by src/gl/lut/defines.ts, with DFG_LUT_DOMINANT_DIRECTION; else this file is empty).

#ifdef DFG_LUT_DOMINANT_DIRECTION
#define DOMINANT_DIRECTION_POINTS (DOMINANT_DIRECTION_ORDER * DOMINANT_DIRECTION_ORDER)
const float kDirectionNodes[DOMINANT_DIRECTION_ORDER] = DOMINANT_DIRECTION_GL_NODES;
const float kDirectionWeights[DOMINANT_DIRECTION_ORDER] = DOMINANT_DIRECTION_GL_WEIGHTS;

// #region kernelCorrelation
// C(t): how well the prefilter's head-on lobe around d = normalize(mix(R, n, t)) overlaps the
// true lobe, given as points l_k with weights w_k (F = 1). The fit keeps the t that maximises it.
float kernelCorrelation(float mu, float alpha, float t, vec4 lobe[DOMINANT_DIRECTION_POINTS]) {
  vec3 d = normalize(vec3(-sqrt(1.0 - mu * mu) * (1.0 - t), 0.0, mu * (1.0 - t) + t));
  float c = 0.0;
  for (int k = 0; k < DOMINANT_DIRECTION_POINTS; k++) {
    vec3 l = lobe[k].xyz;
    float dl = dot(d, l);
    if (dl <= 0.0) continue;
    // h = normalize(d + l): sin^2(d, h) = |d - l|^2 / 4, from the difference (no 1 - cos
    // cancellation: D needs it to 1e-8 at roughness 0.01).
    vec3 e = d - l;
    float sin2 = 0.25 * dot(e, e);
    c += lobe[k].w * D_GGX(sqrt(1.0 - sin2), sin2, alpha) * dl;
  }
  return c;
}
// #endregion kernelCorrelation

// #region dominantDirectionMix
float dominantDirectionMix(float NdotV, float roughness) {
  float mu = min(cos(DOMINANT_DIRECTION_MIN_VIEW_ANGLE), max(NdotV, TABLE_MIN_NDOTV));
  float alpha = alphaFromRoughness(roughness);
  vec3 v = vec3(sqrt(1.0 - mu * mu), 0.0, mu);
  float G1v = G1_Smith(mu, alpha);
  // The true lobe's points (l, weight); weight 0 for a point below the horizon.
  vec4 lobe[DOMINANT_DIRECTION_POINTS];
  for (int j = 0; j < DOMINANT_DIRECTION_ORDER; j++) {
    float u2 = (float(j) + 0.5) / float(DOMINANT_DIRECTION_ORDER);
    float u1Max = visibleRayEnd(v, u2, alpha);
    for (int i = 0; i < DOMINANT_DIRECTION_ORDER; i++) {
      ClippedPoint p = clippedRulePoint(v, alpha, G1v, u2, u1Max, kDirectionNodes[i], kDirectionWeights[i]);
      lobe[j * DOMINANT_DIRECTION_ORDER + i] = vec4(p.l, p.w);
    }
  }
  // The search range: [0, DOMINANT_DIRECTION_BRACKET x the t of the lobe's centroid]
  // (searchBracket), normalize(mix(R, n, t)) parallel to m = sum w l: t = a / (a + m.x).
  vec2 m = vec2(0.0);
  for (int k = 0; k < DOMINANT_DIRECTION_POINTS; k++) m += lobe[k].w * lobe[k].xz;
  float aC = -v.x * m.y - mu * m.x;
  float hi = clamp(DOMINANT_DIRECTION_BRACKET * (aC + m.x != 0.0 ? aC / (aC + m.x) : 0.0), 0.0, 1.0);
  // A scan of DOMINANT_DIRECTION_SCAN + 1 values of t, then golden-section search (Kiefer 1953)
  // on the two intervals around the best (twin of maximiseScanThenGolden and goldenSectionMax,
  // src/brdf/integrate/goldenSection.ts: on a tie the bracket shrinks toward a).
  int best = 0;
  float fBest = -1.0;
  for (int k = 0; k <= DOMINANT_DIRECTION_SCAN; k++) {
    float fk = kernelCorrelation(mu, alpha, hi * float(k) / float(DOMINANT_DIRECTION_SCAN), lobe);
    if (fk > fBest) {
      best = k;
      fBest = fk;
    }
  }
  const float g = GOLDEN_SECTION;
  float a = hi * float(max(0, best - 1)) / float(DOMINANT_DIRECTION_SCAN);
  float b = hi * float(min(DOMINANT_DIRECTION_SCAN, best + 1)) / float(DOMINANT_DIRECTION_SCAN);
  float x1 = b - g * (b - a);
  float x2 = a + g * (b - a);
  float f1 = kernelCorrelation(mu, alpha, x1, lobe);
  float f2 = kernelCorrelation(mu, alpha, x2, lobe);
  for (int k = 0; k < DOMINANT_DIRECTION_STEPS; k++) {
    if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = kernelCorrelation(mu, alpha, x2, lobe);
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = kernelCorrelation(mu, alpha, x1, lobe);
    }
  }
  return 0.5 * (a + b);
}
// #endregion dominantDirectionMix
#endif

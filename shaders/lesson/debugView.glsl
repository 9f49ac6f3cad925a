// DEBUG_VIEW, the lessons' pictures of one term alone, through the same exposure and tone mapping
// as the shaded image (shaders/material.frag):
//   D, G, F: the term's value for light 0 (no light colour, no cosine; black where light 0 is
//   below the horizon); diffuse, specular: that lobe's lit contribution summed over the lights.
// DEBUG_NONE (the default) shows diffuse + specular.

// #region dispatch
// The value a D, G or F view shows for light 0's terms (nothing in the other views).
vec3 debugTerm(BrdfTerms t) {
#if DEBUG_VIEW == DEBUG_D
  return vec3(t.D);
#elif DEBUG_VIEW == DEBUG_G
  return vec3(t.G);
#elif DEBUG_VIEW == DEBUG_F
  return t.F;
#else
  return vec3(0.0);
#endif
}

// The radiance the view shows, from the lit lobes and light 0's term.
vec3 debugRadiance(vec3 diffuse, vec3 specular, vec3 firstTerm) {
#if DEBUG_VIEW == DEBUG_D || DEBUG_VIEW == DEBUG_G || DEBUG_VIEW == DEBUG_F
  return firstTerm;
#elif DEBUG_VIEW == DEBUG_DIFFUSE
  return diffuse;
#elif DEBUG_VIEW == DEBUG_SPECULAR
  return specular;
#else
  return diffuse + specular;
#endif
}
// #endregion dispatch

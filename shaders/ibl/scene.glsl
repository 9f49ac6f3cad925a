// The analytic scenes of <pbr-ibl>, traced per pixel so that the split sum and the ground truth
// shade exactly the same points: the unit sphere at the origin (src/gl/material/view.ts), or a
// square floor y = 0 of half-size uFloorHalfSize seen at a grazing angle. The camera is a
// pinhole: vertical field of view 2 atan(uTanHalfFov), square pixels, the ray through the centre
// of the fragment (what three.js's projection of the same camera rasterises). uScene is one of
// IBL_SCENE_SPHERE, IBL_SCENE_FLOOR (generated from src/gl/ibl/constants.ts IBL_SCENES).

uniform vec3 uCameraPosition;
uniform vec3 uCameraRight;
uniform vec3 uCameraUp;
uniform vec3 uCameraForward;
uniform float uTanHalfFov;
uniform vec2 uViewSize;
uniform int uScene;
uniform float uFloorHalfSize;

struct SurfaceHit {
  bool hit;
  vec3 p;
  vec3 n; // unit normal
  vec3 v; // unit direction to the camera
};

vec3 cameraRay(vec2 fragCoord) {
  vec2 ndc = fragCoord / uViewSize * 2.0 - 1.0;
  float aspect = uViewSize.x / uViewSize.y;
  return normalize(uCameraForward + ndc.x * uTanHalfFov * aspect * uCameraRight + ndc.y * uTanHalfFov * uCameraUp);
}

// Nearest hit of o + t d with |p| = 1: t^2 + 2 b t + c = 0 (twin of raySphere, materialView.ts).
SurfaceHit traceSphere(vec3 o, vec3 d) {
  SurfaceHit s;
  s.hit = false;
  float b = dot(o, d);
  float c = dot(o, o) - 1.0;
  float disc = b * b - c;
  if (disc < 0.0) return s;
  float t = -b - sqrt(disc);
  if (t <= 0.0) return s;
  s.hit = true;
  s.p = o + t * d;
  s.n = normalize(s.p);
  s.v = -d;
  return s;
}

SurfaceHit traceFloor(vec3 o, vec3 d) {
  SurfaceHit s;
  s.hit = false;
  if (d.y >= 0.0 || o.y <= 0.0) return s;
  float t = -o.y / d.y;
  vec3 p = o + t * d;
  if (abs(p.x) > uFloorHalfSize || abs(p.z) > uFloorHalfSize) return s;
  s.hit = true;
  s.p = vec3(p.x, 0.0, p.z);
  s.n = vec3(0.0, 1.0, 0.0);
  s.v = -d;
  return s;
}

SurfaceHit traceScene(vec2 fragCoord) {
  vec3 d = cameraRay(fragCoord);
  // (WebGL refuses ?: on structures.)
  if (uScene == IBL_SCENE_FLOOR) return traceFloor(uCameraPosition, d);
  return traceSphere(uCameraPosition, d);
}

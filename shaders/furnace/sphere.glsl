// The furnace's sphere grid on a float target: one square cell of `cell` x `cell` pixels
// per sphere, column = roughness value, row = metallic value (row 0 at the top of the
// image, so at the highest y of the target). Each sphere is seen by an orthographic camera
// looking down -z: at the pixel centre the normal is n = (x, y, sqrt(1 - x^2 - y^2)) and the view
// direction v = +z for every pixel, so n.v = n.z covers (0, 1] over the sphere. Twin of
// spherePixelNormal / cellOfPixel in src/gl/furnace/layout.ts (the readout recomputes each pixel's
// n.v there). `cell` is odd (the centre pixel has n.v = 1); FURNACE_SPHERE_MARGIN (a define from
// src/gl/furnace/layout.ts) is the environment's border between the sphere and the cell edge.

// #region furnacePixel
struct FurnacePixel {
  bool inside;   // the pixel centre lies on the sphere
  int column;    // roughness index
  int row;       // metallic index, 0 = top row
  vec3 n;        // unit normal at the pixel centre (world = view space)
  float NdotV;
};

FurnacePixel furnacePixel(ivec2 p, int cell, int rows) {
  FurnacePixel s;
  s.column = p.x / cell;
  int rowFromBottom = p.y / cell;
  s.row = rows - 1 - rowFromBottom;
  ivec2 local = p - ivec2(s.column, rowFromBottom) * cell;
  float radius = 0.5 * float(cell) - FURNACE_SPHERE_MARGIN;
  vec2 d = (vec2(local) + 0.5 - 0.5 * float(cell)) / radius;
  float rho2 = dot(d, d);
  s.inside = rho2 < 1.0;
  float z = sqrt(max(0.0, 1.0 - rho2));
  s.n = vec3(d, z);
  s.NdotV = z;
  return s;
}
// #endregion furnacePixel

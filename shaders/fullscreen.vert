// One triangle that covers the viewport, from gl_VertexID alone (no vertex buffers):
// vertices 0, 1, 2 -> (-1, -1), (3, -1), (-1, 3). Used by the probe and the LUT generator.
void main() {
  vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}

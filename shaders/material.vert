// Material surface (sphere or plane) for <pbr-material>: three.js supplies the matrices and the
// attributes of its SphereGeometry / PlaneGeometry. World-space shading: the model matrix must
// have uniform scale (the normal is transformed by its upper 3x3).
uniform mat4 modelMatrix;
uniform mat4 viewMatrix;
uniform mat4 projectionMatrix;

in vec3 position;
in vec3 normal;
in vec2 uv;

out vec3 vWorldPosition;
out vec3 vWorldNormal;
out vec2 vUv;

void main() {
  vec4 world = modelMatrix * vec4(position, 1.0);
  vWorldPosition = world.xyz;
  vWorldNormal = mat3(modelMatrix) * normal;
  vUv = uv;
  gl_Position = projectionMatrix * viewMatrix * world;
}

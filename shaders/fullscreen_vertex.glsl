// One triangle covering the whole target.
void main() {
  vec2 corner = vec2((gl_VertexID & 1) * 4.0 - 1.0, (gl_VertexID & 2) * 2.0 - 1.0);
  gl_Position = vec4(corner, 0.0, 1.0);
}

layout(location = 0) in vec4 a_vertex;  // x_px, y_px, z_ndc, arc length along the curve (px)
layout(location = 1) in float a_behind_spheres;  // 1: behind a sphere (decided on the CPU)
out vec4 v_vertex;
out float v_behind;

void main() {
  v_vertex = a_vertex;
  v_behind = max(a_behind_spheres, BehindOccluders(a_vertex.xyz));
  gl_Position = PixelToClip(a_vertex.xy, a_vertex.z);
}

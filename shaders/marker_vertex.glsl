layout(location = 0) in vec4 a_marker;  // x_px, y_px, z_ndc, direction angle (radians)
layout(location = 1) in float a_behind_spheres;  // 1: behind a sphere (decided on the CPU)
out vec4 v_marker;
out float v_behind;

void main() {
  v_marker = a_marker;
  v_behind = max(a_behind_spheres, BehindOccluders(a_marker.xyz));
  gl_Position = PixelToClip(a_marker.xy, a_marker.z);
}

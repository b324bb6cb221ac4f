layout(location = 0) in vec3 a_position;  // x_px, y_px, z_ndc
layout(location = 1) in vec3 a_normal;    // camera frame: right, up, toward the viewer
out vec3 v_normal;

void main() {
  v_normal = a_normal;
  gl_Position = PixelToClip(a_position.xy, a_position.z);
}

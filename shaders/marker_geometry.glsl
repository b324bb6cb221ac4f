// A marker becomes a screen-aligned square of half side u_quad_half_px; g_local is the offset
// from the marker centre in the marker's own frame (rotated so that +x is its direction).
layout(points) in;
layout(triangle_strip, max_vertices = 4) out;

in vec4 v_marker[];
in float v_behind[];
uniform float u_quad_half_px;
out vec2 g_local;
flat out float g_behind;

void main() {
  float c = cos(v_marker[0].w), s = sin(v_marker[0].w);
  for (int k = 0; k < 4; ++k) {
    vec2 offset = u_quad_half_px * vec2((k & 1) == 0 ? -1.0 : 1.0, (k & 2) == 0 ? -1.0 : 1.0);
    gl_Position = PixelToClip(v_marker[0].xy + offset, v_marker[0].z);
    g_local = vec2(c * offset.x + s * offset.y, -s * offset.x + c * offset.y);
    g_behind = v_behind[0];
    EmitVertex();
  }
  EndPrimitive();
}

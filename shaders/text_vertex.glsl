layout(location = 0) in vec4 a_glyph;  // x_px, y_px, atlas texel x, atlas texel y
out vec2 v_texel;

void main() {
  v_texel = a_glyph.zw;
  gl_Position = PixelToClip(a_glyph.xy, 0.0);
}

in vec2 v_texel;
uniform sampler2D u_atlas;  // glyph coverage in .r
uniform vec4 u_color;       // straight alpha
out vec4 o_color;           // premultiplied

void main() {
  float coverage = texture(u_atlas, v_texel / vec2(textureSize(u_atlas, 0))).r * u_color.a;
  if (coverage <= 0.0) discard;
  o_color = vec4(u_color.rgb * coverage, coverage);
}

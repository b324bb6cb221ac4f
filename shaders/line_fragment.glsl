in float g_across;
in float g_arc;
in float g_behind;
uniform vec4 u_color;               // straight alpha
uniform float u_line_half_width_px; // drawn half width, at least 0.5 px
uniform float u_alpha_scale;        // width / 1 px for lines thinner than a pixel, else 1
uniform int u_dash_count;           // 0: solid; else on, off, on, off ... (even, at most 8)
uniform float u_dash[8];            // px
uniform float u_dash_offset;        // px
out vec4 o_color;                   // premultiplied

// Coverage of the dash pattern at arc length `arc`, anti-aliased over one pixel.
float DashCoverage(float arc) {
  if (u_dash_count == 0) return 1.0;
  float period = 0.0;
  for (int i = 0; i < u_dash_count; ++i) period += u_dash[i];
  float s = mod(arc + u_dash_offset, period);
  float coverage = 0.0;
  float start = 0.0;
  for (int i = 0; i < u_dash_count; i += 2) {
    float end = start + u_dash[i];
    for (int wrap = -1; wrap <= 1; ++wrap) {
      float t = s + float(wrap) * period;
      coverage = max(coverage, clamp(min(t - start, end - t) + 0.5, 0.0, 1.0));
    }
    start = end + u_dash[i + 1];
  }
  return coverage;
}

void main() {
  if (OutsidePart(g_behind)) discard;
  float coverage = clamp(u_line_half_width_px + 0.5 - abs(g_across), 0.0, 1.0);
  coverage *= DashCoverage(g_arc);
  if (coverage <= 0.0) discard;
  float alpha = u_color.a * u_alpha_scale * coverage;
  o_color = vec4(u_color.rgb * alpha, alpha);
}

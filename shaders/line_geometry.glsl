// Expands one segment p1-p2 of a line strip (with neighbours p0, p3) into a screen-space quad
// of half width u_quad_half_width_px. Ends are mitred with the neighbouring segment so that
// consecutive quads share an edge; where the turn exceeds 120 degrees the ends are square and
// this segment fills the outer wedge of its start with a bevel triangle.
layout(lines_adjacency) in;
layout(triangle_strip, max_vertices = 7) out;

in vec4 v_vertex[];
in float v_behind[];
uniform float u_quad_half_width_px;
out float g_across;  // signed distance from the centre line, px
out float g_arc;     // arc length, px
out float g_behind;

const float kMiterLimitCos = -0.5;  // cos 120 degrees
const float kMinSegmentPx = 1e-4;

vec2 Perp(vec2 d) { return vec2(-d.y, d.x); }

void Emit(vec2 p, int k, float across) {
  gl_Position = PixelToClip(p, v_vertex[k].z);
  g_across = across;
  g_arc = v_vertex[k].w;
  g_behind = v_behind[k];
  EmitVertex();
}

// Offset of a quad corner at joint `p` between directions `d_in` and `d_out` (the segment's
// own direction is `d`); sets `bevel` when the joint is too sharp for a mitre.
vec2 JointOffset(vec2 d_in, vec2 d_out, vec2 d, float h, out bool bevel) {
  bevel = false;
  if (dot(d_in, d_out) < kMiterLimitCos) {
    bevel = true;
    return Perp(d) * h;
  }
  vec2 miter = Perp(normalize(d_in + d_out));
  return miter * (h / dot(miter, Perp(d)));
}

void main() {
  vec2 p0 = v_vertex[0].xy, p1 = v_vertex[1].xy, p2 = v_vertex[2].xy, p3 = v_vertex[3].xy;
  float length12 = length(p2 - p1);
  if (length12 < kMinSegmentPx) return;
  vec2 d = (p2 - p1) / length12;
  float h = u_quad_half_width_px;
  vec2 d_prev = length(p1 - p0) < kMinSegmentPx ? d : normalize(p1 - p0);
  vec2 d_next = length(p3 - p2) < kMinSegmentPx ? d : normalize(p3 - p2);
  bool bevel_start, bevel_end;
  vec2 start = JointOffset(d_prev, d, d, h, bevel_start);
  vec2 end = JointOffset(d, d_next, d, h, bevel_end);
  Emit(p1 + start, 1, h);
  Emit(p1 - start, 1, -h);
  Emit(p2 + end, 2, h);
  Emit(p2 - end, 2, -h);
  EndPrimitive();
  if (bevel_start) {
    float outer = (d_prev.x * d.y - d_prev.y * d.x) > 0.0 ? -1.0 : 1.0;
    Emit(p1, 1, 0.0);
    Emit(p1 + outer * h * Perp(d_prev), 1, outer * h);
    Emit(p1 + outer * h * Perp(d), 1, outer * h);
    EndPrimitive();
  }
}

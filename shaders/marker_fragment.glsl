in vec2 g_local;
flat in float g_behind;
uniform int u_shape;  // MarkerShape: circle, square, diamond, triangle up, triangle down, arrow
uniform float u_radius_px;      // radius of the circumscribed circle
uniform float u_edge_half_px;   // half the edge width (0: no edge)
uniform vec4 u_fill;            // straight alpha
uniform vec4 u_edge;
out vec4 o_color;               // premultiplied

// Signed distance (px, negative inside) to the convex polygon with unit vertices `v` scaled
// by `r`: the largest distance to its edge lines (exact inside, mitred outside).
float ConvexPolygon(vec2 p, vec2 a, vec2 b, vec2 c, float r) {
  vec2 v[3] = vec2[3](a * r, b * r, c * r);
  float d = -1e9;
  for (int i = 0; i < 3; ++i) {
    vec2 e = v[(i + 1) % 3] - v[i];
    vec2 n = normalize(vec2(e.y, -e.x));
    d = max(d, dot(p - v[i], n));
  }
  return d;
}

float ShapeDistance(vec2 p, float r) {
  const float kHalfSqrt2 = 0.70710678;
  if (u_shape == 0) return length(p) - r;
  if (u_shape == 1) {
    vec2 q = abs(p) - vec2(r * kHalfSqrt2);
    return length(max(q, 0.0)) + min(max(q.x, q.y), 0.0);
  }
  if (u_shape == 2) return (abs(p.x) + abs(p.y) - r) * kHalfSqrt2;
  // Equilateral triangles inscribed in the circle; counter-clockwise vertices.
  const vec2 kTop = vec2(0.0, 1.0), kLeft = vec2(-0.8660254, -0.5), kRight = vec2(0.8660254, -0.5);
  if (u_shape == 3) return ConvexPolygon(p, kTop, kLeft, kRight, r);
  if (u_shape == 4) return ConvexPolygon(-p, kTop, kLeft, kRight, r);
  // Arrow head pointing along +x with a notched back: the union of two triangles.
  const vec2 kTip = vec2(1.0, 0.0), kNotch = vec2(-0.45, 0.0);
  const vec2 kBackUp = vec2(-0.8, 0.6), kBackDown = vec2(-0.8, -0.6);
  return min(ConvexPolygon(p, kTip, kBackUp, kNotch, r), ConvexPolygon(p, kTip, kNotch, kBackDown, r));
}

void main() {
  if (OutsidePart(g_behind)) discard;
  float d = ShapeDistance(g_local, u_radius_px);
  float fill = clamp(0.5 - d, 0.0, 1.0) * u_fill.a;
  vec4 color = vec4(u_fill.rgb * fill, fill);
  if (u_edge_half_px > 0.0) {
    float edge = clamp(u_edge_half_px + 0.5 - abs(d), 0.0, 1.0) * u_edge.a;
    color = vec4(u_edge.rgb * edge, edge) + color * (1.0 - edge);
  }
  if (color.a <= 0.0) discard;
  o_color = color;
}

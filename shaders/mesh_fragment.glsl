in vec3 v_normal;
uniform vec4 u_fill;   // straight alpha
uniform vec3 u_light;  // unit, camera frame
uniform float u_ambient;
uniform float u_diffuse;
out vec4 o_color;      // premultiplied

void main() {
  float lambert = max(dot(normalize(v_normal), u_light), 0.0);
  vec3 shaded = u_fill.rgb * min(u_ambient + u_diffuse * lambert, 1.0);
  o_color = vec4(shaded * u_fill.a, u_fill.a);
}

// MSAA resolve: each pixel is the mean of its samples, summed in sample order from zero and then
// scaled by 1/samples, the arithmetic of the GL's own resolve in Mesa (util_blitter's resolve
// shader), so that the pixels are those of glBlitFramebuffer's.
uniform sampler2DMS u_samples;
uniform int u_sample_count;
out vec4 o_color;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < u_sample_count; ++i) sum += texelFetch(u_samples, pixel, i);
  o_color = sum * (1.0 / float(u_sample_count));
}

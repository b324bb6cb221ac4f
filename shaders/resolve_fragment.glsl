// MSAA resolve: each pixel is the mean of its samples, summed in sample order from zero and then
// scaled by 1/samples, the arithmetic of the GL's own resolve in Mesa (util_blitter's resolve
// shader), so that the pixels are those of glBlitFramebuffer's. Four samples (llvmpipe's only
// multisample count) are fetched with constant indices: a loop's run-time sample index costs
// the rasteriser threads about 1 ms more per 720p animation frame.
uniform sampler2DMS u_samples;
uniform int u_sample_count;
out vec4 o_color;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  if (u_sample_count == 4) {
    sum += texelFetch(u_samples, pixel, 0);
    sum += texelFetch(u_samples, pixel, 1);
    sum += texelFetch(u_samples, pixel, 2);
    sum += texelFetch(u_samples, pixel, 3);
  } else {
    for (int i = 0; i < u_sample_count; ++i) sum += texelFetch(u_samples, pixel, i);
  }
  o_color = sum * (1.0 / float(u_sample_count));
}

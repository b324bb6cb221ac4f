// Shared by every stage (the renderer prepends "#version 330 core" and this file).
// Vertices arrive in render-target pixels (x right, y up, origin bottom-left) with NDC depth.
uniform vec2 u_target_px;            // render-target size in pixels
uniform vec2 u_band_origin_px;       // the band drawn: its lower-left corner in the target ...
uniform vec2 u_band_px;              // ... and its size (the whole target: (0, 0), u_target_px)
uniform sampler2D u_occluder_depth;  // window depth of the opaque surfaces (1 = none)
uniform int u_occlusion;             // 1: classify vertices as behind a surface or not

// Window-depth tolerance: a point on a surface counts as in front of it. 1e-3 of the depth
// range is far above tessellation and float error, and far below the sphere's thickness
// except within a fraction of a pixel of its silhouette.
const float kOccluderDepthTolerance = 1e-3;

// A target pixel position in the band's clip space (outside [-1, 1] where it is outside the band).
vec4 PixelToClip(vec2 px, float z_ndc) {
  return vec4((px - u_band_origin_px) / u_band_px * 2.0 - 1.0, z_ndc, 1.0);
}

// 1.0 when the point lies behind an opaque surface, else 0.0.
float BehindOccluders(vec3 p) {
  if (u_occlusion == 0) return 0.0;
  ivec2 texel = clamp(ivec2(floor(p.xy)), ivec2(0), ivec2(u_target_px) - 1);
  float occluder = texelFetch(u_occluder_depth, texel, 0).r;
  return (p.z * 0.5 + 0.5) > occluder + kOccluderDepthTolerance ? 1.0 : 0.0;
}

// Which part of an item a pass draws: 0 all, 1 the part in front, 2 the part behind surfaces.
uniform int u_part;
bool OutsidePart(float behind) {
  return (u_part == 1 && behind > 0.5) || (u_part == 2 && behind <= 0.5);
}

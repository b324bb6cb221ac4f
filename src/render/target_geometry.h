#pragma once
// CPU half of the renderer: figure coordinates -> render-target pixels (x right, y up, origin
// bottom-left) with NDC depth, and the vertex streams the shaders expect. Double precision;
// floats only in the streams.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "figure/figure.h"

namespace gyrophase::render {

class TargetFrame {
 public:
  // px_per_pt: render-target pixels per page point (dpi / 72 · supersampling factor).
  TargetFrame(const figure::Figure& figure, double px_per_pt);

  double px_per_pt() const { return px_per_pt_; }
  const figure::Figure& figure() const { return figure_; }
  // (x_px, y_px, z_ndc); z_ndc = −depth / D_view with D_view bounding the view's items, so
  // nearer is smaller (GL_LESS); 0 in the page frame.
  Eigen::Vector3d ToTarget(int frame, const figure::Point& p) const;
  // Page-frame direction (unit, or zero) of a frame's direction vector.
  Eigen::Vector2d PageDirection(int frame, const figure::Point& direction) const;
  // Camera-frame components (right, up, toward viewer) of a world direction in `view`.
  Eigen::Vector3d CameraFrame(int view, const Eigen::Vector3d& direction) const;
  // 1 when p lies behind one of the view's spheres, else 0. Decided analytically (a point on a
  // sphere is behind it exactly when it is on the far hemisphere), so curves on the sphere
  // that graze the silhouette do not flicker between the two styles.
  float BehindSpheres(int frame, const figure::Point& p) const;

 private:
  const figure::Figure& figure_;
  double px_per_pt_;
  std::vector<double> depth_range_;
  std::vector<const figure::Sphere*> spheres_;
};

// GL_LINE_STRIP_ADJACENCY stream of (x_px, y_px, z_ndc, arc_px, behind spheres) for a polyline;
// points closer than 1e-3 px to the previous one are dropped. Empty when fewer than two remain.
inline constexpr int kLineStride = 5;
std::vector<float> LineStrip(const TargetFrame& frame, const figure::Polyline& line);

// (x_px, y_px, z_ndc, direction angle in radians, behind spheres) per marker.
inline constexpr int kMarkerStride = 5;
std::vector<float> MarkerPoints(const TargetFrame& frame, const figure::MarkerSet& markers);

struct TriangleMesh {
  std::vector<float> vertices;  // x_px, y_px, z_ndc, camera-frame normal (3)
  std::vector<std::uint32_t> indices;
};

TriangleMesh MeshTriangles(const TargetFrame& frame, const figure::Mesh& mesh);

// How much of a sphere's surface its triangles must carry.
enum class SphereSurface {
  // The visible hemisphere in stacks: normals and depth follow the surface (for shading that
  // varies across it, and for the meshes and spheres drawn after it, which test its depth).
  kHemisphere,
  // The same silhouette ring's polygon alone, cut into fat triangles of its vertices: the same
  // covered samples (the union of the triangles is the same polygon, its boundary the same
  // edges, so the rasteriser's rules give each sample the same coverage), with 1/95 of the
  // triangles, the largest of which cover whole tiles. Only for a sphere of one colour
  // (UniformShading) whose depth nothing reads.
  kSilhouette,
};

// Whether the mesh shader's fill · min(ambient + diffuse · lambert, 1) is the same on every
// fragment: no diffuse term, or an ambient term that saturates it.
bool UniformShading(const figure::Shading& shading);

// The visible hemisphere of a sphere, its pole toward the viewer, so that the silhouette is a
// ring of vertices on the exact circle (chord error below kSilhouetteTolerancePx).
TriangleMesh SphereTriangles(const TargetFrame& frame, const figure::Sphere& sphere,
                             SphereSurface surface);
inline constexpr double kSilhouetteTolerancePx = 0.05;

// The sphere's silhouette (page frame, closed) for its outline.
figure::Polyline SphereOutline(const figure::Figure& figure, const TargetFrame& frame,
                               const figure::Sphere& sphere);

}  // namespace gyrophase::render

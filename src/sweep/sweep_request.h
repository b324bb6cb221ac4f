#pragma once
// A parameter study (gyrophase sweep): a base scene, the points of parameter space to evaluate
// it at, and what to compute at each (docs/sweep.md). Points are either
//   a grid: the product of the axes' values, point index row-major (the first axis slowest,
//           the last fastest), or
//   a list: every axis holds one value per point (the columns of a --points CSV).
// The request is pure data; RequestHash() identifies it, so that the parts of a sharded run
// are known to belong together (sweep_part.h).

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dynamics/validation.h"
#include "model/scene.h"
#include "sweep/sweep_axis.h"

namespace gyrophase::sweep {

inline constexpr std::size_t kMaxSweepPoints = 10'000'000;

enum class SweepQuantity { kClosedLoop, kSpeeds, kTopology, kDrift, kValidate };
// "closed_loop", "speeds", "topology", "drift", "validate"
std::string_view ToString(SweepQuantity q);
// Parses one name (nullopt if unknown).
std::optional<SweepQuantity> ParseQuantity(std::string_view name);
inline constexpr std::string_view kQuantityNames = "closed_loop, speeds, topology, drift, validate";

struct RefineRequest {
  SweepQuantity quantity = SweepQuantity::kTopology;  // whose signature is compared
  // Bisection stops when the bracket is at most this fraction of its grid spacing (in log(value)
  // on a log axis).
  double tolerance = 1e-6;
};

struct SweepRequest {
  std::string scene_text;    // the base scene's text (the built-in one when none is given)
  std::string scene_source;  // its path in messages ("default", "<stdin>", a file)
  std::vector<std::string> overrides;  // --set KEY=VALUE over the base scene, in order
  std::vector<SweepAxis> axes;
  bool list = false;                   // axes are the columns of a point list (all of one length)
  std::string points_sha256;           // of the --points file (list), for the request hash
  std::vector<SweepQuantity> compute;  // distinct, in the order of SweepQuantity
  // drift: start points in body axes (not normalised); empty: the scene's [spin] n.
  std::vector<Eigen::Vector3d> drift_from;
  // validate: the options of `gyrophase validate` (t_end > 0 required).
  ValidationOptions validate;
  std::optional<RefineRequest> refine;

  std::size_t PointCount() const;
  // The value index of every axis at point `point`.
  std::vector<std::size_t> Coordinates(std::size_t point) const;
  // KEY=VALUE of every axis at `point` (the overrides after `overrides`).
  std::vector<std::string> PointOverrides(std::size_t point) const;
  bool Computes(SweepQuantity q) const;
};

// Throws InputError when the request cannot run: no axis, no quantity, a key given twice, the
// grid beyond kMaxSweepPoints (checked before anything is allocated for it), a list whose
// columns differ in length, --refine on a list or with a quantity not computed, or on a grid
// axis without numbers, validate without t_end.
void CheckRequest(const SweepRequest& request);

// The canonical description of the request (JSON text, keys sorted): what it computes and over
// which scene (its SHA-256, not its path), with `version` (of gyrophase). The sweep's outputs
// carry it as their "request".
std::string CanonicalRequest(const SweepRequest& request, std::string_view version);
// SHA-256 of CanonicalRequest, 64 hex digits.
std::string RequestHash(const SweepRequest& request, std::string_view version);

}  // namespace gyrophase::sweep

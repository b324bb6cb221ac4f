#pragma once
// What a sweep computes at one point of its request (sweep_request.h), as rows of its table
// (sweep_table.h). The scene of a point is the base scene with the request's --set overrides
// and then the point's KEY=VALUE applied (io/scene_file.h): a value the scene reader refuses is
// a SceneError naming the key "(from --vary)" — the request itself is wrong, and the sweep
// stops. A quantity that is not defined at a point (no stable stationary speed for topology, a
// degenerate portrait, an anisotropic suspension for drift, an unstable axis for validate) is
// an InputError there: it becomes a row with status "error" and the message, and the sweep
// goes on. Per quantity:
//   closed_loop  one row per axis x, y, z: verdict, margin, number of poles
//   speeds       one row per stationary speed (one row with no speed when there is none):
//                Ω, stability ("invalid" where the suspension does not hold the rotor),
//                multiplicity, slope, and the regime validity at that speed (model/validity.h)
//   topology     one row: the counts of the portrait at the scene's spin (pipeline/
//                scene_energy.h; the separatrices traced, no orbits) and its signature
//   drift        one row per start (the request's, else [spin] n): pipeline/scene_drift.h
//   validate     one row: the errors of `gyrophase validate` with the request's options
// Evaluation reads nothing but its arguments: points are evaluated concurrently.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "model/scene.h"
#include "sweep/sweep_request.h"
#include "sweep/sweep_table.h"

namespace gyrophase::sweep {

// The signature --refine compares (a boundary lies between two points whose signatures
// differ):
//   topology     the topology signature (sweep_table.h, column "signature")
//   speeds       <stable>s<unstable>u, then <semi>t when semi-stable (tangent) zeros exist,
//                then "-invalid" when the suspension does not hold the rotor
//   closed_loop  one letter per axis: s stable, m marginal, u unstable
// "error" where the quantity is not defined.
struct PointResult {
  std::vector<SweepRow> rows;
  std::string signature;  // of the refined quantity; empty without --refine
};

class SweepEvaluator {
 public:
  // Parses the base scene with the --set overrides (a SceneError names them "(from --set)").
  explicit SweepEvaluator(const SweepRequest& request);

  const SweepRequest& Request() const { return request_; }
  const SweepColumns& Columns() const { return columns_; }
  // The base scene (with --set), for provenance.
  const Scene& BaseScene() const { return base_; }

  // The scene at `point`; with `axis`, that axis's value replaced by `value` (a bisection point).
  Scene SceneAt(std::size_t point, std::optional<std::size_t> axis = std::nullopt,
                double value = 0.0) const;
  // The rows of every computed quantity at `point`, and the refined quantity's signature.
  PointResult Evaluate(std::size_t point) const;
  // The refined quantity's signature at `point`, with `axis` set to `value` when given.
  std::string SignatureAt(std::size_t point, std::optional<std::size_t> axis = std::nullopt,
                          double value = 0.0) const;

 private:
  const SweepRequest& request_;
  SweepColumns columns_;
  Scene base_;
};

}  // namespace gyrophase::sweep

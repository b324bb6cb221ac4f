#pragma once
// The atlas of a sweep (gyrophase sweep --plot, sweep-merge --plot): the table (sweep_table.h)
// turned into the plain data of plot/atlas_figure.h.
//
// One varied key: curves against it of
//   speeds       Ω of every stationary speed, in series "stable", "unstable" and (where the
//                suspension does not hold the rotor) "invalid"; a branch joins the i-th speed of
//                neighbouring points while their speeds signature (sweep_evaluate.h) is the
//                same, so branches end where speeds appear, vanish or change stability; a
//                located boundary where the count changes by two is a fold, marked at the mean
//                of the closest pair of speeds on the side that has them
//   drift        the mean σ rate, one series per start
//   closed_loop  the margin of each axis x, y, z
// Two varied keys (a grid): a map of the first key (x) and the second (y), each cell
// coloured by its
//   topology     signature ("not defined" where the portrait is not)
//   speeds       stable and unstable speed counts ("1 stable, 2 unstable", "no speed",
//                "suspension unstable")
//   closed_loop  verdict ("stable", "unstable: x, z")
// with the located boundary rows as points, joined into lines where neighbouring ones separate
// the same two signatures.
// `by` picks the quantity; by default the first computed of topology, speeds, closed_loop
// (maps) or speeds, drift, closed_loop (curves). InputError when the table cannot be drawn so:
// more than two keys, a point list, a key whose values are not all numbers, a quantity not in
// the table.

#include <optional>
#include <string>
#include <vector>

#include "plot/atlas_figure.h"
#include "sweep/sweep_request.h"
#include "sweep/sweep_table.h"

namespace gyrophase::sweep {

struct AtlasAxis {
  std::string key;
  std::vector<double> values;  // the grid's values in the request's order
  bool log = false;
};

struct SweepAtlas {
  std::optional<plot::AtlasCurveData> curve;  // one key
  std::optional<plot::AtlasMapData> map;      // two keys
};

// The axes of a request's grid (InputError: a point list, or a key with a non-number value).
std::vector<AtlasAxis> AtlasAxesOf(const SweepRequest& request);
// The same from a canonical request (CanonicalRequest's JSON text, as a part carries it).
std::vector<AtlasAxis> AtlasAxesOfCanonical(const std::string& canonical_request);

SweepAtlas AtlasOfTable(const std::vector<SweepColumn>& columns, const std::vector<SweepRow>& rows,
                        const std::vector<AtlasAxis>& axes, std::optional<SweepQuantity> by);

}  // namespace gyrophase::sweep

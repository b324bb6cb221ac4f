#include "sweep/sweep_atlas.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>

#include "model/error.h"

namespace gyrophase::sweep {
namespace {

[[noreturn]] void Refuse(const std::string& problem, const std::string& allowed) {
  throw InputError("--plot: " + problem + "; allowed: " + allowed);
}

// Cells of the table by column name.
class Table {
 public:
  Table(const std::vector<SweepColumn>& columns, const std::vector<SweepRow>& rows) : rows_(rows) {
    for (std::size_t i = 0; i < columns.size(); ++i) index_[columns[i].name] = i;
  }
  bool Has(const std::string& name) const { return index_.count(name) > 0; }
  const SweepCell& At(const SweepRow& row, const std::string& name) const {
    return row[index_.at(name)];
  }
  std::string Text(const SweepRow& row, const std::string& name) const {
    const auto* s = std::get_if<std::string>(&At(row, name));
    return s ? *s : std::string();
  }
  std::optional<double> Number(const SweepRow& row, const std::string& name) const {
    if (!Has(name)) return std::nullopt;
    const SweepCell& c = At(row, name);
    if (const auto* d = std::get_if<double>(&c)) return *d;
    if (const auto* i = std::get_if<std::int64_t>(&c)) return static_cast<double>(*i);
    return std::nullopt;
  }
  const std::vector<SweepRow>& Rows() const { return rows_; }

 private:
  const std::vector<SweepRow>& rows_;
  std::map<std::string, std::size_t> index_;
};

bool Computed(const Table& t, SweepQuantity q) {
  const std::string name(ToString(q));
  for (const SweepRow& row : t.Rows())
    if (t.Text(row, "result") == name) return true;
  return false;
}

SweepQuantity Choose(const Table& t, std::optional<SweepQuantity> by,
                     std::initializer_list<SweepQuantity> order, const std::string& allowed) {
  if (by) {
    if (std::find(order.begin(), order.end(), *by) == order.end())
      Refuse("it does not draw " + std::string(ToString(*by)) + " here", allowed);
    if (!Computed(t, *by))
      Refuse(std::string(ToString(*by)) + " is not in the table", "a quantity of --compute");
    return *by;
  }
  for (SweepQuantity q : order)
    if (Computed(t, q)) return q;
  Refuse("the table has nothing it draws", allowed);
}

// The speeds of each point: (Ω, stability), ascending, and the point's signature.
struct PointSpeeds {
  std::vector<std::pair<double, std::string>> speeds;
  bool holds = true;
  bool defined = false;
  std::string Signature() const {
    std::string s = holds ? "" : "invalid:";
    for (const auto& [omega, stability] : speeds) s += stability + ",";
    return s;
  }
};

std::map<std::int64_t, PointSpeeds> SpeedsByPoint(const Table& t) {
  std::map<std::int64_t, PointSpeeds> out;
  for (const SweepRow& row : t.Rows()) {
    if (t.Text(row, "result") != "speeds" || t.Text(row, "status") != "ok") continue;
    const auto point = t.Number(row, "point");
    if (!point) continue;
    PointSpeeds& p = out[static_cast<std::int64_t>(*point)];
    p.defined = true;
    if (const auto* holds = std::get_if<bool>(&t.At(row, "suspension_holds"))) p.holds = *holds;
    if (const auto omega = t.Number(row, "omega"))
      p.speeds.emplace_back(*omega, t.Text(row, "stability"));
  }
  return out;
}

plot::AtlasCurveData SpeedCurves(const Table& t, const AtlasAxis& axis) {
  plot::AtlasCurveData d;
  d.x_label = axis.key;
  d.x_log = axis.log;
  d.y_label = "stationary speed Ω, rad/s";
  d.mark_label = "fold";
  const std::map<std::int64_t, PointSpeeds> points = SpeedsByPoint(t);
  const std::vector<std::string> kinds = {"stable", "unstable", "invalid"};
  std::map<std::string, std::size_t> series;
  for (const std::string& k : kinds) {
    series[k] = d.series.size();
    d.series.push_back(
        {k == "invalid" ? "invalid (suspension unstable)" : k + " speed", k == "stable", {}});
  }
  series["semi-stable"] = series["unstable"];
  // Branches: the i-th speed of consecutive points with the same signature.
  std::vector<std::size_t> order(axis.values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return axis.values[a] < axis.values[b]; });
  std::vector<std::vector<Eigen::Vector2d>> open;  // the current branch of each speed index
  std::vector<std::string> open_kind;
  std::string previous;
  const auto close = [&] {
    for (std::size_t i = 0; i < open.size(); ++i)
      if (!open[i].empty()) d.series[series[open_kind[i]]].branches.push_back(open[i]);
    open.clear();
    open_kind.clear();
  };
  for (std::size_t p : order) {
    const auto it = points.find(static_cast<std::int64_t>(p));
    if (it == points.end()) {
      close();
      previous.clear();
      continue;
    }
    const PointSpeeds& s = it->second;
    const std::string signature = s.Signature();
    if (signature != previous) close();
    previous = signature;
    open.resize(s.speeds.size());
    open_kind.resize(s.speeds.size());
    for (std::size_t i = 0; i < s.speeds.size(); ++i) {
      open[i].emplace_back(axis.values[p], s.speeds[i].first);
      open_kind[i] = s.holds ? s.speeds[i].second : "invalid";
    }
  }
  close();
  // Folds: a boundary where the number of speeds changes by two.
  for (const SweepRow& row : t.Rows()) {
    if (t.Text(row, "result") != "boundary" || t.Text(row, "boundary_key") != axis.key) continue;
    const auto x = t.Number(row, axis.key);
    if (!x) continue;
    // The grid neighbours around x.
    const PointSpeeds* richer = nullptr;
    std::size_t fewer = 0;
    for (std::size_t a = 0; a + 1 < order.size(); ++a) {
      const double lo = axis.values[order[a]], hi = axis.values[order[a + 1]];
      if (!(*x >= lo && *x <= hi)) continue;
      const auto l = points.find(static_cast<std::int64_t>(order[a]));
      const auto h = points.find(static_cast<std::int64_t>(order[a + 1]));
      if (l == points.end() || h == points.end()) break;
      const std::size_t nl = l->second.speeds.size(), nh = h->second.speeds.size();
      if (std::max(nl, nh) != std::min(nl, nh) + 2) break;
      richer = nl > nh ? &l->second : &h->second;
      fewer = std::min(nl, nh);
      break;
    }
    if (!richer || richer->speeds.size() < 2 || fewer + 2 != richer->speeds.size()) continue;
    std::size_t best = 0;
    for (std::size_t i = 1; i + 1 < richer->speeds.size(); ++i)
      if (richer->speeds[i + 1].first - richer->speeds[i].first <
          richer->speeds[best + 1].first - richer->speeds[best].first)
        best = i;
    d.marks.emplace_back(*x, 0.5 * (richer->speeds[best].first + richer->speeds[best + 1].first));
  }
  std::vector<plot::AtlasCurveData::Series> kept;
  for (auto& s : d.series)
    if (!s.branches.empty()) kept.push_back(std::move(s));
  d.series = std::move(kept);
  return d;
}

// A curve per group of rows of `result` (group column, e.g. start or axis) of column `y`.
plot::AtlasCurveData GroupCurves(const Table& t, const AtlasAxis& axis, const std::string& result,
                                 const std::string& group, const std::string& y,
                                 const std::string& y_label, const std::string& group_label) {
  plot::AtlasCurveData d;
  d.x_label = axis.key;
  d.x_log = axis.log;
  d.y_label = y_label;
  std::map<std::string, std::map<double, double>> by_group;  // group -> x -> y
  std::vector<std::string> groups;
  for (const SweepRow& row : t.Rows()) {
    if (t.Text(row, "result") != result) continue;
    const auto point = t.Number(row, "point");
    const SweepCell& g = t.At(row, group);
    const std::string name = std::holds_alternative<std::string>(g) ? std::get<std::string>(g)
                             : std::holds_alternative<std::int64_t>(g)
                                 ? std::to_string(std::get<std::int64_t>(g))
                                 : std::string();
    if (std::find(groups.begin(), groups.end(), name) == groups.end()) groups.push_back(name);
    const auto value = t.Number(row, y);
    if (!point || t.Text(row, "status") != "ok" || !value || !std::isfinite(*value)) {
      if (point) by_group[name][axis.values[static_cast<std::size_t>(*point)]] = NAN;
      continue;
    }
    by_group[name][axis.values[static_cast<std::size_t>(*point)]] = *value;
  }
  for (const std::string& g : groups) {
    plot::AtlasCurveData::Series s{group_label + " " + g, true, {}};
    std::vector<Eigen::Vector2d> branch;
    for (const auto& [x, v] : by_group[g]) {
      if (std::isnan(v)) {
        if (!branch.empty()) s.branches.push_back(std::move(branch));
        branch.clear();
        continue;
      }
      branch.emplace_back(x, v);
    }
    if (!branch.empty()) s.branches.push_back(std::move(branch));
    if (!s.branches.empty()) d.series.push_back(std::move(s));
  }
  return d;
}

std::string SpeedsCategory(const PointSpeeds& p) {
  if (!p.holds) return "suspension unstable";
  int stable = 0, unstable = 0;
  for (const auto& [omega, stability] : p.speeds) (stability == "stable" ? stable : unstable) += 1;
  if (stable + unstable == 0) return "no speed";
  std::string s;
  if (stable > 0) s += std::to_string(stable) + " stable";
  if (unstable > 0) s += (s.empty() ? "" : ", ") + std::to_string(unstable) + " unstable";
  return s;
}

// A sorted copy of an axis and the grid index of each sorted position.
std::vector<std::size_t> Ascending(const AtlasAxis& axis) {
  std::vector<std::size_t> order(axis.values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return axis.values[a] < axis.values[b]; });
  return order;
}

// Where v lies among the ascending grid values, as a fractional index (in log space on a log
// axis): grid cells are one unit wide there.
double FractionalIndex(const std::vector<double>& grid, double v, bool log) {
  const auto f = [&](double x) { return log ? std::log(x) : x; };
  if (v <= grid.front()) return 0.0;
  for (std::size_t i = 0; i + 1 < grid.size(); ++i)
    if (v <= grid[i + 1])
      return static_cast<double>(i) + (f(v) - f(grid[i])) / (f(grid[i + 1]) - f(grid[i]));
  return static_cast<double>(grid.size() - 1);
}

// Boundary points (all between the same two signatures) joined into polylines: from a point
// with the fewest neighbours, to the nearest unvisited point within kBoundaryLink cells
// (points on the edges of one cell are at most √2 apart), until none is; then a new line.
// Deterministic: ties go to the earlier point.
constexpr double kBoundaryLink = 1.5;
template <typename IndexX, typename IndexY>
std::vector<std::vector<Eigen::Vector2d>> ChainBoundary(const std::vector<Eigen::Vector2d>& points,
                                                        const IndexX& index_x,
                                                        const IndexY& index_y) {
  const std::size_t n = points.size();
  std::vector<Eigen::Vector2d> q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = {index_x(points[i].x()), index_y(points[i].y())};
  const auto near = [&](std::size_t a, std::size_t b) {
    return (q[a] - q[b]).norm() <= kBoundaryLink;
  };
  std::vector<int> degree(n, 0);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      if (a != b && near(a, b)) ++degree[a];
  std::vector<bool> used(n, false);
  std::vector<std::vector<Eigen::Vector2d>> lines;
  for (;;) {
    std::size_t start = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!used[i] && (start == n || degree[i] < degree[start])) start = i;
    if (start == n) break;
    std::vector<Eigen::Vector2d> line{points[start]};
    used[start] = true;
    for (std::size_t at = start;;) {
      std::size_t next = n;
      for (std::size_t j = 0; j < n; ++j)
        if (!used[j] && near(at, j) &&
            (next == n || (q[j] - q[at]).norm() < (q[next] - q[at]).norm()))
          next = j;
      if (next == n) break;
      used[next] = true;
      line.push_back(points[next]);
      at = next;
    }
    if (line.size() >= 2) lines.push_back(std::move(line));
  }
  return lines;
}

plot::AtlasMapData Map(const Table& t, const std::vector<AtlasAxis>& axes, SweepQuantity q) {
  plot::AtlasMapData d;
  d.x_label = axes[0].key;
  d.y_label = axes[1].key;
  d.x_log = axes[0].log;
  d.y_log = axes[1].log;
  const std::vector<std::size_t> ox = Ascending(axes[0]), oy = Ascending(axes[1]);
  for (std::size_t i : ox) d.x.push_back(axes[0].values[i]);
  for (std::size_t i : oy) d.y.push_back(axes[1].values[i]);
  const std::size_t ny = axes[1].values.size();
  std::map<std::int64_t, std::string> category_of;  // point -> category text
  if (q == SweepQuantity::kSpeeds) {
    for (const auto& [p, s] : SpeedsByPoint(t)) category_of[p] = SpeedsCategory(s);
  }
  std::map<std::int64_t, std::string> verdicts;
  for (const SweepRow& row : t.Rows()) {
    const std::string result = t.Text(row, "result");
    const auto point = t.Number(row, "point");
    if (!point || result != ToString(q)) continue;
    const auto p = static_cast<std::int64_t>(*point);
    if (t.Text(row, "status") != "ok") {
      category_of[p] = "not defined";
      continue;
    }
    if (q == SweepQuantity::kTopology) category_of[p] = t.Text(row, "signature");
    if (q == SweepQuantity::kClosedLoop && t.Text(row, "verdict") != "stable")
      verdicts[p] += (verdicts[p].empty() ? "" : ", ") + t.Text(row, "axis");
    if (q == SweepQuantity::kClosedLoop && !category_of.count(p)) category_of[p] = "stable";
  }
  for (const auto& [p, axes_text] : verdicts) category_of[p] = "not stable: " + axes_text;
  // Categories in order of first appearance over the points.
  std::map<std::string, int> index;
  d.category.assign(d.x.size() * d.y.size(), -1);
  for (const auto& [p, text] : category_of) {
    if (!index.count(text)) {
      index[text] = static_cast<int>(d.categories.size());
      d.categories.push_back(text);
    }
  }
  for (std::size_t sx = 0; sx < ox.size(); ++sx)
    for (std::size_t sy = 0; sy < oy.size(); ++sy) {
      const auto it = category_of.find(static_cast<std::int64_t>(ox[sx] * ny + oy[sy]));
      if (it != category_of.end()) d.category[sx * d.y.size() + sy] = index[it->second];
    }
  // Boundary points, and lines through those between the same two signatures.
  std::map<std::pair<std::string, std::string>, std::vector<Eigen::Vector2d>> by_pair;
  for (const SweepRow& row : t.Rows()) {
    if (t.Text(row, "result") != "boundary") continue;
    const auto x = t.Number(row, axes[0].key), y = t.Number(row, axes[1].key);
    if (!x || !y) continue;
    d.boundary.emplace_back(*x, *y);
    std::string a = t.Text(row, "lower_signature"), b = t.Text(row, "upper_signature");
    if (b < a) std::swap(a, b);
    by_pair[{a, b}].emplace_back(*x, *y);
  }
  const auto index_x = [&](double v) { return FractionalIndex(d.x, v, d.x_log); };
  const auto index_y = [&](double v) { return FractionalIndex(d.y, v, d.y_log); };
  for (const auto& [pair, points] : by_pair)
    for (auto& line : ChainBoundary(points, index_x, index_y)) d.boundary_lines.push_back(line);
  return d;
}

}  // namespace

std::vector<AtlasAxis> AtlasAxesOf(const SweepRequest& request) {
  if (request.list)
    Refuse("a point list has no grid to draw", "a sweep over one or two --vary keys");
  std::vector<AtlasAxis> axes;
  for (const SweepAxis& a : request.axes) {
    AtlasAxis axis{a.key, {}, a.spacing == AxisSpacing::kLog};
    for (const SweepValue& v : a.values) {
      if (!v.number)
        Refuse("--vary " + a.key + " has the value " + v.toml + ", not a number", "numeric keys");
      axis.values.push_back(*v.number);
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

std::vector<AtlasAxis> AtlasAxesOfCanonical(const std::string& canonical_request) {
  const nlohmann::json j = nlohmann::json::parse(canonical_request);
  if (j.at("points").get<std::string>() != "grid")
    Refuse("a point list has no grid to draw", "a sweep over one or two --vary keys");
  std::vector<AtlasAxis> axes;
  for (const nlohmann::json& a : j.at("axes")) {
    AtlasAxis axis{a.at("key").get<std::string>(), {}, a.at("spacing").get<std::string>() == "log"};
    for (const nlohmann::json& v : a.at("values")) {
      const std::string text = v.get<std::string>();
      char* end = nullptr;
      const double x = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0')
        Refuse(axis.key + " has the value " + text + ", not a number", "numeric keys");
      axis.values.push_back(x);
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

SweepAtlas AtlasOfTable(const std::vector<SweepColumn>& columns, const std::vector<SweepRow>& rows,
                        const std::vector<AtlasAxis>& axes, std::optional<SweepQuantity> by) {
  const Table t(columns, rows);
  SweepAtlas atlas;
  if (axes.size() == 1) {
    const std::string allowed = "speeds, drift or closed_loop against one key";
    switch (Choose(t, by,
                   {SweepQuantity::kSpeeds, SweepQuantity::kDrift, SweepQuantity::kClosedLoop},
                   allowed)) {
      case SweepQuantity::kSpeeds:
        atlas.curve = SpeedCurves(t, axes[0]);
        break;
      case SweepQuantity::kDrift:
        atlas.curve = GroupCurves(t, axes[0], "drift", "start", "mean_sigma_rate",
                                  "mean σ rate ⟨σ'⟩, rad/s", "start");
        break;
      default:
        atlas.curve = GroupCurves(t, axes[0], "closed_loop", "axis", "margin",
                                  "closed-loop margin (largest Re), 1/s", "axis");
        break;
    }
    if (atlas.curve->series.empty() && atlas.curve->marks.empty())
      Refuse("no point has a value to draw", "a sweep where the quantity is defined somewhere");
    return atlas;
  }
  if (axes.size() == 2) {
    const std::string allowed = "topology, speeds or closed_loop over two keys";
    for (const AtlasAxis& a : axes)
      if (a.values.size() < 2)
        Refuse("--vary " + a.key + " has one value", "two keys with two or more values each");
    atlas.map =
        Map(t, axes,
            Choose(t, by,
                   {SweepQuantity::kTopology, SweepQuantity::kSpeeds, SweepQuantity::kClosedLoop},
                   allowed));
    return atlas;
  }
  Refuse(std::to_string(axes.size()) + " varied keys", "one key (curves) or two (a map)");
}

}  // namespace gyrophase::sweep

// Render tests of the spin-up figure of the built-in default scene (three stationary speeds:
// unstable, stable near 1/T4 = 50 rad/s, unstable). Marker positions are checked against the
// axis map written out here (Ω enters linearly, or through log Ω), not against the builder.
#include "plot/spinup_figure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "figure_render_test_util.h"
#include "io/scene_file.h"
#include "pipeline/scene_suspension.h"

namespace gyrophase::plot {
namespace {

using testing::BlobNear;
using testing::RendererFor;

const SpinUpAnalysis& DefaultAnalysis() {
  static const SpinUpAnalysis analysis = [] {
    const Scene scene = LoadScene(std::nullopt);
    return AnalyzeSpinUp(MakeSuspension(scene), {scene.spin.rho, scene.spin.sigma});
  }();
  return analysis;
}

// Stable speeds magenta discs, unstable ones cyan discs: colours that occur nowhere else.
SpinUpFigureOptions MarkedOptions(bool log_omega) {
  SpinUpFigureOptions options;
  options.style = figure::MakeStyle(figure::StyleName::kColor);
  options.width_in = 4.0;
  options.height_in = 3.0;
  options.dpi = 100.0;
  options.log_omega = log_omega;
  options.style.plot.stable_speed = {figure::MarkerShape::kCircle, 7.0, figure::Rgb8(255, 0, 255),
                                     figure::Rgb8(255, 0, 255), 0.0};
  options.style.plot.unstable_speed = {figure::MarkerShape::kCircle, 7.0, figure::Rgb8(0, 255, 255),
                                       figure::Rgb8(0, 255, 255), 0.0};
  return options;
}

struct FoundSpeed {
  double omega = 0.0;
  bool stable = false;
  testing::Blob blob;
};

// Finds the speed markers as connected blobs of their unique colours. The legend above the plot
// shows the same markers: the speed markers are the blobs on the row most blobs share (the zero
// line holds three, the legend row two).
std::vector<FoundSpeed> FindMarkers(const figure::Image& image, const SpinUpAnalysis& analysis,
                                    const SpinUpFigureOptions& options) {
  std::vector<FoundSpeed> found;
  for (const bool stable : {true, false}) {
    const figure::Rgba c =
        stable ? options.style.plot.stable_speed.fill : options.style.plot.unstable_speed.fill;
    std::vector<char> seen(static_cast<std::size_t>(image.width * image.height), 0);
    for (int y0 = 0; y0 < image.height; ++y0) {
      for (int x0 = 0; x0 < image.width; ++x0) {
        if (seen[y0 * image.width + x0] || !testing::Near(image.Pixel(x0, y0), c, 40)) continue;
        testing::Blob blob;
        std::vector<std::pair<int, int>> stack = {{x0, y0}};
        seen[y0 * image.width + x0] = 1;
        while (!stack.empty()) {
          const auto [x, y] = stack.back();
          stack.pop_back();
          blob.x += x;
          blob.y += y;
          ++blob.count;
          for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= image.width || ny >= image.height) continue;
            if (seen[ny * image.width + nx] || !testing::Near(image.Pixel(nx, ny), c, 40)) continue;
            seen[ny * image.width + nx] = 1;
            stack.push_back({nx, ny});
          }
        }
        blob.x /= blob.count;
        blob.y /= blob.count;
        found.push_back({0.0, stable, blob});
      }
    }
  }
  std::vector<double> rows;
  for (const FoundSpeed& f : found) rows.push_back(f.blob.y);
  std::sort(rows.begin(), rows.end());
  const double zero_row = rows.empty() ? 0.0 : rows[rows.size() / 2];
  std::erase_if(found, [&](const FoundSpeed& f) { return std::abs(f.blob.y - zero_row) > 2.0; });
  std::sort(found.begin(), found.end(),
            [](const FoundSpeed& a, const FoundSpeed& b) { return a.blob.x < b.blob.x; });
  for (std::size_t i = 0; i < found.size() && i < analysis.speeds.size(); ++i)
    found[i].omega = analysis.speeds[i].omega;
  return found;
}

void ExpectMarkersOnTheAxisMap(bool log_omega) {
  const SpinUpAnalysis& analysis = DefaultAnalysis();
  ASSERT_EQ(analysis.speeds.size(), 3u);
  const SpinUpFigureOptions options = MarkedOptions(log_omega);
  const figure::Image image =
      RendererFor(render::Backend::kOsmesa).Render(SpinUpFigure(analysis, options));
  const std::vector<FoundSpeed> found = FindMarkers(image, analysis, options);
  ASSERT_EQ(found.size(), 3u);
  const auto t = [&](double omega) { return log_omega ? std::log(omega) : omega; };
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(found[i].stable, analysis.speeds[i].stable) << i;
  // X = a + b·t(Ω): the middle marker divides the outer two in the ratio of t(Ω).
  const double expected =
      (t(found[1].omega) - t(found[0].omega)) / (t(found[2].omega) - t(found[0].omega));
  const double measured = (found[1].blob.x - found[0].blob.x) / (found[2].blob.x - found[0].blob.x);
  // Centroids of symmetric discs/rings are good to ~0.1 px over ~100 px spans.
  constexpr double kRatioTolerance = 0.004;
  EXPECT_NEAR(measured, expected, kRatioTolerance);
  // All on the zero line (one row), to the centroid precision.
  constexpr double kRowTolerancePx = 0.3;
  EXPECT_NEAR(found[0].blob.y, found[1].blob.y, kRowTolerancePx);
  EXPECT_NEAR(found[2].blob.y, found[1].blob.y, kRowTolerancePx);
  // In the real style (same layout: marker colours do not move anything) a stable speed is
  // filled with ink and an unstable one hollow (white at its centre).
  SpinUpFigureOptions real = options;
  real.style = figure::MakeStyle(figure::StyleName::kColor);
  const figure::Image styled =
      RendererFor(render::Backend::kOsmesa).Render(SpinUpFigure(analysis, real));
  for (const FoundSpeed& f : found) {
    const std::uint8_t* centre =
        styled.Pixel(int(std::lround(f.blob.x)), int(std::lround(f.blob.y)));
    if (f.stable)
      EXPECT_TRUE(testing::Near(centre, real.style.plot.stable_speed.fill, 10)) << f.omega;
    else
      EXPECT_TRUE(testing::Near(centre, real.style.plot.unstable_speed.fill, 10)) << f.omega;
  }
}

TEST(SpinUpFigure, SpeedMarkersLieOnTheLinearAxisMap) { ExpectMarkersOnTheAxisMap(false); }
TEST(SpinUpFigure, SpeedMarkersLieOnTheLogAxisMap) { ExpectMarkersOnTheAxisMap(true); }

TEST(SpinUpFigure, SpeedsAreLabelledWithTheirValuesAndTheAxesSayWhatIsPlotted) {
  const SpinUpAnalysis& analysis = DefaultAnalysis();
  const figure::Figure figure = SpinUpFigure(analysis, {});
  std::vector<std::string> texts;
  for (const figure::Item& item : figure.items)
    if (const auto* text = std::get_if<figure::Text>(&item)) texts.push_back(text->utf8);
  for (const StationarySpeed& s : analysis.speeds) {
    // A label whose number is the speed to the 4 significant digits shown.
    const bool labelled = std::any_of(texts.begin(), texts.end(), [&](const std::string& t) {
      char* end = nullptr;
      const double value = std::strtod(t.c_str(), &end);
      return end != t.c_str() && *end == '\0' && std::abs(value - s.omega) < 5e-4 * s.omega;
    });
    EXPECT_TRUE(labelled) << s.omega;
  }
  EXPECT_NE(std::find(texts.begin(), texts.end(), "Im N₁(jΩ), N/m"), texts.end());
  EXPECT_NE(std::find(texts.begin(), texts.end(), "Ω (rad/s)"), texts.end());
  EXPECT_NE(std::find(texts.begin(), texts.end(), "spin-up"), texts.end());
  EXPECT_NE(std::find(texts.begin(), texts.end(), "braking"), texts.end());
}

// When the suspension does not hold the rotor (issue 14 §1) the zeros of Im N1 are drawn as
// invalid: no stable or unstable speed markers, one "invalid speeds" set with every zero on the
// page, the legend saying so, and a note.
TEST(SpinUpFigure, AnInvalidRegimeDrawsNoStabilityVerdict) {
  const SpinUpAnalysis& analysis = DefaultAnalysis();
  SpinUpFigureOptions options;
  options.invalid_regime = true;
  const figure::Figure figure = SpinUpFigure(analysis, options);
  std::size_t invalid = 0;
  bool legend = false;
  for (const figure::Item& item : figure.items) {
    if (const auto* set = std::get_if<figure::MarkerSet>(&item)) {
      EXPECT_NE(set->id, "stable speeds");
      EXPECT_NE(set->id, "unstable speeds");
      if (set->id == "invalid speeds") invalid += set->positions.size();
    }
    if (const auto* text = std::get_if<figure::Text>(&item)) {
      legend = legend || text->utf8 == "Im N₁ = 0: invalid (suspension unstable)";
      EXPECT_EQ(text->utf8.find("stable speed"), std::string::npos) << text->utf8;
    }
  }
  EXPECT_EQ(invalid, analysis.speeds.size());  // the default range shows every speed
  EXPECT_TRUE(legend);
  EXPECT_FALSE(figure.notes.empty());
}

TEST(SpinUpFigure, BadRangesAreClearErrors) {
  SpinUpFigureOptions options;
  options.omega_min = 50.0;
  options.omega_max = 10.0;
  EXPECT_THROW(SpinUpFigure(DefaultAnalysis(), options), InputError);
  options = {};
  options.log_omega = true;
  options.omega_min = 0.0;
  EXPECT_THROW(SpinUpFigure(DefaultAnalysis(), options), InputError);
}

}  // namespace
}  // namespace gyrophase::plot

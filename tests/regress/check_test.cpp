// The check driver with a synthetic renderer: update, match, every kind of change failing
// and located in the report, unknown environments, update of one environment only.

#include "regress/check.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io/png.h"
#include "model/error.h"
#include "png_variants.h"
#include "regress/pixel_hash.h"
#include "synthetic_renderer.h"
#include "test_environment.h"

namespace gyrophase::regress {
namespace {

using namespace testing;

const char* kCases = R"(version = 1
golden_dir = "golden"

[[case]]
name = "one-pixel"
kind = "portrait"

[[case]]
name = "recoloured"
kind = "portrait"
options = { style = "paper" }

[[case]]
name = "moved"
kind = "animate"
options = { still = 3 }

[[case]]
name = "label"
kind = "spinup"
scene = "scenes/x.toml"
)";

class CheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = FreshDirectory(::testing::UnitTest::GetInstance()->current_test_info()->name());
    manifest_ = dir_ / "set.toml";
    std::ofstream(manifest_) << kCases;
  }
  SyntheticRenderer Renderer(const std::string& vector_width = "128") {
    return SyntheticRenderer(TestEnvironment(dir_ / "fonts", vector_width));
  }
  CheckResult Update(SyntheticRenderer& r, bool keep = false) {
    return RunCheck(manifest_, r, {.update = true, .keep_accepted = keep});
  }
  const CaseOutcome& Outcome(const CheckResult& result, const std::string& name) {
    for (const CaseOutcome& c : result.cases)
      if (c.name == name) return c;
    throw std::runtime_error("no outcome for " + name);
  }

  std::filesystem::path dir_, manifest_;
};

TEST_F(CheckTest, UpdateRecordsTheEnvironmentThenEverythingMatches) {
  SyntheticRenderer r = Renderer();
  const CheckResult updated = Update(r);
  EXPECT_TRUE(updated.Passed());
  EXPECT_FALSE(updated.environment_recorded);
  const Manifest m = ReadManifest(manifest_);
  ASSERT_EQ(m.environments.size(), 1u);
  EXPECT_EQ(m.environments[0], updated.environment);
  for (const Case& c : m.cases) {
    const Baseline* b = c.FindBaseline(updated.environment.key);
    ASSERT_NE(b, nullptr) << c.name;
    EXPECT_EQ(b->pixel_hashes, std::vector{PixelHash(TestFigure())});
    EXPECT_EQ(*b->golden, "golden/" + updated.environment.key + "/" + c.name + ".png");
    EXPECT_EQ(io::ReadPng(m.Resolve(*b->golden).string()).image, TestFigure());
  }
  const CheckResult checked = RunCheck(manifest_, r, {.report_dir = dir_ / "report"});
  EXPECT_TRUE(checked.Passed());
  EXPECT_EQ(checked.ExitStatus(), 0);
  EXPECT_TRUE(checked.environment_recorded);
  for (const CaseOutcome& c : checked.cases) EXPECT_EQ(c.status, CaseStatus::kMatch) << c.name;
  // A passing check still writes the page (for CI artifacts), and no case folders.
  EXPECT_NE(Slurp(dir_ / "report/index.html").find("all 4 cases pass"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "report/moved"));
  // A second update with unchanged renders leaves the manifest byte for byte.
  const std::string before = Slurp(manifest_);
  Update(r);
  EXPECT_EQ(Slurp(manifest_), before);
}

TEST_F(CheckTest, EveryKindOfChangeFailsAndIsLocatedInTheReport) {
  SyntheticRenderer r = Renderer();
  Update(r);
  figure::Image poked = TestFigure();
  poked.rgba[4 * (200 * poked.width + 250) + 2] = 0;
  r.images["one-pixel"] = poked;
  r.variants["recoloured"] = {.orbit_colour = {30, 160, 60}};
  r.variants["moved"] = {.orbit_dx = 1.0};
  r.variants["label"] = {.label = "U = 0.60"};
  const CheckResult result = RunCheck(manifest_, r, {.report_dir = dir_ / "report"});
  EXPECT_FALSE(result.Passed());
  EXPECT_EQ(result.ExitStatus(), 1);
  const std::string page = Slurp(dir_ / "report/index.html");
  EXPECT_NE(page.find("4 of 4 cases fail"), std::string::npos);
  for (const CaseOutcome& c : result.cases) {
    SCOPED_TRACE(c.name);
    EXPECT_EQ(c.status, CaseStatus::kMismatch);
    ASSERT_TRUE(c.comparison);
    EXPECT_FALSE(c.comparison->changed_box.Empty());
    for (const char* file : {"new.png", "golden.png", "diff.png", "metrics.txt"})
      EXPECT_TRUE(std::filesystem::exists(dir_ / "report" / c.name / file)) << file;
    EXPECT_EQ(io::ReadPng((dir_ / "report" / c.name / "golden.png").string()).image, TestFigure());
    EXPECT_NE(page.find("id=\"case-" + c.name + "\""), std::string::npos);
    EXPECT_NE(Slurp(dir_ / "report" / c.name / "metrics.txt").find("changed region: x "),
              std::string::npos);
  }
  EXPECT_EQ(Outcome(result, "one-pixel").comparison->changed_box, (PixelBox{250, 200, 251, 201}));
  // Bounding boxes within the changed element (+ the anti-aliasing fringe of 2 px).
  const PixelBox orbit = Outcome(result, "moved").comparison->changed_box;
  EXPECT_GE(orbit.x0, kOrbitX - kOrbitR - kOrbitWidth - 2);
  EXPECT_LE(orbit.x1, kOrbitX + 1 + kOrbitR + kOrbitWidth + 2);
  const PixelBox label = Outcome(result, "label").comparison->changed_box;
  EXPECT_LE(label.y1, kLabelY + kLabelSize / 3);
  EXPECT_GE(label.y0, kLabelY - kLabelSize);
  // Small changes get zoomed crops.
  EXPECT_TRUE(std::filesystem::exists(dir_ / "report/one-pixel/zoom-diff.png"));
  // Images are embedded, never linked.
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);
  EXPECT_EQ(page.find("src=\"one-pixel/"), std::string::npos);
  EXPECT_NE(page.find("src=\"data:image/png;base64,"), std::string::npos);
  // The summary names each failing case and where it changed.
  const std::string summary = Summary(result);
  EXPECT_NE(summary.find("FAIL  one-pixel: pixel hash"), std::string::npos);
  EXPECT_NE(summary.find("in x 250..250, y 200..200"), std::string::npos);
  EXPECT_NE(summary.find("--update"), std::string::npos);
}

TEST_F(CheckTest, ReencodedGoldenPixelsPass) {
  SyntheticRenderer r = Renderer();
  Update(r);
  // The renderer now returns the figure after a trip through another encoder.
  PngEncoding other{.zlib_level = 9,
                    .filters = 0x08 /* PNG_FILTER_SUB */,
                    .rgb = true,
                    .text = {{"Comment", "re-encoded"}}};
  r.images["moved"] = io::DecodePng(EncodeWithLibpng(TestFigure(), other), "x.png").image;
  EXPECT_TRUE(RunCheck(manifest_, r, {}).Passed());
}

TEST_F(CheckTest, AnUnknownEnvironmentIsReportedNotPassed) {
  SyntheticRenderer recorded = Renderer("128");
  Update(recorded);
  SyntheticRenderer other = Renderer("256");
  const CheckResult result = RunCheck(manifest_, other, {.report_dir = dir_ / "report"});
  EXPECT_FALSE(result.Passed());
  EXPECT_FALSE(result.environment_recorded);
  ASSERT_TRUE(result.nearest_environment);
  EXPECT_EQ(result.differing_components, (std::vector<std::string>{"gl_renderer", "vector_width"}));
  for (const CaseOutcome& c : result.cases) {
    EXPECT_EQ(c.status, CaseStatus::kNoBaseline);
    // Compared with the nearest environment's golden image, and the same pixels are noticed.
    ASSERT_TRUE(c.comparison);
    EXPECT_TRUE(c.comparison->pixels_equal);
    EXPECT_NE(c.notes.at(0).find("these pixels are accepted for environment"), std::string::npos);
  }
  const std::string summary = Summary(result);
  EXPECT_NE(summary.find(result.environment.key + " (NO BASELINE"), std::string::npos);
  EXPECT_NE(summary.find("differing in: gl_renderer vector_width"), std::string::npos);
  EXPECT_NE(Slurp(dir_ / "report/index.html").find("no baseline in the manifest"),
            std::string::npos);

  const CheckResult allowed = RunCheck(manifest_, other, {.allow_new_environment = true});
  EXPECT_TRUE(allowed.Passed());
  EXPECT_NE(Summary(allowed).find("NEW   moved: no baseline for this environment (allowed)"),
            std::string::npos);
}

TEST_F(CheckTest, UpdateRewritesOnlyTheCurrentEnvironment) {
  SyntheticRenderer first = Renderer("128");
  const std::string first_key = Update(first).environment.key;
  SyntheticRenderer second = Renderer("256");
  second.variants["moved"] = {.orbit_dx = 1.0};
  const std::string second_key = Update(second).environment.key;
  const Manifest m = ReadManifest(manifest_);
  EXPECT_EQ(m.environments.size(), 2u);
  const Case& moved = m.cases[2];
  ASSERT_EQ(moved.name, "moved");
  EXPECT_EQ(moved.FindBaseline(first_key)->pixel_hashes, std::vector{PixelHash(TestFigure())});
  EXPECT_EQ(moved.FindBaseline(second_key)->pixel_hashes,
            std::vector{PixelHash(TestFigure({.orbit_dx = 1.0}))});
  EXPECT_TRUE(RunCheck(manifest_, first, {}).Passed());
  EXPECT_TRUE(RunCheck(manifest_, second, {}).Passed());
}

TEST_F(CheckTest, SeveralAcceptedHashes) {
  SyntheticRenderer r = Renderer();
  Update(r);
  r.variants["moved"] = {.orbit_dx = 1.0};
  const CheckResult kept = Update(r, /*keep=*/true);
  EXPECT_TRUE(Outcome(kept, "moved").updated);
  EXPECT_FALSE(Outcome(kept, "label").updated);
  EXPECT_EQ(ReadManifest(manifest_).cases[2].baselines[0].pixel_hashes.size(), 2u);
  EXPECT_TRUE(RunCheck(manifest_, r, {}).Passed());
  r.variants.clear();
  EXPECT_TRUE(RunCheck(manifest_, r, {}).Passed());  // the first image is still accepted
  Update(r);                                         // without keep: only the current one
  EXPECT_EQ(ReadManifest(manifest_).cases[2].baselines[0].pixel_hashes.size(), 1u);
}

TEST_F(CheckTest, CaseSelection) {
  SyntheticRenderer r = Renderer();
  Update(r);
  r.variants["label"] = {.label = "U = 0.60"};
  r.renders = 0;
  const CheckResult only = RunCheck(manifest_, r, {.case_names = {"moved"}});
  EXPECT_EQ(r.renders, 1);
  EXPECT_TRUE(only.Passed());
  try {
    RunCheck(manifest_, r, {.case_names = {"mvoed"}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--case mvoed: no case of that name; allowed: "
                                         "one-pixel, recoloured, moved, label"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(CheckTest, AFailedRenderDuringUpdateWritesNothing) {
  SyntheticRenderer r = Renderer();
  r.fail_on = "label";  // the last case
  const std::string before = Slurp(manifest_);
  EXPECT_THROW(Update(r), std::runtime_error);
  EXPECT_EQ(Slurp(manifest_), before);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "golden"));
}

TEST_F(CheckTest, WithoutGoldenImagesHashesAndPerceptualDistanceAreReported) {
  std::string text = kCases;
  text.replace(text.find("golden_dir = \"golden\"\n"), 22, "");
  std::ofstream(manifest_) << text;
  SyntheticRenderer r = Renderer();
  Update(r);
  r.variants["moved"] = {.orbit_dx = 1.0};
  const CheckResult result = RunCheck(manifest_, r, {.report_dir = dir_ / "report"});
  const CaseOutcome& moved = Outcome(result, "moved");
  EXPECT_EQ(moved.status, CaseStatus::kMismatch);
  EXPECT_FALSE(moved.comparison);
  EXPECT_GE(moved.stored_perceptual_distance, 0);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "report/moved/new.png"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "report/moved/golden.png"));
}

}  // namespace
}  // namespace gyrophase::regress

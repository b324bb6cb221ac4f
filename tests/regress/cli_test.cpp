// `gyrophase hash` and `gyrophase check` end to end: output, exit statuses, messages.

#include "../cli/cli_test.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>

#include "../io/crafted_png.h"
#include "io/png.h"
#include "png_variants.h"
#include "regress/pixel_hash.h"
#include "synthetic_images.h"
#include "test_environment.h"

namespace gyrophase::regress {
namespace {

using gyrophase::testing::RunGyrophase;
using namespace testing;

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = FreshDirectory(std::string("cli-") +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  std::string Write(const std::string& name, const std::vector<std::uint8_t>& bytes) {
    std::ofstream(dir_ / name, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    return (dir_ / name).string();
  }
  std::filesystem::path dir_;
};

TEST_F(CliTest, HashPrintsThePixelAndPerceptualHashes) {
  const std::string a = Write("a.png", io::EncodePng(TestFigure(), {}));
  const auto r = RunGyrophase("hash '" + a + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("pixel hash:      " + PixelHash(TestFigure())), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("perceptual hash: "), std::string::npos);
  EXPECT_NE(r.output.find("320 x 240 px"), std::string::npos);
}

TEST_F(CliTest, CompareOfAReencodedImagePasses) {
  const std::string a = Write("a.png", io::EncodePng(TestFigure(), {}));
  const std::string b = Write(
      "b.png", EncodeWithLibpng(TestFigure(), {.zlib_level = 0, .text = {{"Comment", "other"}}}));
  const auto r = RunGyrophase("hash --compare '" + a + "' '" + b + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("pixel hash: equal"), std::string::npos) << r.output;
}

TEST_F(CliTest, CompareOfAChangedImageFailsAndLocatesTheChange) {
  figure::Image poked = TestFigure();
  poked.rgba[4 * (200 * poked.width + 250) + 2] = 0;
  const std::string a = Write("a.png", io::EncodePng(poked, {}));
  const std::string b = Write("b.png", io::EncodePng(TestFigure(), {}));
  const std::string diff = (dir_ / "diff.png").string();
  const auto r = RunGyrophase("hash --compare '" + a + "' '" + b + "' --diff '" + diff + "'");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("changed region: x 250..250, y 200..200"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(diff));
}

TEST_F(CliTest, BadInputExitsWithStatusTwo) {
  const std::string text = (dir_ / "not.png").string();
  std::ofstream(text) << "not a PNG";
  EXPECT_EQ(RunGyrophase("hash '" + text + "'").status, 2);
  EXPECT_EQ(RunGyrophase("hash '" + (dir_ / "missing.png").string() + "'").status, 2);
  const std::string a = Write("a.png", io::EncodePng(TestFigure(), {}));
  const auto three = RunGyrophase("hash --compare '" + a + "' '" + a + "' '" + a + "'");
  EXPECT_EQ(three.status, 2);
  EXPECT_NE(three.output.find("exactly two"), std::string::npos) << three.output;
  const auto missing = RunGyrophase("check '" + (dir_ / "none.toml").string() + "'");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.output.find("cannot read the manifest"), std::string::npos);
  std::ofstream(dir_ / "bad.toml") << "version = 1\n[[case]]\nname = \"a\"\nkind = \"movie\"\n";
  const auto bad = RunGyrophase("check '" + (dir_ / "bad.toml").string() + "'");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("unknown case kind"), std::string::npos) << bad.output;
}

// With the real renderer (the demo case kind): no baseline, then recorded, then a mismatch.
TEST_F(CliTest, CheckExitStatusesWithTheRealRenderer) {
  const std::string manifest = (dir_ / "set.toml").string();
  std::ofstream(manifest) << "version = 1\ngolden_dir = \"images\"\n[[case]]\nname = \"demo\"\n"
                             "kind = \"demo\"\noptions = { dpi = 40 }\n";
  const auto fresh = RunGyrophase("check '" + manifest + "'");
  EXPECT_EQ(fresh.status, 1) << fresh.output;
  EXPECT_NE(fresh.output.find("(NO BASELINE in the manifest)"), std::string::npos) << fresh.output;
  EXPECT_EQ(RunGyrophase("check '" + manifest + "' --allow-new-env").status, 0);
  const auto update = RunGyrophase("check '" + manifest + "' --update");
  EXPECT_EQ(update.status, 0) << update.output;
  EXPECT_EQ(RunGyrophase("check '" + manifest + "'").status, 0);
  // Another accepted hash only: the same render is now a mismatch, with a report.
  std::string edited = Slurp(manifest);
  const std::size_t at = edited.find("pixel_hashes = [\n  \"") + 20;
  edited.replace(at, 64, std::string(64, '0'));
  std::ofstream(manifest) << edited;
  const std::string report = (dir_ / "report").string();
  const auto mismatch = RunGyrophase("check '" + manifest + "' --report '" + report + "'");
  EXPECT_EQ(mismatch.status, 1) << mismatch.output;
  EXPECT_NE(mismatch.output.find("FAIL  demo: pixel hash"), std::string::npos) << mismatch.output;
  EXPECT_EQ(mismatch.output.find("internal error"), std::string::npos) << mismatch.output;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "report/index.html"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "report/demo/diff.png"));
  const auto unknown = RunGyrophase("check '" + manifest + "' --case nope");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.output.find("--case nope: no case of that name; allowed: demo"),
            std::string::npos);
}

// The figure kinds with the real renderer: a recorded case fails once one of its options
// changes.
TEST_F(CliTest, CheckFailsWhenAFigureOptionChanges) {
  const std::string manifest = (dir_ / "figures.toml").string();
  std::ofstream(manifest) << "version = 1\n[[case]]\nname = \"p\"\nkind = \"portrait\"\n"
                             "options = { dpi = 40, orbits = 2, style = \"paper\" }\n"
                             "[[case]]\nname = \"f\"\nkind = \"animate\"\n"
                             "options = { fps = 5, duration = 1, still = 2, width = 160, "
                             "height = 90, dpi = 25 }\n";
  const auto update = RunGyrophase("check '" + manifest + "' --update");
  ASSERT_EQ(update.status, 0) << update.output;
  EXPECT_EQ(RunGyrophase("check '" + manifest + "'").status, 0);
  // Rewriting the manifest keeps its baselines; change the options in the rewritten text.
  std::string edited = Slurp(manifest);
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"\"paper\"", "\"color\""},
                                 {"still = 2", "still = 3"}}) {
    const std::size_t at = edited.find(from);
    ASSERT_NE(at, std::string::npos) << edited;
    edited.replace(at, from.size(), to);
  }
  std::ofstream(manifest) << edited;
  const auto changed = RunGyrophase("check '" + manifest + "'");
  EXPECT_EQ(changed.status, 1) << changed.output;
  EXPECT_NE(changed.output.find("FAIL  p: pixel hash"), std::string::npos) << changed.output;
  EXPECT_NE(changed.output.find("FAIL  f: pixel hash"), std::string::npos) << changed.output;
  EXPECT_EQ(changed.output.find("internal error"), std::string::npos) << changed.output;
}

// Hostile input (issue 11 §2): a 65-byte PNG declaring 20000 × 20000 px (1.6 GB of RGBA8) is
// refused from its header with exit status 2, in a child that stays small: at most 256 MB above
// what the binary takes to start (`--version`; about 40 MB in release, 290 MB under ASan, whose
// shadow of the instrumented globals is touched at start-up).
TEST_F(CliTest, HashRefusesAHugeDeclaredSizeBeforeDecoding) {
  ASSERT_EQ(RunGyrophase("--version").status, 0);
  rusage baseline{};
  getrusage(RUSAGE_CHILDREN, &baseline);  // the largest child so far: the start-up alone
  const std::string huge = Write("huge.png", gyrophase::testing::PngDeclaring(20000, 20000));
  const auto r = RunGyrophase("hash '" + huge + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("'" + huge + "' declares 20000 x 20000 px"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("at most 268435456 pixels"), std::string::npos) << r.output;
  rusage children{};
  getrusage(RUSAGE_CHILDREN, &children);
  // KiB; far below the 1.6 GB it declares.
  EXPECT_LT(children.ru_maxrss, baseline.ru_maxrss + 256 * 1024) << "KiB";
  const auto lowered = RunGyrophase("hash --max-pixels 1000 '" +
                                    Write("a.png", io::EncodePng(TestFigure(), {})) + "'");
  EXPECT_EQ(lowered.status, 2) << lowered.output;
  EXPECT_NE(lowered.output.find("320 x 240 px = 76800 pixels; allowed: at most 1000 pixels"),
            std::string::npos)
      << lowered.output;
}

// Crossed extents: reported as different sizes at once, with no per-pixel counts over the
// 10^10-pixel union and no diff image.
TEST_F(CliTest, CompareOfCrossedSizesReportsDifferentSizes) {
  const std::string wide = Write("wide.png", io::EncodePng(Canvas(100000, 1), {}));
  const std::string tall = Write("tall.png", io::EncodePng(Canvas(1, 100000), {}));
  const auto r = RunGyrophase("hash --compare '" + wide + "' '" + tall + "' --diff '" +
                              (dir_ / "diff.png").string() + "'");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("new 100000 x 1, golden 1 x 100000 (different sizes)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("pixels: not compared"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("changed pixels:"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "diff.png"));
}

// --junit and --summary: the result as JUnit XML (well-formed, checked by xmllint; a testcase
// per case) and as JSON, from a real check of the renderer golden set; a case that fails (its
// accepted hash replaced in a copy of the manifest) is a <failure> with its metrics.
TEST(CheckReports, JUnitAndSummaryOfARealCheck) {
  const std::filesystem::path dir = FreshDirectory("check-reports");
  const std::string manifest = GYROPHASE_SOURCE_DIR "/tests/regress/golden/renderer.toml";
  const std::string junit = (dir / "check.xml").string(), summary = (dir / "check.json").string();
  auto r = RunGyrophase("check '" + manifest + "' --allow-new-env --junit '" + junit +
                        "' --summary '" + summary + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  if (std::system("command -v xmllint >/dev/null") == 0) {
    EXPECT_EQ(std::system(("xmllint --noout '" + junit + "'").c_str()), 0);
  }
  const std::string xml = Slurp(junit);
  EXPECT_NE(xml.find("<testsuites name=\"gyrophase check\" tests=\"1\" failures=\"0\""),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<testcase classname=\"gyrophase.check.renderer\" name=\"demo\"/>"),
            std::string::npos)
      << xml;
  const nlohmann::json s = nlohmann::json::parse(Slurp(summary));
  EXPECT_EQ(s["passed"], true);
  ASSERT_EQ(s["cases"].size(), 1u);
  EXPECT_EQ(s["cases"][0]["name"], "demo");
  EXPECT_EQ(s["cases"][0]["pixel_hash"].get<std::string>().size(), 64u);

  // A copy whose accepted hash is wrong: the case fails, and both files say so.
  const std::string text = Slurp(manifest);
  std::string bad = text;
  const std::string marker = "pixel_hashes = [\n  \"";
  for (std::size_t at = 0; (at = bad.find(marker, at)) != std::string::npos; ++at)
    bad.replace(at + marker.size(), 64, std::string(64, '0'));
  ASSERT_NE(bad, text);
  std::ofstream((dir / "renderer.toml")) << bad;
  std::filesystem::copy(std::filesystem::path(manifest).parent_path() / "images", dir / "images",
                        std::filesystem::copy_options::recursive);
  r = RunGyrophase("check '" + (dir / "renderer.toml").string() + "' --junit '" + junit +
                   "' --summary '" + summary + "'");
  EXPECT_EQ(r.status, 1) << r.output;
  const std::string failed = Slurp(junit);
  EXPECT_NE(failed.find("failures=\"1\""), std::string::npos) << failed;
  EXPECT_NE(failed.find("<failure type=\"mismatch\""), std::string::npos) << failed;
  EXPECT_EQ(nlohmann::json::parse(Slurp(summary))["passed"], false);
}

// The tolerance rule: an environment without a baseline passes a case whose image is within
// the manifest's bounds of the nearest environment's golden image, and says so; outside them
// (here: a golden image of another size) it fails as before.
TEST(CheckTolerance, ANewEnvironmentPassesWithinTheToleranceOfTheNearestGolden) {
  const std::filesystem::path dir = FreshDirectory("check-tolerance");
  const std::filesystem::path source = GYROPHASE_SOURCE_DIR "/tests/regress/golden";
  std::string text = Slurp(source / "renderer.toml");
  // The recorded environment becomes another one ("-elsewhere" in its key and its renderer):
  // this machine then has no baseline, and that environment is the nearest.
  const std::string key_marker = "[environments.\"";
  const std::size_t key_start = text.find(key_marker) + key_marker.size();
  const std::string key = text.substr(key_start, text.find('"', key_start) - key_start);
  for (std::size_t at = 0; (at = text.find(key, at)) != std::string::npos; at += key.size() + 10)
    text.replace(at, key.size(), key + "-elsewhere");
  text.replace(text.find("version = 1\n"), 12,
               "version = 1\ntolerance = { max_fraction_over_threshold = 0.0, "
               "max_perceptual_distance = 0 }\n");
  std::filesystem::create_directories(dir / "images");
  std::filesystem::copy(source / "images" / key, dir / "images" / (key + "-elsewhere"),
                        std::filesystem::copy_options::recursive);
  std::ofstream(dir / "set.toml") << text;
  const std::string summary = (dir / "s.json").string();
  auto r = RunGyrophase("check '" + (dir / "set.toml").string() + "' --summary '" + summary + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("TOL   demo"), std::string::npos) << r.output;
  const nlohmann::json j = nlohmann::json::parse(Slurp(summary));
  EXPECT_EQ(j["cases"][0]["status"], "within tolerance");
  EXPECT_EQ(j["cases"][0]["rule"], "tolerance");

  // A golden image of another size is outside any tolerance: the case fails again.
  const std::filesystem::path golden = dir / "images" / (key + "-elsewhere") / "demo.png";
  io::WritePng(golden.string(), Canvas(10, 10), {});
  r = RunGyrophase("check '" + (dir / "set.toml").string() + "'");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("NEW   demo"), std::string::npos) << r.output;
}

TEST(HashJson, HashesAndTheComparisonAsJson) {
  const std::filesystem::path dir = FreshDirectory("hash-json");
  const std::string a = (dir / "a.png").string(), b = (dir / "b.png").string();
  io::WritePng(a, Canvas(8, 6), {});
  figure::Image changed = Canvas(8, 6);
  changed.rgba[0] = static_cast<std::uint8_t>(changed.rgba[0] ^ 0xFF);
  io::WritePng(b, changed, {});
  const auto r = RunGyrophase("hash '" + a + "' '" + b + "' --compare --json -");
  EXPECT_EQ(r.status, 1) << r.output;  // different pixels, as without --json
  const nlohmann::json j = nlohmann::json::parse(r.output);
  ASSERT_EQ(j["images"].size(), 2u);
  EXPECT_EQ(j["images"][0]["pixel_hash"], PixelHash(Canvas(8, 6)));
  EXPECT_EQ(j["images"][1]["width"], 8);
  EXPECT_EQ(j["comparison"]["changed_pixels"], 1);
  EXPECT_EQ(j["comparison"]["pixels_equal"], false);
  EXPECT_TRUE(j["provenance"].contains("command_line"));
}

}  // namespace
}  // namespace gyrophase::regress

// The HTML report in a real browser: a failing check's index.html is well-formed (xmllint),
// and headless Chromium loads it, decodes every embedded image and paints the diff highlight.
// Needs the Debian packages chromium and libxml2-utils; run alone with `ctest -L chromium`.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "io/png.h"
#include "regress/check.h"
#include "synthetic_renderer.h"
#include "test_environment.h"

namespace gyrophase::regress {
namespace {

using namespace testing;

struct ShellRun {
  int status = -1;
  std::string output;  // stdout only (Chromium's stderr is noise about D-Bus)
};

ShellRun Shell(const std::string& command) {
  ShellRun r;
  FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 1 << 16> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

// Chromium's flags for a deterministic headless page: no sandbox or GPU (containers), sRGB,
// one device pixel per CSS pixel, a private profile, and time for the load handler to run.
std::string Chromium(const std::filesystem::path& profile) {
  return "timeout 120 chromium --headless --no-sandbox --disable-gpu --force-color-profile=srgb "
         "--force-device-scale-factor=1 --hide-scrollbars --virtual-time-budget=10000 "
         "--user-data-dir='" +
         profile.string() + "'";
}

// Screenshot colours may differ from the image's by colour management and blending at edges.
constexpr int kColourTolerance = 12;  // levels of 255

class ChromiumReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = FreshDirectory("chromium");
    std::ofstream(dir_ / "set.toml") << "version = 1\ngolden_dir = \"golden\"\n"
                                        "[[case]]\nname = \"pixel\"\nkind = \"portrait\"\n"
                                        "[[case]]\nname = \"orbit\"\nkind = \"portrait\"\n"
                                        "[[case]]\nname = \"same\"\nkind = \"spinup\"\n";
    SyntheticRenderer r(TestEnvironment(dir_ / "fonts"));
    RunCheck(dir_ / "set.toml", r, {.update = true});
    figure::Image poked = TestFigure();
    poked.rgba[4 * (200 * poked.width + 250) + 2] = 0;
    r.images["pixel"] = poked;
    r.variants["orbit"] = {.orbit_dx = 1.0};
    result_ = RunCheck(dir_ / "set.toml", r, {.report_dir = dir_ / "report"});
    std::ifstream in(dir_ / "report/index.html");
    std::ostringstream s;
    s << in.rdbuf();
    page_ = s.str();
  }
  static std::filesystem::path Index() { return dir_ / "report/index.html"; }

  static inline std::filesystem::path dir_;
  static inline CheckResult result_;
  static inline std::string page_;
};

TEST_F(ChromiumReport, TheCheckFailsForTwoCases) {
  EXPECT_FALSE(result_.Passed());
  ASSERT_TRUE(result_.report_index);
  EXPECT_EQ(*result_.report_index, Index());
}

TEST_F(ChromiumReport, IsWellFormed) {
  const ShellRun r = Shell("xmllint --noout '" + Index().string() + "' && echo ok");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output, "ok\n") << "xmllint (libxml2-utils) rejected " << Index();
}

TEST_F(ChromiumReport, LoadsAndDecodesEveryImage) {
  const ShellRun r =
      Shell(Chromium(dir_ / "profile-dom") + " --dump-dom 'file://" + Index().string() + "'");
  ASSERT_EQ(r.status, 0) << "chromium (Debian package chromium) did not run";
  std::size_t images = 0;
  for (std::size_t at = page_.find("<img"); at != std::string::npos;
       at = page_.find("<img", at + 1))
    ++images;
  ASSERT_GT(images, 0u);
  EXPECT_NE(r.output.find("data-images-decoded=\"" + std::to_string(images) + "\""),
            std::string::npos)
      << "expected all " << images << " images decoded";
  EXPECT_NE(r.output.find("data-images-broken=\"0\""), std::string::npos);
  EXPECT_NE(r.output.find("id=\"case-pixel\""), std::string::npos);
  EXPECT_NE(r.output.find("id=\"case-orbit\""), std::string::npos);
  EXPECT_EQ(r.output.find("id=\"case-same\""), std::string::npos);  // it matches
}

TEST_F(ChromiumReport, PaintsTheDiffHighlight) {
  const std::filesystem::path shot = dir_ / "shot.png";
  const ShellRun r =
      Shell(Chromium(dir_ / "profile-shot") + " --window-size=1280,6000 --screenshot='" +
            shot.string() + "' 'file://" + Index().string() + "'");
  ASSERT_EQ(r.status, 0);
  const figure::Image image = io::ReadPng(shot.string()).image;
  // The over-threshold colour of the diff images (image_comparison.cpp: 230, 0, 200).
  std::size_t highlighted = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.Pixel(x, y);
      highlighted += std::abs(p[0] - 230) <= kColourTolerance && p[1] <= kColourTolerance &&
                     std::abs(p[2] - 200) <= kColourTolerance;
    }
  // At least the zoomed diff of the one-pixel change: one pixel magnified 16 × 16.
  EXPECT_GE(highlighted, 16u * 16u);
}

}  // namespace
}  // namespace gyrophase::regress

// The one parser of figure options (pipeline/figure_request.h): a command line and a manifest
// case give the same request, the defaults are the README's, conflicting options are errors,
// and messages name where the option was written, the option, its value and what is allowed.

#include "pipeline/figure_request.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "model/error.h"

namespace gyrophase {
namespace {

const RequestSource kCommandLine{"", true};
const RequestSource kManifest{"set.toml:9:1: case 'p'", false};

std::string ErrorOf(FigureCommand command, const std::vector<RequestOption>& options,
                    const RequestSource& source = kCommandLine) {
  try {
    ParseFigureRequest(command, options, source);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// The defaults the README's figure-options table states.
TEST(FigureRequest, DefaultsAreTheDocumentedOnes) {
  const FigureRequest portrait = ParseFigureRequest(FigureCommand::kPortrait, {}, kCommandLine);
  EXPECT_EQ(portrait.width_in, 3.5);
  EXPECT_EQ(portrait.height_in, 3.5);
  EXPECT_EQ(portrait.dpi, 300.0);
  EXPECT_EQ(portrait.style, figure::StyleName::kPaper);
  EXPECT_EQ(portrait.azimuth_deg, 50.0);
  EXPECT_EQ(portrait.elevation_deg, 20.0);
  EXPECT_EQ(portrait.orbits, 4);
  EXPECT_EQ(portrait.backend, render::Backend::kAuto);
  const FigureRequest spinup = ParseFigureRequest(FigureCommand::kSpinUp, {}, kCommandLine);
  EXPECT_EQ(spinup.height_in, 2.6);
  const FigureRequest animate = ParseFigureRequest(FigureCommand::kAnimate, {}, kCommandLine);
  const render::PixelSize px = RequestPixels(animate);
  EXPECT_EQ(px.width, 1280);
  EXPECT_EQ(px.height, 720);
  EXPECT_EQ(animate.dpi, 200.0);
  EXPECT_EQ(animate.style, figure::StyleName::kColor);
  EXPECT_EQ(animate.azimuth_deg, 35.0);
  EXPECT_EQ(animate.elevation_deg, 22.0);
}

TEST(FigureRequest, ACommandLineAndAManifestCaseGiveTheSameRequest) {
  const std::vector<RequestOption> options = {
      {"dpi", "100"}, {"camera", "30,-10"}, {"style", "color"}, {"no-legend", "true"}};
  const FigureRequest a = ParseFigureRequest(FigureCommand::kPortrait, options, kCommandLine);
  const FigureRequest b = ParseFigureRequest(FigureCommand::kPortrait, options, kManifest);
  EXPECT_EQ(a.Describe(), b.Describe());
  EXPECT_EQ(a.Describe(),
            "style=color size=3.5x3.5in dpi=100 px=350x350 camera=30,-10 orbits=4 legend=off");
}

// --width alone keeps the default page width in inches: dpi = 700 px / 3.5 in = 200, and the
// height follows the default aspect (3.5 in → 700 px).
TEST(FigureRequest, PixelSizesKeepTheDefaultLayout) {
  const FigureRequest r =
      ParseFigureRequest(FigureCommand::kPortrait, {{"width", "700"}}, kCommandLine);
  EXPECT_EQ(r.dpi, 200.0);
  EXPECT_EQ(r.width_in, 3.5);
  EXPECT_EQ(r.height_in, 3.5);
  const FigureRequest a = ParseFigureRequest(FigureCommand::kAnimate,
                                             {{"width", "640"}, {"height", "360"}}, kCommandLine);
  EXPECT_EQ(a.dpi, 100.0);  // 640 px / 6.4 in
  EXPECT_EQ(RequestPixels(a).height, 360);
}

TEST(FigureRequest, ConflictingOptionsAreErrors) {
  EXPECT_EQ(ErrorOf(FigureCommand::kPortrait, {{"size", "3in"}, {"width", "100"}}),
            "--width 100: allowed: not together with --size (they exclude each other)");
  EXPECT_EQ(ErrorOf(FigureCommand::kPortrait, {{"orbits", "2"}, {"levels", "1,2"}}),
            "--levels 1,2: allowed: not together with --orbits (they exclude each other)");
  EXPECT_EQ(ErrorOf(FigureCommand::kAnimate, {{"periods", "2"}, {"t-end", "3"}}),
            "--t-end 3: allowed: not together with --periods (they exclude each other)");
  EXPECT_EQ(ErrorOf(FigureCommand::kAnimate, {{"from2", "1,0,0"}}),
            "--from2 1,0,0: allowed: only with --view compare");
}

TEST(FigureRequest, MessagesNameWhereTheOptionTheValueAndWhatIsAllowed) {
  EXPECT_EQ(ErrorOf(FigureCommand::kPortrait, {{"dpi", "-3"}}),
            "--dpi -3: allowed: a positive resolution, e.g. 300 or 600");
  EXPECT_EQ(ErrorOf(FigureCommand::kPortrait, {{"dpi", "-3"}}, kManifest),
            "set.toml:9:1: case 'p': option dpi = -3: allowed: a positive resolution, e.g. 300 "
            "or 600");
  EXPECT_EQ(ErrorOf(FigureCommand::kPortrait, {{"camera", "10,95"}}),
            "--camera 10,95: allowed: AZ,EL in degrees (azimuth any finite angle, -90 <= "
            "elevation <= 90), e.g. 35,22");
  const std::string unknown = ErrorOf(FigureCommand::kSpinUp, {{"camera", "1,2"}}, kManifest);
  EXPECT_NE(unknown.find("option camera = 1,2: allowed: an option of spinup figures: size"),
            std::string::npos)
      << unknown;
  EXPECT_NE(ErrorOf(FigureCommand::kPortrait, {{"no-legend", "yes"}}).find("true or false"),
            std::string::npos);
}

// 3.5 in at 10⁹ dpi would overflow an int pixel count: the page is refused in doubles first.
TEST(FigureRequest, AbsurdPagesAreRefusedWithoutOverflow) {
  const std::string e = ErrorOf(FigureCommand::kPortrait, {{"dpi", "1e9"}});
  EXPECT_NE(e.find("it would be 3500000000 x 3500000000 px; allowed: 1 to 16384 px each way"),
            std::string::npos)
      << e;
  // 14 400 px square: the image and the occluder depth alone take 2 · 4 · 14 400² bytes, 1582 MiB.
  const std::string m = ErrorOf(FigureCommand::kPortrait, {{"size", "12in"}, {"dpi", "1200"}});
  EXPECT_NE(m.find("or a higher limit: --max-framebuffer-mib"), std::string::npos) << m;
}

}  // namespace
}  // namespace gyrophase

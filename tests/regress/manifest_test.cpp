// Golden-set manifests: the schema, messages that name the position and the allowed values,
// and a lossless round trip through FormatManifest.

#include "regress/manifest.h"

#include <gtest/gtest.h>

#include "model/error.h"

namespace gyrophase::regress {
namespace {

const std::string kHashA(64, 'a');
const std::string kHashB(64, 'b');

const std::string kManifest = R"toml(version = 1
golden_dir = "golden"
threshold = 8

[environments."env-one"]
gl_renderer = "llvmpipe (LLVM 15.0.6, 128 bits)"
vector_width = "128"

[[case]]
name = "portrait-free-body"
kind = "portrait"
scene = "../scenes/free_body.toml"
options = { style = "paper", frame = 12, scale = 1.5, grid = true, "odd key" = "x\"y" }

[[case.baseline]]
environment = "env-one"
pixel_hashes = [")toml" + kHashA +
                              R"toml(", ")toml" + kHashB + R"toml("]
perceptual_hash = ")toml" + std::string(64, '0') +
                              R"toml("
golden = "golden/env-one/portrait-free-body.png"

[[case]]
name = "spinup"
kind = "spinup"
format = "pdf"
)toml";

// The message of the InputError that parsing `text` throws ("" if none).
std::string ErrorOf(const std::string& text) {
  try {
    ParseManifest(text, "set.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Manifest, ParsesTheSchema) {
  const Manifest m = ParseManifest(kManifest, "/data/sets/set.toml");
  EXPECT_EQ(m.golden_dir, "golden");
  EXPECT_EQ(m.threshold, 8);
  ASSERT_EQ(m.environments.size(), 1u);
  EXPECT_EQ(m.environments[0].key, "env-one");
  ASSERT_EQ(m.cases.size(), 2u);
  const Case& c = m.cases[0];
  EXPECT_EQ(c.kind, "portrait");
  EXPECT_EQ(m.Resolve(*c.scene), "/data/scenes/free_body.toml");
  EXPECT_EQ(std::get<std::string>(c.options.at("style")), "paper");
  EXPECT_EQ(std::get<std::int64_t>(c.options.at("frame")), 12);
  EXPECT_EQ(std::get<double>(c.options.at("scale")), 1.5);
  EXPECT_EQ(std::get<bool>(c.options.at("grid")), true);
  ASSERT_NE(c.FindBaseline("env-one"), nullptr);
  EXPECT_EQ(c.FindBaseline("env-one")->pixel_hashes, (std::vector{kHashA, kHashB}));
  EXPECT_EQ(c.FindBaseline("env-two"), nullptr);
  EXPECT_EQ(c.where, "/data/sets/set.toml:9:1");
  EXPECT_TRUE(m.cases[1].baselines.empty());
  EXPECT_FALSE(m.cases[1].scene);
  EXPECT_EQ(c.format, "png");  // the default
  EXPECT_EQ(m.cases[1].format, "pdf");
  EXPECT_TRUE(m.HasVectorCases());
  EXPECT_FALSE(ParseManifest("version = 1\n[[case]]\nname = \"a\"\nkind = \"spinup\"\n", "s.toml")
                   .HasVectorCases());
}

TEST(Manifest, RoundTripsThroughFormat) {
  const Manifest m = ParseManifest(kManifest, "set.toml");
  const std::string text = FormatManifest(m);
  const Manifest again = ParseManifest(text, "set.toml");
  EXPECT_EQ(FormatManifest(again), text);
  EXPECT_EQ(again.cases[0].options, m.cases[0].options);
  EXPECT_EQ(again.cases[0].baselines[0].pixel_hashes, m.cases[0].baselines[0].pixel_hashes);
  EXPECT_EQ(again.cases[0].baselines[0].golden, m.cases[0].baselines[0].golden);
  EXPECT_EQ(again.environments, m.environments);
  EXPECT_EQ(again.threshold, 8);
  EXPECT_EQ(again.cases[1].format, "pdf");
  EXPECT_EQ(text.find("format = \"png\""), std::string::npos);  // the default is not written
}

TEST(Manifest, ErrorsNameThePositionTheValueAndWhatIsAllowed) {
  EXPECT_EQ(ErrorOf("version = 2\n"),
            "set.toml:1:11: version = 2: unsupported manifest version; allowed: 1");
  EXPECT_EQ(ErrorOf("golden = 1\nversion = 1\n"),
            "set.toml:1:1: golden = 1: unknown key; allowed: version, golden_dir, threshold, "
            "tolerance, environments, case");
  EXPECT_EQ(ErrorOf("version = 1\n[[case]]\nname = \"a\"\nkind = \"movie\"\n"),
            "set.toml:4:8: case[0].kind = \"movie\": unknown case kind; allowed: portrait, "
            "spinup, animate, demo");
  EXPECT_EQ(ErrorOf("version = 1\n[[case]]\nname = \"a\"\nkind = \"spinup\"\nformat = \"svg\"\n"),
            "set.toml:5:10: case[0].format = \"svg\": unknown case format; allowed: png, pdf");
  EXPECT_EQ(ErrorOf("version = 1\nthreshold = 300\n"),
            "set.toml:2:13: threshold = 300: out of range; allowed: an integer 0..254 (levels "
            "of 255)");
  EXPECT_NE(ErrorOf("version = 1\n[[case]]\nname = \"a b\"\nkind = \"spinup\"\n")
                .find("case[0].name = \"a b\": not a case name"),
            std::string::npos);
  EXPECT_NE(ErrorOf("version = 1\n[[case]]\nname = \"index.html\"\nkind = \"spinup\"\n")
                .find("not a case name; allowed: [A-Za-z0-9_-]+"),
            std::string::npos);
  EXPECT_NE(ErrorOf("version = 1\n[[case]]\nname = \"a\"\nkind = \"spinup\"\n"
                    "[[case]]\nname = \"a\"\nkind = \"spinup\"\n")
                .find("a second case of this name (the first is at set.toml:2:1)"),
            std::string::npos);
  EXPECT_NE(ErrorOf("version = 1\n[[case]]\nname = \"a\"\nkind = \"spinup\"\n"
                    "[[case.baseline]]\nenvironment = \"e\"\npixel_hashes = [\"abc\"]\n")
                .find("pixel_hashes = [\"abc\"]: element \"abc\" is not a pixel hash"),
            std::string::npos);
  EXPECT_NE(ErrorOf("version = 1\n[[case]]\nname = \"a\"\nkind = \"spinup\"\n"
                    "[[case.baseline]]\nenvironment = \"e\"\npixel_hashes = [\"" +
                    kHashA + "\"]\n[[case.baseline]]\nenvironment = \"e\"\npixel_hashes = [\"" +
                    kHashA + "\"]\n")
                .find("a second baseline for this environment"),
            std::string::npos);
  EXPECT_NE(ErrorOf("version = 1\n[[case]]\nname = \"a\"\nkind = \"spinup\"\n"
                    "options = { list = [1, 2] }\n")
                .find("case[0].options.list = [1, 2]: not a scalar"),
            std::string::npos);
  EXPECT_NE(ErrorOf("version = [").find("set.toml:1:"), std::string::npos);
  EXPECT_NE(ErrorOf("").find("version: missing; allowed: 1"), std::string::npos);
}

TEST(Manifest, MisspelledKeysGetTheNearestKeySuggested) {
  EXPECT_EQ(ErrorOf("version = 1\ngolden_dri = \"golden\"\n"),
            "set.toml:2:1: golden_dri = \"golden\": unknown key (did you mean 'golden_dir'?); "
            "allowed: version, golden_dir, threshold, tolerance, environments, case");
  EXPECT_EQ(ErrorOf("version = 1\n[[case]]\nname = \"a\"\nknd = \"spinup\"\n"),
            "set.toml:4:1: case[0].knd = \"spinup\": unknown key (did you mean 'kind'?); "
            "allowed: name, kind, format, scene, options, tolerance, baseline");
  EXPECT_NE(ErrorOf("version = 1\n[[case]]\nname = \"a\"\nkind = \"spinup\"\n"
                    "[[case.baseline]]\nenvironment = \"e\"\npixel_hash = [\"" +
                    kHashA + "\"]\n")
                .find("set.toml:7:1: case[0].baseline[0].pixel_hash = [\"" + kHashA +
                      "\"]: unknown key (did you mean 'pixel_hashes'?); allowed: environment, "
                      "pixel_hashes, perceptual_hash, golden"),
            std::string::npos);
}

TEST(Manifest, ReadingAMissingFileIsAnInputError) {
  EXPECT_THROW(ReadManifest("/nonexistent/set.toml"), InputError);
}

TEST(Manifest, ToleranceRulesParseAndRoundTrip) {
  const std::string text =
      "version = 1\n"
      "tolerance = { max_fraction_over_threshold = 0.002, max_perceptual_distance = 8 }\n"
      "[[case]]\nname = \"a\"\nkind = \"spinup\"\n"
      "tolerance = { max_fraction_over_threshold = 0.0, max_perceptual_distance = 0 }\n"
      "[[case]]\nname = \"b\"\nkind = \"demo\"\n";
  const Manifest m = ParseManifest(text, "s.toml");
  ASSERT_TRUE(m.tolerance);
  EXPECT_EQ(m.tolerance->max_fraction_over_threshold, 0.002);
  EXPECT_EQ(m.tolerance->max_perceptual_distance, 8);
  ASSERT_TRUE(m.cases[0].tolerance);
  EXPECT_EQ(m.cases[0].tolerance->max_perceptual_distance, 0);
  EXPECT_FALSE(m.cases[1].tolerance);
  const Manifest again = ParseManifest(FormatManifest(m), "s.toml");
  EXPECT_EQ(again.tolerance, m.tolerance);
  EXPECT_EQ(again.cases[0].tolerance, m.cases[0].tolerance);
  for (const char* bad :
       {"tolerance = { max_fraction_over_threshold = 2, max_perceptual_distance = 8 }",
        "tolerance = { max_fraction_over_threshold = 0.1, max_perceptual_distance = 300 }",
        "tolerance = { max_fraction_over_threshold = 0.1 }",
        "tolerance = { max_fraction = 0.1, max_perceptual_distance = 3 }"})
    EXPECT_THROW(ParseManifest(std::string("version = 1\n") + bad + "\n", "s.toml"), InputError)
        << bad;
}

// --update edits the manifest's text: its comments, blank lines and order stay; only the
// environment's table and baselines change, and the result reads back as the update.
TEST(Manifest, AnUpdateKeepsCommentsAndOrder) {
  const std::string text =
      "# my golden set: keep this comment\n"
      "version = 1\n"
      "\n"
      "[environments.\"old\"]\n"
      "gl_renderer = \"a\"\n"
      "\n"
      "# the cases, in the order I want\n"
      "[[case]]\n"
      "name = \"zeta\"  # last alphabetically, first here\n"
      "kind = \"demo\"\n"
      "\n"
      "[[case.baseline]]\n"
      "environment = \"old\"\n"
      "pixel_hashes = [\n"
      "  \"" +
      std::string(64, 'a') +
      "\",\n"
      "]\n"
      "\n"
      "[[case]]\n"
      "name = \"alpha\"\n"
      "kind = \"demo\"\n"
      "# a comment inside alpha\n"
      "\n"
      "[[case.baseline]]\n"
      "environment = \"new\"\n"
      "pixel_hashes = [\"" +
      std::string(64, 'b') + "\"]\n";
  Manifest m = ParseManifest(text, "s.toml");
  // The update: environment "new" recorded, zeta gets a baseline for it, alpha's is replaced.
  m.environments.push_back({"new", {{"gl_renderer", "b"}}});
  m.cases[0].baselines.push_back({"new", {std::string(64, 'c')}, "", std::nullopt});
  m.cases[1].baselines[0].pixel_hashes = {std::string(64, 'd')};
  const std::string edited = EditManifest(text, m, "new");
  for (const char* kept : {"# my golden set: keep this comment", "# the cases, in the order I want",
                           "# last alphabetically, first here", "# a comment inside alpha"})
    EXPECT_NE(edited.find(kept), std::string::npos) << kept << "\n" << edited;
  EXPECT_LT(edited.find("name = \"zeta\""), edited.find("name = \"alpha\""));
  EXPECT_EQ(edited.find(std::string(64, 'b')), std::string::npos);  // replaced
  const Manifest back = ParseManifest(edited, "s.toml");
  ASSERT_EQ(back.environments.size(), 2u);
  EXPECT_EQ(back.cases[0].name, "zeta");
  ASSERT_NE(back.cases[0].FindBaseline("new"), nullptr);
  EXPECT_EQ(back.cases[0].FindBaseline("new")->pixel_hashes[0], std::string(64, 'c'));
  EXPECT_EQ(back.cases[0].FindBaseline("old")->pixel_hashes[0], std::string(64, 'a'));
  EXPECT_EQ(back.cases[1].FindBaseline("new")->pixel_hashes[0], std::string(64, 'd'));
}

}  // namespace
}  // namespace gyrophase::regress

// The environment key: derived from everything that decides the pixels, readable, and
// different whenever any component differs.

#include "regress/environment_key.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include <gtest/gtest.h>

#include <regex>

#include "model/error.h"
#include "test_environment.h"

namespace gyrophase::regress {
namespace {

using testing::FreshDirectory;
using testing::TestEnvironment;

TEST(EnvironmentKey, ParsesMesaAndLlvmVersions) {
  EXPECT_EQ(VersionAfter("4.5 (Core Profile) Mesa 22.3.6", "Mesa"), "22.3.6");
  EXPECT_EQ(VersionAfter("llvmpipe (LLVM 15.0.6, 256 bits)", "LLVM"), "15.0.6");
  EXPECT_EQ(VersionAfter("NVIDIA 535.104.05", "Mesa"), "none");
  EXPECT_EQ(VersionAfter("4.6.0 Mesa 23.2.1-1ubuntu3", "Mesa"), "23.2.1-1ubuntu3");
}

TEST(EnvironmentKey, IsReadableAndNamesTheVersions) {
  const Environment e = DeriveEnvironment(TestEnvironment(FreshDirectory("env-readable")));
  EXPECT_TRUE(std::regex_match(
      e.key, std::regex(R"(llvmpipe-llvm15\.0\.6-w128-mesa22\.3\.6-ft2\.12\.1-r1-[0-9a-f]{12})")))
      << e.key;
  ASSERT_EQ(e.components.size(), 8u);
  EXPECT_EQ(e.components[2].name, "mesa_version");
  EXPECT_EQ(e.components[2].value, "22.3.6");
  EXPECT_EQ(EnvironmentKey(e.components), e.key);
}

TEST(EnvironmentKey, EveryComponentChangesTheKey) {
  const auto dir = FreshDirectory("env-components");
  const EnvironmentInputs base = TestEnvironment(dir / "a");
  const Environment reference = DeriveEnvironment(base);
  std::vector<EnvironmentInputs> variants(6, base);
  variants[0].gl_renderer = "llvmpipe (LLVM 16.0.6, 128 bits)";
  variants[1].gl_version = "4.5 (Core Profile) Mesa 23.0.0";
  variants[2].vector_width = "256";
  variants[3].freetype_version = "2.13.0";
  variants[4] = TestEnvironment(dir / "b", "128", "font v2");  // another font file
  variants[5].rendering_version = 2;
  const std::vector<std::string> expected_difference = {"gl_renderer",  "gl_version",
                                                        "vector_width", "freetype_version",
                                                        "fonts",        "rendering_version"};
  for (std::size_t i = 0; i < variants.size(); ++i) {
    SCOPED_TRACE(expected_difference[i]);
    const Environment e = DeriveEnvironment(variants[i]);
    EXPECT_NE(e.key, reference.key);
    const auto differing = DifferingComponents(e, reference);
    EXPECT_NE(std::find(differing.begin(), differing.end(), expected_difference[i]),
              differing.end());
  }
  EXPECT_EQ(DeriveEnvironment(base), reference);  // and it is deterministic
}

// A manifest with vector cases: Cairo and poppler decide the rasterised PDF's pixels, so they
// are components, named in the key, and each of them changes it. Without vector cases they are
// absent, so a PNG-only manifest's key does not move when poppler is upgraded.
TEST(EnvironmentKey, VectorCasesAddCairoAndPoppler) {
  const auto dir = FreshDirectory("env-vector");
  EnvironmentInputs in = TestEnvironment(dir);
  const Environment raster = DeriveEnvironment(in);
  in.cairo_version = "1.16.0";
  in.poppler_version = "22.12.0";
  const Environment vector = DeriveEnvironment(in);
  EXPECT_TRUE(std::regex_match(
      vector.key,
      std::regex(
          R"(llvmpipe-llvm15\.0\.6-w128-mesa22\.3\.6-ft2\.12\.1-cairo1\.16\.0-poppler22\.12\.0-r1-[0-9a-f]{12})")))
      << vector.key;
  ASSERT_EQ(vector.components.size(), 10u);
  EXPECT_EQ(vector.components[8].name, "cairo_version");
  EXPECT_EQ(vector.components[9].name, "poppler_version");
  EXPECT_EQ(EnvironmentKey(vector.components), vector.key);
  EXPECT_EQ(DifferingComponents(vector, raster),
            (std::vector<std::string>{"cairo_version", "poppler_version"}));
  for (std::string EnvironmentInputs::*field :
       {&EnvironmentInputs::cairo_version, &EnvironmentInputs::poppler_version}) {
    EnvironmentInputs other = in;
    other.*field += "1";
    EXPECT_NE(DeriveEnvironment(other).key, vector.key);
  }
  in.poppler_version.clear();  // one without the other is a bug of the caller
  EXPECT_THROW(DeriveEnvironment(in), std::invalid_argument);
}

TEST(EnvironmentKey, FontFileOrderDoesNotMatter) {
  const auto dir = FreshDirectory("env-fonts");
  EnvironmentInputs in = TestEnvironment(dir);
  std::ofstream(dir / "Other.ttf") << "other";
  in.font_files.push_back(dir / "Other.ttf");
  const Environment forward = DeriveEnvironment(in);
  std::reverse(in.font_files.begin(), in.font_files.end());
  EXPECT_EQ(DeriveEnvironment(in).key, forward.key);
}

TEST(EnvironmentKey, BadInputs) {
  const auto dir = FreshDirectory("env-bad");
  EnvironmentInputs in = TestEnvironment(dir);
  in.font_files.push_back(dir / "missing.ttf");
  EXPECT_THROW(DeriveEnvironment(in), InputError);
  in = TestEnvironment(dir);
  in.gl_renderer.clear();
  EXPECT_THROW(DeriveEnvironment(in), InputError);
}

TEST(EnvironmentKey, FreeTypeVersionIsTheLinkedLibrary) {
  const std::string version = FreeTypeVersion();
  EXPECT_EQ(
      version.rfind(std::to_string(FREETYPE_MAJOR) + "." + std::to_string(FREETYPE_MINOR) + ".", 0),
      0u)
      << version;
}

}  // namespace
}  // namespace gyrophase::regress

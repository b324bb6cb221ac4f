// Paths a manifest controls stay where they belong (issue 11 §1): golden_dir and golden images
// inside the manifest's folder tree, scenes inside its repository tree, symbolic links that
// lead out counted as escapes; the manifest itself read only when it is a regular file; and
// `check --update` on a symbolic link to a manifest rewrites the real manifest.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "model/error.h"
#include "regress/check.h"
#include "regress/manifest.h"
#include "synthetic_renderer.h"
#include "test_environment.h"

namespace gyrophase::regress {
namespace {
namespace fs = std::filesystem;
using namespace testing;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class ManifestPaths : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = FreshDirectory(::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "set");
    manifest_ = dir_ / "set" / "set.toml";
  }
  std::string ParseError(const std::string& text) {
    return ErrorOf([&] { ParseManifest(text, manifest_); });
  }
  fs::path dir_, manifest_;
};

TEST_F(ManifestPaths, GoldenDirAndGoldenImagesStayInTheManifestsFolder) {
  const std::string file = manifest_.string();
  for (const char* escape : {"../../../../x", "/tmp/x", "..", "a/../../x"}) {
    SCOPED_TRACE(escape);
    const std::string e = ParseError("version = 1\ngolden_dir = \"" + std::string(escape) + "\"\n");
    EXPECT_EQ(e.rfind(file + ":2:14: golden_dir = ", 0), 0u) << e;
    EXPECT_NE(e.find("leads outside the manifest's folder"), std::string::npos) << e;
  }
  // A symbolic link inside the folder that points out escapes too.
  fs::create_directories(dir_ / "outside");
  fs::create_directory_symlink(dir_ / "outside", dir_ / "set" / "link");
  EXPECT_NE(ParseError("version = 1\ngolden_dir = \"link/golden\"\n").find("golden_dir"),
            std::string::npos);
  const std::string golden = ParseError(
      "version = 1\n[[case]]\nname = \"a\"\nkind = \"demo\"\n[[case.baseline]]\n"
      "environment = \"e\"\npixel_hashes = [\"" +
      std::string(64, 'a') + "\"]\ngolden = \"../../etc/passwd\"\n");
  EXPECT_NE(golden.find(file + ":8:10: case[0].baseline[0].golden = "), std::string::npos)
      << golden;
  // Inside the folder: accepted, also through a link that stays inside.
  fs::create_directories(dir_ / "set" / "images");
  fs::create_directory_symlink(dir_ / "set" / "images", dir_ / "set" / "inner");
  EXPECT_EQ(ParseError("version = 1\ngolden_dir = \"inner/x\"\n"), "");
  EXPECT_EQ(ParseError("version = 1\ngolden_dir = \"images/../images\"\n"), "");
}

TEST_F(ManifestPaths, ScenesStayInTheRepositoryTree) {
  const std::string cases =
      "version = 1\n[[case]]\nname = \"a\"\nkind = \"portrait\"\nscene = \"/etc/passwd\"\n"
      "[[case]]\nname = \"b\"\nkind = \"portrait\"\nscene = \"../scenes/b.toml\"\n"
      "[[case]]\nname = \"c\"\nkind = \"portrait\"\nscene = \"scenes/c.toml\"\n";
  // No .git above: the tree is the manifest's folder.
  Manifest m = ParseManifest(cases, manifest_);
  EXPECT_NE(ErrorOf([&] { m.ResolveScene(m.cases[0]); }).find("case[0].scene = \"/etc/passwd\""),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { m.ResolveScene(m.cases[1]); }).find("leads outside"), std::string::npos);
  EXPECT_EQ(m.ResolveScene(m.cases[2]), m.Folder() / "scenes/c.toml");
  // A .git above the manifest: scenes anywhere in that tree (as tests/regress/golden/ does).
  fs::create_directories(dir_ / ".git");
  m = ParseManifest(cases, manifest_);
  EXPECT_EQ(m.ResolveScene(m.cases[1]), fs::weakly_canonical(dir_) / "scenes/b.toml");
  EXPECT_NE(ErrorOf([&] { m.ResolveScene(m.cases[0]); }), "");
  // A symbolic link in the tree to a file outside it escapes.
  fs::create_directories(dir_ / "set" / "scenes");
  fs::create_symlink("/etc/hostname", dir_ / "set" / "scenes" / "c.toml");
  EXPECT_NE(ErrorOf([&] { m.ResolveScene(m.cases[2]); }).find("case[2].scene"), std::string::npos);
  // Checking such a case fails with InputError before it is rendered.
  std::ofstream(manifest_) << cases.substr(0, cases.find("[[case]]\nname = \"b\""));
  SyntheticRenderer r(TestEnvironment(dir_ / "fonts"));
  EXPECT_THROW(RunCheck(manifest_, r, {}), InputError);
  EXPECT_EQ(r.renders, 0);
}

TEST_F(ManifestPaths, TheManifestMustBeARegularFile) {
  const std::string e = ErrorOf([&] { ReadManifest(dir_ / "set"); });
  EXPECT_NE(e.find("cannot read the manifest"), std::string::npos) << e;
  EXPECT_NE(e.find("directory"), std::string::npos) << e;
  EXPECT_NE(ErrorOf([&] { ReadManifest("/dev/zero"); }).find("character device"),
            std::string::npos);
}

TEST_F(ManifestPaths, UpdateThroughASymbolicLinkRewritesTheRealManifest) {
  std::ofstream(manifest_) << "version = 1\ngolden_dir = \"golden\"\n[[case]]\nname = \"a\"\n"
                              "kind = \"demo\"\n";
  const fs::path link = dir_ / "link.toml";
  fs::create_symlink(manifest_, link);
  SyntheticRenderer r(TestEnvironment(dir_ / "fonts"));
  const CheckResult result = RunCheck(link, r, {.update = true});
  EXPECT_TRUE(result.Passed());
  EXPECT_TRUE(fs::is_symlink(link));
  const Manifest m = ReadManifest(manifest_);
  ASSERT_EQ(m.cases.size(), 1u);
  ASSERT_NE(m.cases[0].FindBaseline(result.environment.key), nullptr);
  // The golden images went beside the real manifest, not beside the link.
  EXPECT_TRUE(fs::exists(dir_ / "set" / "golden" / result.environment.key / "a.png"));
  EXPECT_FALSE(fs::exists(dir_ / "golden"));
}

}  // namespace
}  // namespace gyrophase::regress

// The shared TOML reading layer: positions, key names in both namings, values as written,
// nearest-key suggestions, the one message format of every failure, and overrides (--set).

#include "io/toml_reader.h"

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "model/error.h"

namespace gyrophase::io {
namespace {

const char* kText = R"(top = 1
[rotor]
  mass = "heavy"
  inertia = [1.0, 1.0, 3.0]
[env."a.b"]
  width = 128
[[case]]
  name = "x\"y"
[[case]]
  name = "second"
)";

// The message of the InputError `fn` throws ("" if none).
template <typename Fn>
std::string ErrorOf(Fn&& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TomlReader, FormatsPositionsAsFileLineColumn) {
  EXPECT_EQ(FormatPosition("scene.toml", 3, 11), "scene.toml:3:11");
  EXPECT_EQ(FormatPosition("/a b/set.toml", 1, 1), "/a b/set.toml:1:1");
}

TEST(TomlReader, TablesAndValuesKnowWhereTheyWereWritten) {
  const TomlDocument doc(kText, {.file = "f.toml"});
  const TomlTable root = doc.Root();
  EXPECT_EQ(root.Find("top")->Position(), "f.toml:1:7");
  const TomlTable rotor = *root.Subtable("rotor");
  EXPECT_EQ(rotor.Position(), "f.toml:2:1");
  EXPECT_EQ(rotor.Find("mass")->Position(), "f.toml:3:10");
  EXPECT_EQ(root.ArrayOfTables("case", "")[1].Position(), "f.toml:9:1");
}

TEST(TomlReader, DottedNamesQuoteKeysWhereTomlNeedsIt) {
  const TomlDocument doc(kText, {.file = "f.toml"});
  const TomlTable root = doc.Root();
  EXPECT_EQ(root.DottedName("top"), "top");
  EXPECT_EQ(root.Subtable("rotor")->DottedName("mass"), "rotor.mass");
  const TomlTable env = *root.Subtable("env")->Subtable("a.b");
  EXPECT_EQ(env.Name(), "env.\"a.b\"");
  EXPECT_EQ(env.DottedName("width"), "env.\"a.b\".width");
  const auto cases = root.ArrayOfTables("case", "[[case]] sections");
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[1].DottedName("name"), "case[1].name");
}

TEST(TomlReader, ShowsValuesAsTomlWritesThem) {
  const TomlDocument doc(
      "s = \"x\\\"y\"\ni = 12\nf = 1.5\nb = true\na = [1, 2]\nt = { k = 1 }\n"
      "long = [\"0123456789\", \"0123456789\", \"0123456789\", \"0123456789\", "
      "\"0123456789\", \"0123456789\"]\n",
      {.file = "f.toml"});
  const TomlTable root = doc.Root();
  EXPECT_EQ(root.Find("s")->Shown(), "\"x\\\"y\"");
  EXPECT_EQ(root.Find("i")->Shown(), "12");
  EXPECT_EQ(root.Find("f")->Shown(), "1.5");
  EXPECT_EQ(root.Find("b")->Shown(), "true");
  EXPECT_EQ(root.Find("a")->Shown(), "[1, 2]");
  EXPECT_EQ(root.Find("t")->Shown(), "(a table)");
  EXPECT_EQ(root.Find("long")->Shown(),
            "[\"0123456789\", \"0123456789\", \"0123456789\", \"0123456789\", \"0123456789\", …] "
            "(6 elements)");
}

TEST(TomlReader, FailuresNamePositionKeyValueAndAllowed) {
  const TomlDocument doc(kText, {.file = "f.toml"});
  const TomlTable rotor = *doc.Root().Subtable("rotor");
  EXPECT_EQ(ErrorOf([&] {
              rotor.Number(
                  "mass", [](double) { return true; }, "a number > 0");
            }),
            "f.toml:3:10: rotor.mass = \"heavy\": expected a number; allowed: a number > 0");
  EXPECT_EQ(ErrorOf([&] { rotor.Fail("inertia", "too flat", "A + B >= C"); }),
            "f.toml:4:13: rotor.inertia = [1.0, 1.0, 3.0]: too flat; allowed: A + B >= C");
  EXPECT_EQ(ErrorOf([&] { rotor.RequiredString("name", "a name"); }),
            "f.toml:2:1: rotor.name: missing; allowed: a name");
  EXPECT_EQ(ErrorOf([&] { rotor.FailKey("mass", "misplaced", "elsewhere"); }),
            "f.toml:3:3: rotor.mass = \"heavy\": misplaced; allowed: elsewhere");
  EXPECT_EQ(ErrorOf([&] { doc.Root().Integer("top", 2, 9, "2..9"); }),
            "f.toml:1:7: top = 1: out of range; allowed: 2..9");
}

TEST(TomlReader, TableAndKeyNamingShowsTheTableHeader) {
  const TomlDocument doc(kText, {.file = "f.toml", .naming = KeyNaming::kTableAndKey});
  EXPECT_EQ(ErrorOf([&] { doc.Root().Subtable("rotor")->Fail("mass", "heavy", "light"); }),
            "f.toml:3:10: [rotor] mass = \"heavy\": heavy; allowed: light");
  EXPECT_EQ(ErrorOf([&] { doc.Root().Fail("top", "p", "a"); }),
            "f.toml:1:7: top = 1: p; allowed: a");
}

TEST(TomlReader, UnknownKeysSuggestTheNearestAllowedKey) {
  const std::array<std::string_view, 3> keys = {"mass", "inertia", "gravity"};
  EXPECT_EQ(NearestKey("mas", keys), "mass");
  EXPECT_EQ(NearestKey("intertia", keys), "inertia");
  EXPECT_EQ(NearestKey("colour", keys), std::nullopt);
  EXPECT_EQ(NearestKey("x", std::array<std::string_view, 1>{"Q"}), std::nullopt);
  EXPECT_EQ(NearestKey("q", std::array<std::string_view, 2>{"T4", "Q"}), "Q");
  EXPECT_EQ(NearestKey("mas", std::span<const std::string_view>()), std::nullopt);

  const TomlDocument doc("[rotor]\n  mas = 1\n", {.file = "f.toml"});
  EXPECT_EQ(ErrorOf([&] { doc.Root().Subtable("rotor")->CheckKeys(keys); }),
            "f.toml:2:3: rotor.mas = 1: unknown key (did you mean 'mass'?); allowed: mass, "
            "inertia, gravity");
  EXPECT_EQ(ErrorOf([&] { doc.Root().CheckKeys({"spin"}); }),
            "f.toml:1:2: rotor = (a table): unknown key; allowed: spin");
}

TEST(TomlReader, SyntaxErrorsAndTheReadersErrorType) {
  struct CustomError : InputError {
    using InputError::InputError;
  };
  const TomlReading reading = {.file = "bad.toml",
                               .document = "a TOML document",
                               .raise = [](const std::string& m) { throw CustomError(m); }};
  try {
    TomlDocument("[rotor]\nmass = = 1\n", reading);
    FAIL() << "no error";
  } catch (const CustomError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("bad.toml:2:", 0), 0u) << message;
    EXPECT_NE(message.find(": TOML syntax error: "), std::string::npos) << message;
    EXPECT_NE(message.find("; allowed: a TOML document"), std::string::npos) << message;
  }
  const TomlDocument doc("x = 1\n", reading);
  EXPECT_THROW(doc.Root().Fail("x", "p", "a"), CustomError);
}

// Overrides set values over the document as KEY=VALUE; what they wrote is at "(from --set)".
TEST(TomlReader, OverridesSetValuesOverTheDocument) {
  const std::vector<std::string> overrides = {"rotor.mass=2.5",
                                              "rotor.mass=3",
                                              "rotor.inertia = [1, 2, 2]",
                                              "spin.omega=\"stationary\"",
                                              "env.\"a.b\".width=64",
                                              "new.deep.flag=true"};
  const TomlDocument doc(kText, {.file = "f.toml"}, overrides);
  const TomlTable rotor = *doc.Root().Subtable("rotor");
  EXPECT_EQ(rotor.Find("mass")->Number(), 3.0);  // in order: the later one wins
  EXPECT_EQ(rotor.Find("inertia")->Shown(), "[1, 2, 2]");
  EXPECT_EQ(rotor.Find("mass")->Position(), "(from --set)");
  EXPECT_EQ(rotor.Position(), "f.toml:2:1");  // the file's table, with the value set in it
  EXPECT_EQ(doc.Root().Subtable("spin")->Find("omega")->String(), "stationary");
  EXPECT_EQ(doc.Root().Subtable("spin")->Position(), "(from --set)");  // made by the override
  EXPECT_EQ(doc.Root().Subtable("env")->Subtable("a.b")->Find("width")->Integer(), 64);
  EXPECT_EQ(doc.Root().Subtable("new")->Subtable("deep")->Find("flag")->Boolean(), true);
  EXPECT_EQ(doc.Root().Find("top")->Position(), "f.toml:1:7");  // untouched
  EXPECT_EQ(ErrorOf([&] { rotor.CheckKeys({"inertia"}); }),
            "(from --set): rotor.mass = 3: unknown key; allowed: inertia");
  // A value replaces what the document has at KEY, a table included.
  const TomlDocument replaced(kText, {.file = "f.toml"},
                              std::vector<std::string>{"rotor={ mass = 1 }"});
  EXPECT_EQ(replaced.Root().Subtable("rotor")->Entries().size(), 1u);
}

TEST(TomlReader, MalformedOverridesNameTheArgumentAndWhatIsAllowed) {
  const std::pair<const char*, const char*> cases[] = {
      {"rotor.mass", "--set rotor.mass: no '=' between the key and the value"},
      {"=1", "--set =1: '' is not a TOML key"},
      {"a b=1", "--set a b=1: 'a b' is not a TOML key"},
      {"[rotor]=1", "--set [rotor]=1: '[rotor]' is not a TOML key"},
      {"# x=1", "--set # x=1: '# x' is not a TOML key"},
      {"rotor.mass=", "--set rotor.mass=: '' is not one TOML value"},
      {"rotor.mass=heavy", "--set rotor.mass=heavy: 'heavy' is not one TOML value"},
      {"rotor.mass=1\nx = 2", "'1\nx = 2' is not one TOML value"},
      {"top.x=1", "--set top.x=1: top is 1, not a table"},
      {"rotor.inertia.x=1",
       "--set rotor.inertia.x=1: rotor.inertia is [1.0, 1.0, 3.0], not a table"},
      {"case.name=1", "--set case.name=1: case is [(a table), (a table)], not a table"},
  };
  for (const auto& c : cases) {
    const std::vector<std::string> overrides = {c.first};
    const std::string message =
        ErrorOf([&] { TomlDocument(kText, {.file = "f.toml"}, overrides); });
    EXPECT_NE(message.find(c.second), std::string::npos) << c.first << ": " << message;
    EXPECT_NE(message.find("; allowed: KEY=VALUE with KEY a dotted TOML key"), std::string::npos)
        << message;
  }
}

}  // namespace
}  // namespace gyrophase::io

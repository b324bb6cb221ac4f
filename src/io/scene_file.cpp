#include "io/scene_file.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <span>
#include <sstream>
#include <vector>

#include "embedded/gyrophase_scenes.h"
#include "io/input_file.h"
#include "io/sha256.h"
#include "io/toml_reader.h"

namespace gyrophase {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

using Table = io::TomlTable;

// A unit vector from three finite numbers, not all zero.
std::optional<Eigen::Vector3d> Direction(const Table& t, std::string_view key) {
  const auto v = t.Numbers(key, 3, 3, "three finite numbers, not all zero");
  if (!v) return std::nullopt;
  const Eigen::Vector3d d((*v)[0], (*v)[1], (*v)[2]);
  if (d.norm() == 0.0)
    t.Fail(key, "a zero vector has no direction", "three finite numbers, not all zero");
  return d.normalized();
}

const auto kPositive = [](double v) { return v > 0; };
const auto kNonNegative = [](double v) { return v >= 0; };
const auto kAny = [](double) { return true; };

void ReadRotor(const Table& t, RotorParameters& r) {
  t.CheckKeys({"inertia", "mean_inertia", "mass", "unbalance", "unbalance_direction",
               "unbalance_angles_deg", "gravity"});
  const std::string inertia_allowed =
      "three principal moments A, B, C > 0 (kg·m²), each at most the sum of the other two";
  if (auto v = t.Numbers("inertia", 3, 3, inertia_allowed)) {
    const double a = (*v)[0], b = (*v)[1], c = (*v)[2];
    if (!(a > 0 && b > 0 && c > 0))
      t.Fail("inertia", "non-positive principal moment", inertia_allowed);
    if (a + b < c)
      t.Fail("inertia", "the moments violate the triangle inequality (A + B >= C)",
             inertia_allowed);
    if (b + c < a)
      t.Fail("inertia", "the moments violate the triangle inequality (B + C >= A)",
             inertia_allowed);
    if (a + c < b)
      t.Fail("inertia", "the moments violate the triangle inequality (A + C >= B)",
             inertia_allowed);
    r.inertia = {a, b, c};
  }
  r.mean_inertia =
      t.Number("mean_inertia", kPositive, "a number > 0 (kg·m²)").value_or(r.inertia.sum() / 3.0);
  r.mass = t.Number("mass", kPositive, "a number > 0 (kg)").value_or(r.mass);
  r.unbalance = t.Number("unbalance", kNonNegative, "a number >= 0 (m)").value_or(r.unbalance);
  r.gravity = t.Number("gravity", kNonNegative, "a number >= 0 (m/s²)").value_or(r.gravity);
  if (t.Find("unbalance_direction") && t.Find("unbalance_angles_deg"))
    t.Fail("unbalance_angles_deg", "both unbalance_direction and unbalance_angles_deg are given",
           "one of the two");
  if (auto d = Direction(t, "unbalance_direction")) r.unbalance_direction = *d;
  if (auto a = t.Numbers("unbalance_angles_deg", 2, 2, "[chi, lambda] in degrees")) {
    const double chi = (*a)[0] * kDegree, lambda = (*a)[1] * kDegree;
    r.unbalance_direction = {std::sin(chi) * std::cos(lambda), std::sin(chi) * std::sin(lambda),
                             std::cos(chi)};
  }
}

void ReadSpin(const Table& t, SpinParameters& s) {
  t.CheckKeys({"omega", "omega_near", "rho_deg", "sigma_deg", "n"});
  const std::string omega_allowed = "a number > 0 (rad/s) or \"stationary\"";
  if (const auto omega = t.Find("omega")) {
    if (omega->IsString()) {
      if (omega->String() != "stationary") t.Fail("omega", "unknown word", omega_allowed);
      s.omega.reset();
    } else {
      s.omega = t.Number("omega", kPositive, omega_allowed);
    }
  }
  s.omega_near = t.Number("omega_near", kPositive, "a number > 0 (rad/s)");
  if (s.omega_near && s.omega)
    t.Fail("omega_near", "omega_near only applies to omega = \"stationary\"",
           "omega_near together with omega = \"stationary\"");
  if (auto rho = t.Number(
          "rho_deg", [](double v) { return v >= 0 && v <= 180; }, "a number in [0, 180] (degrees)"))
    s.rho = *rho * kDegree;
  if (auto sigma = t.Number("sigma_deg", kAny, "a finite number (degrees)"))
    s.sigma = *sigma * kDegree;
  if (auto n = Direction(t, "n")) s.n = *n;
}

const std::vector<std::string_view> kChannelKeys = {"k0",  "kappa",     "gain",        "regulator",
                                                    "tau", "T",         "T1",          "eps",
                                                    "T3",  "numerator", "denominator", "filter"};

void ReadFilter(const Table& t, SelectiveFilter& f) {
  t.CheckKeys({"Q", "T4", "n0"});
  f.Q = t.Number("Q", kPositive, "a number > 0").value_or(f.Q);
  f.T4 = t.Number("T4", kPositive, "a number > 0 (s)").value_or(f.T4);
  f.n0 = t.Number("n0", kNonNegative, "a number >= 0").value_or(f.n0);
}

// Reads the channel keys of `t` over `c` (so [suspension.x] overrides [suspension]).
void ReadChannel(const Table& t, ChannelParameters& c) {
  c.k0 = t.Number("k0", kPositive, "a number > 0 (N/m)").value_or(c.k0);
  c.kappa = t.Number("kappa", kNonNegative, "a number >= 0").value_or(c.kappa);
  c.gain = t.Number("gain", kPositive, "a number > 0").value_or(c.gain);
  RegulatorParameters& r = c.regulator;
  const std::string kinds = "\"passive\", \"static\", \"astatic\" or \"rational\"";
  if (auto kind = t.String("regulator", kinds)) {
    if (*kind == "passive")
      r.kind = RegulatorKind::kPassive;
    else if (*kind == "static")
      r.kind = RegulatorKind::kStatic;
    else if (*kind == "astatic")
      r.kind = RegulatorKind::kAstatic;
    else if (*kind == "rational")
      r.kind = RegulatorKind::kRational;
    else
      t.Fail("regulator", "unknown regulator", kinds);
  }
  r.tau = t.Number("tau", kNonNegative, "a number >= 0 (s)").value_or(r.tau);
  r.T = t.Number("T", kNonNegative, "a number >= 0 (s)").value_or(r.T);
  r.T1 = t.Number("T1", kNonNegative, "a number >= 0 (s)").value_or(r.T1);
  r.eps = t.Number(
               "eps", [](double v) { return v > 0 && v < 1; }, "a number in (0, 1)")
              .value_or(r.eps);
  r.T3 = t.Number("T3", kPositive, "a number > 0 (s)").value_or(r.T3);
  const std::string coefficients = "1 to 16 finite coefficients in ascending powers of p";
  if (auto v = t.Numbers("numerator", 1, 16, coefficients)) r.numerator = *v;
  if (auto v = t.Numbers("denominator", 1, 16, coefficients)) {
    r.denominator = *v;
    if (Polynomial(r.denominator).IsZero())
      t.Fail("denominator", "the denominator is zero", "a denominator with a non-zero coefficient");
  }
  if (r.kind == RegulatorKind::kRational &&
      Polynomial(r.denominator).Degree() < Polynomial(r.numerator).Degree())
    t.Fail(t.Find("denominator") ? "denominator" : "numerator",
           "the denominator's degree is lower than the numerator's",
           "a proper regulator: degree of denominator >= degree of numerator");
  if (auto f = t.Subtable("filter")) {
    SelectiveFilter filter = r.filter.value_or(SelectiveFilter{});
    ReadFilter(*f, filter);
    r.filter = filter;
  }
}

void ReadSuspension(const Table& t, std::array<ChannelParameters, 3>& axes) {
  std::vector<std::string_view> keys = kChannelKeys;
  keys.insert(keys.end(), {"x", "y", "z"});
  t.CheckKeys(keys);
  ChannelParameters common;
  ReadChannel(t, common);
  const char* names[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    axes[static_cast<size_t>(i)] = common;
    if (auto axis = t.Subtable(names[i])) {
      axis->CheckKeys(kChannelKeys);
      ReadChannel(*axis, axes[static_cast<size_t>(i)]);
    }
  }
}

void ReadPortrait(const Table& t, PortraitOverrides& p) {
  t.CheckKeys({"kinetic_moment", "gravity_moment", "suspension_term"});
  p.kinetic_moment = t.Number("kinetic_moment", kPositive, "a number > 0 (N·m·s)");
  p.gravity_moment = t.Number("gravity_moment", kAny, "a finite number (N·m)");
  p.suspension_term = t.Number("suspension_term", kAny, "a finite number (N·m)");
}

}  // namespace

std::string_view DefaultSceneText() { return gyrophase_scenes::default_toml(); }

Scene ParseScene(std::string_view text, const std::string& source_name) {
  const io::TomlDocument document(
      text, {.file = source_name,
             .naming = io::KeyNaming::kTableAndKey,
             .document = "a TOML document (toml.io)",
             .raise = [](const std::string& message) { throw SceneError(message); }});
  Scene scene;
  scene.source = source_name;
  scene.name = std::filesystem::path(source_name).filename().string();
  scene.sha256 =
      io::Sha256Hex(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
  const Table top = document.Root();
  for (const io::TomlEntry& entry : top.Entries())
    if (!entry.value.IsTable())
      top.FailKey(entry.key, "a top-level key outside any table",
                  "the tables [rotor], [spin], [suspension], [portrait]");
  top.CheckKeys({"rotor", "spin", "suspension", "portrait"});
  if (auto t = top.Subtable("rotor"))
    ReadRotor(*t, scene.rotor);
  else
    scene.rotor.mean_inertia = scene.rotor.inertia.sum() / 3.0;
  if (auto t = top.Subtable("spin")) ReadSpin(*t, scene.spin);
  if (auto t = top.Subtable("suspension")) ReadSuspension(*t, scene.suspension);
  if (auto t = top.Subtable("portrait")) ReadPortrait(*t, scene.portrait);
  return scene;
}

Scene LoadScene(const std::optional<std::string>& path) {
  if (!path) return ParseScene(DefaultSceneText(), "default");
  std::string text;
  try {
    text = ReadInputFile(*path, "the scene file (TOML)", kMaxSceneFileBytes);
  } catch (const InputError& e) {
    throw SceneError(e.what());
  }
  return ParseScene(text, *path);
}

}  // namespace gyrophase

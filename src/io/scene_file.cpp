#include "io/scene_file.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <span>
#include <sstream>
#include <utility>
#include <vector>

#include "embedded/gyrophase_scenes.h"
#include "io/input_file.h"
#include "io/scene_domain.h"
#include "io/sha256.h"
#include "io/toml_reader.h"

namespace gyrophase {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

using Table = io::TomlTable;

// A unit vector from three finite numbers, not all zero. The numbers are scaled by the largest
// magnitude first, so that neither the squares overflow ([1e300, 1e300, 0]) nor underflow
// ([1e-200, 0, 0]): every such vector has a direction.
std::optional<Eigen::Vector3d> Direction(const Table& t, std::string_view key) {
  const auto v = t.Numbers(key, 3, 3, "three finite numbers, not all zero");
  if (!v) return std::nullopt;
  const Eigen::Vector3d d((*v)[0], (*v)[1], (*v)[2]);
  const double largest = d.cwiseAbs().maxCoeff();
  if (largest == 0.0)
    t.Fail(key, "a zero vector has no direction", "three finite numbers, not all zero");
  return (d / largest).normalized();
}

// A number of `key` in `domain` (io/scene_domain.h).
std::optional<double> InDomain(const Table& t, std::string_view key, const io::KeyDomain& domain) {
  return t.Number(
      key, [&](double v) { return domain.Contains(v); }, domain.Allowed());
}

void ReadRotor(const Table& t, RotorParameters& r) {
  t.CheckKeys({"inertia", "mean_inertia", "mass", "unbalance", "unbalance_direction",
               "unbalance_angles_deg", "gravity"});
  namespace domain = io::scene_domain;
  const std::string inertia_allowed =
      "three principal moments A, B, C, each at most the sum of the other two and each " +
      domain::kInertia.Allowed();
  if (auto v = t.Numbers("inertia", 3, 3, inertia_allowed)) {
    const double a = (*v)[0], b = (*v)[1], c = (*v)[2];
    if (!(a > 0 && b > 0 && c > 0))
      t.Fail("inertia", "non-positive principal moment", inertia_allowed);
    if (!(domain::kInertia.Contains(a) && domain::kInertia.Contains(b) &&
          domain::kInertia.Contains(c)))
      t.Fail("inertia", "a principal moment out of range", inertia_allowed);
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
  r.mean_inertia = InDomain(t, "mean_inertia", domain::kInertia).value_or(r.inertia.sum() / 3.0);
  r.mass = InDomain(t, "mass", domain::kMass).value_or(r.mass);
  r.unbalance =
      t.Number(
           "unbalance", [](double v) { return v >= 0; }, std::string(domain::kUnbalanceReason))
          .value_or(r.unbalance);
  const double radius = std::sqrt(r.mean_inertia / r.mass);
  if (r.unbalance > radius) {
    const std::string_view key = t.Has("unbalance")      ? "unbalance"
                                 : t.Has("mass")         ? "mass"
                                 : t.Has("mean_inertia") ? "mean_inertia"
                                                         : "inertia";
    std::ostringstream problem;
    problem << "the unbalance e = " << r.unbalance << " m exceeds the radius of gyration "
            << "sqrt(I0 / M) = " << radius << " m";
    t.Fail(key, problem.str(), std::string(domain::kUnbalanceReason));
  }
  r.gravity = InDomain(t, "gravity", domain::kGravity).value_or(r.gravity);
  if (t.Find("unbalance_direction") && t.Find("unbalance_angles_deg"))
    t.Fail("unbalance_angles_deg", "both unbalance_direction and unbalance_angles_deg are given",
           "one of the two");
  if (auto d = Direction(t, "unbalance_direction")) r.unbalance_direction = *d;
  const std::string angles_allowed = "[chi, lambda], each " + domain::kAngleDeg.Allowed();
  if (auto a = t.Numbers("unbalance_angles_deg", 2, 2, angles_allowed)) {
    if (!domain::kAngleDeg.Contains((*a)[0]) || !domain::kAngleDeg.Contains((*a)[1]))
      t.Fail("unbalance_angles_deg", "out of range", angles_allowed);
    const double chi = (*a)[0] * kDegree, lambda = (*a)[1] * kDegree;
    r.unbalance_direction = {std::sin(chi) * std::cos(lambda), std::sin(chi) * std::sin(lambda),
                             std::cos(chi)};
  }
}

void ReadSpin(const Table& t, SpinParameters& s) {
  t.CheckKeys({"omega", "omega_near", "rho_deg", "sigma_deg", "n"});
  namespace domain = io::scene_domain;
  const std::string omega_allowed = domain::kOmega.Allowed() + " or \"stationary\"";
  if (const auto omega = t.Find("omega")) {
    if (omega->IsString()) {
      if (omega->String() != "stationary") t.Fail("omega", "unknown word", omega_allowed);
      s.omega.reset();
    } else {
      s.omega = t.Number(
          "omega", [](double v) { return domain::kOmega.Contains(v); }, omega_allowed);
    }
  }
  s.omega_near = InDomain(t, "omega_near", domain::kOmega);
  if (s.omega_near && s.omega)
    t.Fail("omega_near", "omega_near only applies to omega = \"stationary\"",
           "omega_near together with omega = \"stationary\"");
  if (auto rho = t.Number(
          "rho_deg", [](double v) { return v >= 0 && v <= 180; }, "a number in [0, 180] (degrees)"))
    s.rho = *rho * kDegree;
  if (auto sigma = InDomain(t, "sigma_deg", domain::kAngleDeg)) s.sigma = *sigma * kDegree;
  if (auto n = Direction(t, "n")) s.n = *n;
}

const std::vector<std::string_view> kChannelKeys = {"k0",  "kappa",     "gain",        "regulator",
                                                    "tau", "T",         "T1",          "eps",
                                                    "T3",  "numerator", "denominator", "filter"};

void ReadFilter(const Table& t, SelectiveFilter& f) {
  t.CheckKeys({"Q", "T4", "n0"});
  namespace domain = io::scene_domain;
  f.Q = InDomain(t, "Q", domain::kQuality).value_or(f.Q);
  f.T4 = InDomain(t, "T4", domain::kFilterTime).value_or(f.T4);
  f.n0 = InDomain(t, "n0", domain::kFilterGain).value_or(f.n0);
}

// Reads the channel keys of `t` over `c` (so [suspension.x] overrides [suspension]).
void ReadChannel(const Table& t, ChannelParameters& c) {
  namespace domain = io::scene_domain;
  c.k0 = InDomain(t, "k0", domain::kStiffness).value_or(c.k0);
  c.kappa = InDomain(t, "kappa", domain::kKappa).value_or(c.kappa);
  c.gain = InDomain(t, "gain", domain::kGain).value_or(c.gain);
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
  r.tau = InDomain(t, "tau", domain::kTimeConstant).value_or(r.tau);
  r.T = InDomain(t, "T", domain::kTimeConstant).value_or(r.T);
  r.T1 = InDomain(t, "T1", domain::kTimeConstant).value_or(r.T1);
  r.eps = InDomain(t, "eps", domain::kEps).value_or(r.eps);
  r.T3 = InDomain(t, "T3", domain::kIntegrator).value_or(r.T3);
  const std::string coefficients =
      "1 to 16 coefficients in ascending powers of p, each " + domain::kCoefficient.Allowed();
  const auto coefficients_of = [&](std::string_view key) {
    auto v = t.Numbers(key, 1, 16, coefficients);
    if (v)
      for (double x : *v)
        if (!domain::kCoefficient.Contains(x))
          t.Fail(key, "a coefficient out of range", coefficients);
    return v;
  };
  if (auto v = coefficients_of("numerator")) r.numerator = *v;
  if (auto v = coefficients_of("denominator")) {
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
  namespace domain = io::scene_domain;
  p.kinetic_moment = InDomain(t, "kinetic_moment", domain::kKineticMoment);
  p.gravity_moment = InDomain(t, "gravity_moment", domain::kMoment);
  p.suspension_term = InDomain(t, "suspension_term", domain::kSuspensionTerm);
}

// Fails at the first of `keys` ({table, key}) that the file sets, else at the last one's table.
[[noreturn]] void FailAtFirstOf(const Table& top,
                                std::initializer_list<std::pair<const char*, const char*>> keys,
                                const std::string& problem, const std::string& allowed) {
  for (const auto& [table, key] : keys)
    if (auto t = top.Subtable(table); t && t->Has(key)) t->Fail(key, problem, allowed);
  const auto& [table, key] = *(keys.end() - 1);
  if (auto t = top.Subtable(table)) t->Fail(key, problem, allowed);
  top.Fail(table, problem, allowed);
}

// The portrait's coefficients as far as they are known at parse time (io/scene_domain.h):
// L = I0·Ω from the rotor at most the upper bound of [portrait] kinetic_moment, and the gravity
// term at most kMaxGravityRatio times the inertia term: |M g e|·I0 / L² <= 1e9.
void CheckPortraitScales(const Table& top, const Scene& scene) {
  namespace domain = io::scene_domain;
  if (!scene.spin.omega && !scene.portrait.kinetic_moment) return;  // "stationary": Ω unknown
  const double I0 = scene.rotor.mean_inertia;
  const double L = scene.portrait.kinetic_moment.value_or(I0 * scene.spin.omega.value_or(0.0));
  std::ostringstream problem;
  problem.precision(6);
  if (!scene.portrait.kinetic_moment && L > domain::kKineticMoment.upper) {
    problem << "the kinetic moment L = I0·Ω = " << I0 << " kg·m² × " << *scene.spin.omega
            << " rad/s = " << L << " N·m·s is out of range";
    FailAtFirstOf(top, {{"spin", "omega"}, {"rotor", "mean_inertia"}, {"rotor", "inertia"}},
                  problem.str(),
                  "I0·Ω <= 1e+07 N·m·s (" + std::string(domain::kKineticMoment.reason) + ")");
  }
  const double mge = scene.portrait.gravity_moment.value_or(scene.rotor.mass * scene.rotor.gravity *
                                                            scene.rotor.unbalance);
  const double ratio = std::abs(mge) * I0 / (L * L);
  if (ratio <= domain::kMaxGravityRatio) return;
  problem << "the gravity term |M g e| = " << std::abs(mge) << " N·m is " << ratio
          << " times the inertia term L² / I0 = " << L * L / I0 << " N·m";
  FailAtFirstOf(top,
                {{"portrait", "kinetic_moment"},
                 {"spin", "omega"},
                 {"portrait", "gravity_moment"},
                 {"rotor", "unbalance"},
                 {"rotor", "mass"},
                 {"rotor", "gravity"},
                 {"rotor", "mean_inertia"},
                 {"rotor", "inertia"}},
                problem.str(), std::string(domain::kGravityRatioReason));
}

// Scene::positions of every table under `t` and every value in them, named as messages name
// them: "[suspension.x]", "[suspension.x] kappa".
void RecordPositions(const Table& t, Scene& scene) {
  const std::string table = "[" + t.Name() + "]";
  if (!t.Name().empty()) scene.positions[table] = t.Position();
  for (const io::TomlEntry& entry : t.Entries()) {
    if (entry.value.IsTable()) {
      if (auto sub = t.Subtable(entry.key)) RecordPositions(*sub, scene);
    } else if (!t.Name().empty()) {
      scene.positions[table + " " + entry.key] = entry.value.Position();
    }
  }
}

}  // namespace

std::string_view DefaultSceneText() { return gyrophase_scenes::default_toml(); }

Scene ParseScene(std::string_view text, const std::string& source_name,
                 std::span<const std::string> overrides, std::string_view overrides_option) {
  const io::TomlDocument document(
      text,
      {.file = source_name,
       .naming = io::KeyNaming::kTableAndKey,
       .document = "a TOML document (toml.io)",
       .raise = [](const std::string& message) { throw SceneError(message); },
       .overrides_option = std::string(overrides_option)},
      overrides);
  Scene scene;
  scene.source = source_name;
  scene.name = std::filesystem::path(source_name).filename().string();
  for (std::size_t i = 0; i < overrides.size(); ++i)
    scene.name += (i == 0 ? " with --set " : " --set ") + overrides[i];
  scene.overrides.assign(overrides.begin(), overrides.end());
  scene.sha256 =
      io::Sha256Hex(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
  const Table top = document.Root();
  for (const io::TomlEntry& entry : top.Entries())
    if (!entry.value.IsTable())
      top.FailKey(entry.key, "a top-level key outside any table",
                  "the tables [rotor], [spin], [suspension], [portrait], [sweep]");
  top.CheckKeys({"rotor", "spin", "suspension", "portrait", "sweep"});
  if (auto t = top.Subtable("rotor"))
    ReadRotor(*t, scene.rotor);
  else
    scene.rotor.mean_inertia = scene.rotor.inertia.sum() / 3.0;
  if (auto t = top.Subtable("spin")) ReadSpin(*t, scene.spin);
  if (auto t = top.Subtable("suspension")) ReadSuspension(*t, scene.suspension);
  if (auto t = top.Subtable("portrait")) ReadPortrait(*t, scene.portrait);
  CheckPortraitScales(top, scene);
  RecordPositions(top, scene);
  return scene;
}

SceneText ReadSceneText(const std::optional<std::string>& path) {
  if (!path) return {std::string(DefaultSceneText()), "default"};
  const bool standard_input = *path == "-";
  SceneText scene{{}, standard_input ? std::string(kStandardInputName) : *path};
  try {
    scene.text = standard_input
                     ? ReadStandardInput(kStandardInputName, "the scene (TOML)", kMaxSceneFileBytes)
                     : ReadInputFile(*path, "the scene file (TOML)", kMaxSceneFileBytes);
  } catch (const InputError& e) {
    throw SceneError(e.what());
  }
  return scene;
}

Scene LoadScene(const std::optional<std::string>& path, std::span<const std::string> overrides) {
  const SceneText scene = ReadSceneText(path);
  return ParseScene(scene.text, scene.source, overrides);
}

}  // namespace gyrophase

#include "fuzz/scene_generator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <sstream>
#include <vector>

namespace gyrophase::fuzz {
namespace {

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double Uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng_); }
  bool Chance(double p) { return Uniform(0.0, 1.0) < p; }
  int Index(int n) { return std::uniform_int_distribution<>(0, n - 1)(rng_); }
  // In [lo, hi]: log-uniform for lo > 0 and a span of more than a decade, uniform otherwise.
  double InRange(double lo, double hi) {
    if (lo > 0.0 && hi / lo > 10.0) return std::exp(Uniform(std::log(lo), std::log(hi)));
    if (lo < 0.0 && hi > 10.0 && Chance(0.8))  // a signed range over decades: sign × log-uniform
      return (Chance(0.5) ? -1.0 : 1.0) * std::exp(Uniform(std::log(hi * 1e-12), std::log(hi)));
    return Uniform(lo, hi);
  }

 private:
  std::mt19937_64 rng_;
};

std::string Literal(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::ostringstream out;
  out.precision(17);
  out << x;
  std::string s = out.str();
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

// A value of the wrong kind for a number key.
std::string Garbage(Draw& d) {
  static const char* kinds[] = {"\"fast\"",
                                "true",
                                "[1.0, 2.0]",
                                "nan",
                                "inf",
                                "-inf",
                                "9007199254740993",
                                "-9223372036854775808",
                                "1e308",
                                "5e-324",
                                "-0.0",
                                "{ a = 1 }",
                                "1979-05-27"};
  return kinds[d.Index(static_cast<int>(std::size(kinds)))];
}

// A number for a key whose allowed range is [lo, hi].
std::string Number(Draw& d, double lo, double hi) {
  const double u = d.Uniform(0.0, 1.0);
  if (u < 0.92) return Literal(d.InRange(lo, hi));
  if (u < 0.96) return Literal(d.Chance(0.5) ? lo : hi);
  if (u < 0.98) {  // just outside
    const double out = d.Chance(0.5) ? std::nextafter(lo, -INFINITY) : std::nextafter(hi, INFINITY);
    return Literal(d.Chance(0.5) ? out
                                 : (d.Chance(0.5) ? lo - (hi - lo) * 1e-3 - 1e-300 : hi * 1.5));
  }
  return Garbage(d);
}

std::string Vector3(Draw& d) {
  if (d.Chance(0.02)) return d.Chance(0.5) ? "[1.0, 2.0]" : "[0.0, 0.0, 0.0]";
  if (d.Chance(0.02)) return "[1e300, 1e300, 0.0]";
  if (d.Chance(0.02)) return "[1e-300, 0.0, 5e-324]";
  std::ostringstream out;
  out << "[" << Literal(d.Uniform(-1, 1)) << ", " << Literal(d.Uniform(-1, 1)) << ", "
      << Literal(d.Uniform(-1, 1)) << "]";
  return out.str();
}

// Principal moments about `scale`: generic, symmetric (A = B) or spherical.
std::array<double, 3> Moments(Draw& d, double scale) {
  std::array<double, 3> m;
  for (double& x : m) x = scale * d.Uniform(0.5, 1.0);
  if (d.Chance(0.2)) m[1] = m[0];
  if (d.Chance(0.05)) m[2] = m[1] = m[0];
  return m;
}

std::string List(const std::array<double, 3>& v) {
  return "[" + Literal(v[0]) + ", " + Literal(v[1]) + ", " + Literal(v[2]) + "]";
}

std::string TimeConstant(Draw& d) { return d.Chance(0.2) ? "0.0" : Number(d, 1e-6, 1e3); }

struct Key {
  const char* name;
  std::function<std::string(Draw&)> value;
};

void Section(Draw& d, std::ostringstream& out, const char* header, const std::vector<Key>& keys,
             double p) {
  std::ostringstream body;
  for (const Key& k : keys)
    if (d.Chance(p)) body << k.name << " = " << k.value(d) << "\n";
  if (!body.str().empty() || d.Chance(0.1)) out << header << "\n" << body.str() << "\n";
}

std::vector<Key> SuspensionKeys() {
  return {
      {"k0", [](Draw& d) { return Number(d, 1e-6, 1e9); }},
      {"kappa", [](Draw& d) { return Number(d, 0.0, 1e6); }},
      {"gain", [](Draw& d) { return Number(d, 1e-3, 1e3); }},
      {"regulator",
       [](Draw& d) {
         static const char* r[] = {"\"passive\"", "\"static\"", "\"astatic\"", "\"rational\"",
                                   "\"pid\""};
         return std::string(r[d.Index(5)]);
       }},
      {"tau", TimeConstant},
      {"T", TimeConstant},
      {"T1", TimeConstant},
      {"eps", [](Draw& d) { return Number(d, 1e-4, 0.999); }},
      {"T3", [](Draw& d) { return Number(d, 1e-3, 1e4); }},
      {"numerator",
       [](Draw& d) {
         std::ostringstream s;
         const int n = 1 + d.Index(3);
         s << "[";
         for (int i = 0; i < n; ++i) s << (i ? ", " : "") << Number(d, -1e6, 1e6);
         s << "]";
         return s.str();
       }},
      {"denominator",
       [](Draw& d) {
         std::ostringstream s;
         const int n = 1 + d.Index(4);
         s << "[";
         for (int i = 0; i < n; ++i) s << (i ? ", " : "") << Literal(d.InRange(0.01, 100.0));
         s << "]";
         return s.str();
       }},
  };
}

std::vector<Key> FilterKeys() {
  return {{"Q", [](Draw& d) { return Number(d, 0.01, 1e4); }},
          {"T4", [](Draw& d) { return Number(d, 1e-6, 1e3); }},
          {"n0", [](Draw& d) { return Number(d, 0.0, 1e6); }}};
}

}  // namespace

std::string GenerateScene(std::uint64_t seed) {
  Draw d(seed);
  std::ostringstream out;
  // [rotor] and [spin] keys depend on each other (e ≤ sqrt(I0/M), I0·Ω ≤ 1e7, omega_near only
  // with "stationary"): drawn together, so that most scenes reach the numerics.
  const double scale = d.InRange(1e-9, 1e4);
  const std::array<double, 3> moments = Moments(d, scale);
  double I0 = (moments[0] + moments[1] + moments[2]) / 3.0, M = 1.0;
  out << "[rotor]\n";
  if (d.Chance(0.7))
    out << "inertia = " << (d.Chance(0.03) ? Vector3(d) : List(moments)) << "\n";
  else
    I0 = 1.05;
  if (d.Chance(0.2)) {
    I0 = d.InRange(std::max(1e-9, I0 / 3.0), std::min(1e4, I0 * 3.0));
    out << "mean_inertia = " << (d.Chance(0.03) ? Garbage(d) : Literal(I0)) << "\n";
  }
  if (d.Chance(0.5)) {
    M = d.InRange(1e-6, 1e4);
    out << "mass = " << (d.Chance(0.03) ? Number(d, 1e-6, 1e4) : Literal(M)) << "\n";
  }
  if (d.Chance(0.7)) {
    const double radius = std::sqrt(I0 / M);
    out << "unbalance = "
        << (d.Chance(0.05) ? Number(d, 0.0, radius) : Literal(radius * d.InRange(1e-9, 0.999)))
        << "\n";
  }
  if (d.Chance(0.6)) out << "unbalance_direction = " << Vector3(d) << "\n";
  if (d.Chance(0.3)) out << "gravity = " << Number(d, 0.0, 1e3) << "\n";
  out << "\n[spin]\n";
  if (d.Chance(0.2)) {
    out << "omega = \"stationary\"\n";
    if (d.Chance(0.5)) out << "omega_near = " << Number(d, 1e-3, 1e6) << "\n";
  } else if (d.Chance(0.7)) {
    out << "omega = " << Number(d, 1e-3, std::min(1e6, 1e7 / I0)) << "\n";
  }
  if (d.Chance(0.5)) out << "rho_deg = " << Number(d, 0.0, 180.0) << "\n";
  if (d.Chance(0.3)) out << "sigma_deg = " << Number(d, -360.0, 360.0) << "\n";
  if (d.Chance(0.7)) out << "n = " << Vector3(d) << "\n";
  out << "\n";
  Section(d, out, "[suspension]", SuspensionKeys(), 0.3);
  if (d.Chance(0.4)) Section(d, out, "[suspension.filter]", FilterKeys(), 0.8);
  for (const char* axis : {"[suspension.x]", "[suspension.y]", "[suspension.z]"})
    if (d.Chance(0.15)) Section(d, out, axis, SuspensionKeys(), 0.2);
  if (d.Chance(0.5))
    Section(d, out, "[portrait]",
            {{"kinetic_moment", [](Draw& r) { return Number(r, 1e-6, 1e7); }},
             {"gravity_moment", [](Draw& r) { return Number(r, -1e9, 1e9); }},
             {"suspension_term", [](Draw& r) { return Number(r, -1e8, 1e8); }}},
            0.7);
  return out.str();
}

}  // namespace gyrophase::fuzz

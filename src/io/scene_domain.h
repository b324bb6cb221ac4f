#pragma once
// The domain of every numeric scene key: the interval a value must lie in, its unit and why.
// The bounds are physical (a rotor from a milligram MEMS rotor to a flywheel of tonnes, time
// constants from a microsecond to about an hour, ...) and narrow enough that the numerics
// (closed-loop poles, Im N1 root isolation, the portrait's orbit tracer) work everywhere inside
// with the other keys at their defaults; README.md's scene table states the same bounds and
// reasons. io/scene_file.cpp checks each key against its domain at parse time, so a value
// outside fails with the file, line, column, key and value.

#include <string>
#include <string_view>

namespace gyrophase::io {

struct KeyDomain {
  double lower = 0.0;       // least allowed value (inclusive)
  double upper = 0.0;       // largest allowed value (inclusive)
  bool zero = false;        // 0 is allowed as well (a stage that is absent, no gravity, ...)
  std::string_view unit;    // "kg", "s", "" for a pure number
  std::string_view reason;  // why these bounds, for the message and the README

  bool Contains(double v) const { return (zero && v == 0.0) || (v >= lower && v <= upper); }
  // "0 or a number in [1e-06, 1000] s (reason)", for the message's "allowed:".
  std::string Allowed() const;
};

namespace scene_domain {

inline constexpr KeyDomain kInertia{1e-9, 1e4, false, "kg·m²",
                                    "from a MEMS rotor to a flywheel of tonnes"};
inline constexpr KeyDomain kMass{1e-6, 1e4, false, "kg",
                                 "from a 1 mg MEMS rotor to a 10 t flywheel"};
inline constexpr KeyDomain kGravity{0.0, 1e3, true, "m/s²",
                                    "free fall up to a 100 g centrifuge test"};
inline constexpr KeyDomain kOmega{1e-3, 1e6, false, "rad/s",
                                  "from a slow turn (0.01 rpm) to beyond the fastest "
                                  "electrostatic rotors (about 2e4 rad/s)"};
inline constexpr KeyDomain kAngleDeg{-360.0, 360.0, false, "degrees",
                                     "at most a full turn either way"};
inline constexpr KeyDomain kStiffness{1e-6, 1e9, false, "N/m",
                                      "from a soft magnetic to a stiff electrostatic suspension"};
inline constexpr KeyDomain kKappa{0.0, 1e6, true, "",
                                  "a loop gain k1/k0 above 1e6 is not a realisable controller"};
inline constexpr KeyDomain kGain{1e-3, 1e3, false, "",
                                 "a per-axis gain mismatch of up to a factor 1000"};
inline constexpr KeyDomain kTimeConstant{1e-6, 1e3, true, "s",
                                         "0 leaves the stage out; a controller stage from 1 µs "
                                         "to about a quarter of an hour"};
inline constexpr KeyDomain kEps{1e-4, 0.999, false, "",
                                "ε of a lead stage, in (0, 1); below 1e-4 the stage's "
                                "time constants span more than the root finder resolves"};
inline constexpr KeyDomain kIntegrator{1e-3, 1e4, false, "s",
                                       "an integrator time constant from 1 ms to about 3 hours"};
inline constexpr KeyDomain kCoefficient{-1e6, 1e6, false, "",
                                        "coefficients of a rational regulator; larger ones "
                                        "are a matter of units"};
inline constexpr KeyDomain kQuality{1e-2, 1e4, false, "",
                                    "the quality factor of a realisable selective filter"};
inline constexpr KeyDomain kFilterTime{1e-6, 1e3, false, "s",
                                       "a filter tuned between 1e-3 and 1e6 rad/s"};
inline constexpr KeyDomain kFilterGain{0.0, 1e6, true, "", "a filter feedback gain, like kappa"};
inline constexpr KeyDomain kKineticMoment{
    1e-6, 1e7, false, "N·m·s",
    "beyond 1e7 the inertia term swamps the gravity term below double precision and the "
    "orbits near the saddles do not close"};
inline constexpr KeyDomain kMoment{-1e9, 1e9, false, "N·m",
                                   "M g e over the rotors and suspensions above"};
// Beyond ±1e8 N·m the suspension term of a rotor with the default inertia splitting makes the
// tangent-Hessian ratio of U2's equilibria fall below SeparatrixOptions::min_curvature_ratio
// (1e-6): the separatrices could no longer be traced.
inline constexpr KeyDomain kSuspensionTerm{
    -1e8, 1e8, false, "N·m",
    "e² Re N1; beyond 1e8 N·m it flattens U2 across d below what the separatrix tracer resolves"};

// Derived bounds, where the coefficients of U2 are known at parse time: L = I0·Ω (a numeric
// [spin] omega, no [portrait] kinetic_moment) is at most kKineticMoment.upper, and the gravity
// term |M g e| (or [portrait] gravity_moment) at most kMaxGravityRatio times L² / I0.
inline constexpr double kMaxGravityRatio = 1e9;
inline constexpr std::string_view kGravityRatioReason =
    "|M g e|·I0 / L² <= 1e9: a gravity term beyond 1e9 times the inertia term leaves the "
    "inertia splitting below double precision and the orbits near the saddles do not close";

// The unbalance e is at most the rotor's radius of gyration sqrt(I0 / M): the centre of mass
// lies inside the rotor.
inline constexpr std::string_view kUnbalanceReason =
    "e >= 0 (m) and at most the radius of gyration sqrt(I0 / M): the centre of mass lies "
    "inside the rotor";

}  // namespace scene_domain
}  // namespace gyrophase::io

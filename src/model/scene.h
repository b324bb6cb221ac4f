#pragma once
// The typed content of a scene file (assets/scenes/*.toml): the rotor, its spin and the
// direction of its kinetic moment, the suspension, and optional direct portrait coefficients.
// Plain data: src/io/scene_file.h parses TOML into it, with file positions in its errors.
// Units: SI (kg, m, s, N/m); angles in radians here (the file's *_deg keys are converted).

#include <Eigen/Core>
#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/channel.h"

namespace gyrophase {

struct RotorParameters {
  Eigen::Vector3d inertia{1.0, 1.05, 1.1};             // A, B, C about body axes x, y, z, kg·m²
  double mean_inertia = 1.05;                          // I0, kg·m²; spin Ω = L / I0
  double mass = 1.0;                                   // M, kg
  double unbalance = 0.01;                             // e = |e|, m
  Eigen::Vector3d unbalance_direction{0.0, 1.0, 0.0};  // d, unit vector in body axes
  double gravity = 9.80665;                            // g, m/s²
};

struct SpinParameters {
  // Ω in rad/s; empty means "stationary": the stable stationary speed of the spin-up analysis
  // (the one nearest omega_near when there are several).
  std::optional<double> omega = 50.0;
  std::optional<double> omega_near;
  double rho = 60.0 * 3.14159265358979323846 / 180.0;  // polar angle of L from ξ3, rad
  double sigma = 0.0;                                  // azimuth of L about ξ3, rad
  std::optional<Eigen::Vector3d> n;                    // initial direction of L in body axes
};

// [portrait]: coefficients of U2 given directly (papers and tests state portraits this way).
struct PortraitOverrides {
  std::optional<double> kinetic_moment;   // L, overrides I0·Ω
  std::optional<double> gravity_moment;   // M g e
  std::optional<double> suspension_term;  // e² Re N1(jΩ), overrides the suspension model
};

struct Scene {
  // Where the scene came from (io/scene_file.h sets all four): its name is the file name
  // ("free_body.toml"; "default" for the built-in scene; "<stdin>"), followed by
  // " with --set KEY=VALUE" per override, `source` the path as given (for messages), `sha256`
  // the SHA-256 of its source text (the file's bytes, before the overrides), for provenance;
  // `overrides` the command line's KEY=VALUE set over the file, in the order applied.
  std::string name = "default";
  std::string source = "default";
  std::string sha256;
  std::vector<std::string> overrides;
  RotorParameters rotor;
  SpinParameters spin;
  std::array<ChannelParameters, 3> suspension;  // axes ξ1, ξ2, ξ3
  PortraitOverrides portrait;
  // Where the file wrote each key, for the messages of checks made after parsing: "[spin] omega"
  // -> "scene.toml:12:9" (FILE:LINE:COLUMN of the value), and each table: "[spin]" -> where it
  // starts. Keys the file leaves out are absent (the built-in scene's are "default:LINE:COL").
  std::map<std::string, std::string, std::less<>> positions;

  // The position of `key` ("[spin] omega"), else of its table ("[spin]"), else `source`.
  std::string Where(std::string_view key) const {
    if (auto found = positions.find(key); found != positions.end()) return found->second;
    if (auto end = key.find(']'); !key.empty() && key.front() == '[' && end != key.npos)
      if (auto found = positions.find(key.substr(0, end + 1)); found != positions.end())
        return found->second;
    return source;
  }
};

}  // namespace gyrophase

#include "io/scene_domain.h"

#include <cstdio>

namespace gyrophase::io {
namespace {

std::string Shown(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

std::string KeyDomain::Allowed() const {
  std::string out = zero && lower > 0.0 ? "0 or a number in [" : "a number in [";
  out += Shown(lower) + ", " + Shown(upper) + "]";
  if (!unit.empty()) out += " " + std::string(unit);
  return out + " (" + std::string(reason) + ")";
}

}  // namespace gyrophase::io

#include "cli/validity_guard.h"

#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/command.h"
#include "cli/verbosity.h"
#include "model/error.h"

namespace gyrophase::cli {
namespace {

constexpr const char* kAxes[] = {"x", "y", "z"};

// The ratio each check is, in the paper's symbols.
const char* Formula(AveragingQuantity quantity) {
  switch (quantity) {
    case AveragingQuantity::kInertiaSplitting:
      return "inertia splitting (max − min of A, B, C)/I0";
    case AveragingQuantity::kNutationRate:
      return "nutation rate L(1/J_min − 1/J_max)/Ω";
    case AveragingQuantity::kPrecessionRate:
      return "precession rate (Mge/L)/Ω";
    case AveragingQuantity::kSpinUpRate:
      return "spin-up rate e²|Im N1(jΩ)|/(LΩ)";
    case AveragingQuantity::kSuspensionBandwidth:
      return "suspension bandwidth max|ΔW|/|W| over Ω ± ν";
  }
  return "?";
}

// `text` padded with spaces to `width` characters (UTF-8 code points, not bytes).
std::string Padded(const std::string& text, size_t width) {
  size_t characters = 0;
  for (unsigned char c : text) characters += (c & 0xC0) != 0x80;
  return text + std::string(width > characters ? width - characters : 0, ' ');
}

// "axis x is" / "axes x, z are", with the margins, for the axes of `verdict`; empty if none.
std::string AxesOf(const Validity& v, StabilityVerdict verdict) {
  std::ostringstream names, margins;
  margins << std::setprecision(6);
  int count = 0;
  for (size_t i = 0; i < 3; ++i)
    if (v.closed_loop[i].verdict == verdict) {
      names << (count ? ", " : "") << kAxes[i];
      margins << (count ? ", " : "") << v.closed_loop[i].margin;
      ++count;
    }
  if (count == 0) return "";
  return (count == 1 ? "axis " : "axes ") + names.str() + " of the suspension " +
         (count == 1 ? "is " : "are ") + std::string(ToString(verdict)) + " (closed-loop margin" +
         (count == 1 ? " " : "s ") + margins.str() + " 1/s";
}

}  // namespace

ValidityGuard::ValidityGuard(CLI::App& command, Policy policy) : policy_(policy) {
  command.add_flag("--strict", strict_,
                   "Exit with status 3 (after writing every output) when the validity checks "
                   "warn: an unstable or marginal suspension axis, an averaging check past its "
                   "bound (docs/model.md §6)");
  if (policy == Policy::kRefuseInvalid)
    command.add_flag("--allow-invalid", allow_invalid_,
                     "Integrate even when an axis of the suspension is unstable (the averaged "
                     "equations then do not describe the rotor)");
}

void ValidityGuard::Check(const Validity& validity) const {
  for (const std::string& warning : ValidityWarnings(validity))
    Warnings() << "gyrophase: warning: " << warning << "\n";
  if (policy_ != Policy::kRefuseInvalid || allow_invalid_ || validity.SuspensionHolds()) return;
  throw InputError(
      "the suspension does not hold the rotor: " + AxesOf(validity, StabilityVerdict::kUnstable) +
      "), so the averaged equations do not apply; --allow-invalid integrates them "
      "anyway");
}

void ValidityGuard::Finish(const Validity& validity) const {
  if (strict_ && !validity.AllOk()) throw ExitStatus(3);
}

std::vector<std::string> ValidityWarnings(const Validity& v) {
  std::vector<std::string> warnings;
  if (v.suspension_used) {
    if (const std::string axes = AxesOf(v, StabilityVerdict::kUnstable); !axes.empty())
      warnings.push_back(axes +
                         ": a pole in the right half-plane): the suspension does not hold the "
                         "rotor, so the stationary speeds and the averaged motion do not apply");
    if (const std::string axes = AxesOf(v, StabilityVerdict::kMarginal); !axes.empty())
      warnings.push_back(axes +
                         ": poles on the imaginary axis): the free oscillation never decays, "
                         "and the averaged motion is only the forced response");
  }
  for (const AveragingCheck& c : v.checks) {
    if (c.ok) continue;
    std::ostringstream w;
    w << std::setprecision(6) << "averaging check " << ToString(c.quantity) << ": "
      << Formula(c.quantity) << " = " << c.value << " exceeds its bound " << c.bound
      << " at Ω = " << *v.omega
      << " rad/s: the averaged equations' error is of this order (docs/model.md §6)";
    warnings.push_back(w.str());
  }
  return warnings;
}

std::string ValidityHeader(const Validity& validity) {
  std::string header;
  for (const std::string& warning : ValidityWarnings(validity))
    header += "WARNING: " + warning + "\n";
  return header.empty() ? header : header + "\n";
}

std::string ValidityReport(const Validity& v) {
  std::ostringstream out;
  out << std::setprecision(6) << "Validity (docs/model.md §6): ";
  if (!v.suspension_used)
    out << "the suspension is not used ([portrait] suspension_term)\n";
  else if (!v.SuspensionHolds())
    out << "INVALID, the suspension does not hold the rotor\n";
  else
    out << "the suspension holds the rotor\n";
  if (v.suspension_used)
    for (size_t i = 0; i < 3; ++i)
      out << "  " << kAxes[i] << ": " << ToString(v.closed_loop[i].verdict) << ", margin "
          << v.closed_loop[i].margin << " 1/s\n";
  if (!v.omega) {
    out << "  averaging checks: not made (no spin speed: omega = \"stationary\" has no stable "
           "stationary speed)\n";
    return out.str();
  }
  out << "  averaging checks at Ω = " << *v.omega << " rad/s (value, bound):\n";
  for (const AveragingCheck& c : v.checks) {
    out << "    " << Padded(Formula(c.quantity), 62) << " " << std::setw(12) << c.value << "  "
        << c.bound << (c.ok ? "  ok" : "  EXCEEDED");
    if (c.quantity == AveragingQuantity::kSuspensionBandwidth && v.modulation_rate)
      out << "  (ν = " << *v.modulation_rate << " rad/s)";
    out << "\n";
  }
  return out.str();
}

}  // namespace gyrophase::cli

#pragma once
// The values a parameter study gives one scene key (gyrophase sweep --vary KEY=SPEC, or an
// entry "KEY=SPEC" of a [sweep] table's vary list). SPEC is one of
//   start:stop:count        count values from start to stop, evenly spaced (both included)
//   start:stop:count:log    the same, evenly spaced in log(value) (start, stop > 0)
//   [a, b, c]               a TOML array: exactly these values, in this order (numbers,
//                           strings, arrays: any TOML value the key takes)
// count is 1..kMaxAxisValues (1: start alone, which must then equal stop). The endpoints are
// exactly start and stop; the values in between are start + (stop − start)·i/(count − 1)
// (in log space for :log), rounded to 15 significant digits (0.01:0.03:5 gives 0.02, as a user
// writes it, rather than 0.019999999999999997). KEY is a dotted scene key (suspension.filter.T4), checked by the
// scene reader when the points are read; a key of the [sweep] table itself is refused here.
// Malformed SPECs are InputErrors naming the origin ("--vary" or FILE:LINE), KEY, SPEC and
// what is allowed.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gyrophase::io {
class TomlValue;
}

namespace gyrophase::sweep {

inline constexpr std::size_t kMaxAxisValues = 1'000'000;

// One value of a key: its TOML text (set over the scene as KEY=toml) and, when it is a number,
// the number (CSV/JSON cells, plots, refinement).
struct SweepValue {
  std::string toml;
  std::optional<double> number;
};

// A TOML value as a sweep value: a number as ShortestDecimal, an array of numbers (to any
// depth) as [a, b, c] with ShortestDecimal elements, anything else as TomlValue::Shown.
SweepValue SweepValueOf(const io::TomlValue& value);

enum class AxisSpacing { kLinear, kLog, kList };

struct SweepAxis {
  std::string key;
  std::string spec;  // as given (provenance, messages)
  AxisSpacing spacing = AxisSpacing::kList;
  std::vector<SweepValue> values;
};

// Parses "KEY=SPEC"; `origin` names where it was written in messages.
SweepAxis ParseVary(std::string_view text, std::string_view origin);

// A number as the shortest decimal that reads back as the same double ("0.021", "1e-05",
// "3"); "inf", "-inf", "nan" for the non-finite. A finite one is also a TOML literal (an
// integral value reads as a TOML integer, which every number key takes).
std::string ShortestDecimal(double value);

}  // namespace gyrophase::sweep

#include "sweep/sweep_axis.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "io/toml_reader.h"
#include "io/trajectory_output.h"
#include "model/error.h"

namespace gyrophase::sweep {
namespace {

constexpr std::string_view kAllowedSpec =
    "KEY=start:stop:count, KEY=start:stop:count:log (start, stop > 0) or KEY=[a, b, c] (a TOML "
    "array), count 1..1000000";

[[noreturn]] void Fail(std::string_view origin, std::string_view text, const std::string& problem) {
  throw InputError(std::string(origin) + " " + std::string(text) + ": " + problem +
                   "; allowed: " + std::string(kAllowedSpec));
}

std::optional<double> ParseNumber(std::string_view text) {
  // TOML's number syntax is the reader's: one value "v = text" parsed as a document.
  try {
    const io::TomlDocument document("v = " + std::string(text), {.file = "spec"});
    const auto value = document.Root().Find("v");
    if (!value || !value->IsNumber()) return std::nullopt;
    return value->Number();
  } catch (const InputError&) {
    return std::nullopt;
  }
}

std::vector<std::string_view> SplitColons(std::string_view text) {
  std::vector<std::string_view> parts;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t colon = text.find(':', begin);
    parts.push_back(text.substr(begin, colon == std::string_view::npos ? colon : colon - begin));
    if (colon == std::string_view::npos) return parts;
    begin = colon + 1;
  }
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::string ValueText(const io::TomlValue& value) {
  if (value.IsNumber()) return ShortestDecimal(*value.Number());
  if (!value.IsArray()) return value.Shown();
  std::string text = "[";
  const std::vector<io::TomlValue> elements = value.Elements();
  for (std::size_t i = 0; i < elements.size(); ++i)
    text += (i ? ", " : "") + ValueText(elements[i]);
  return text + "]";
}

}  // namespace

SweepValue SweepValueOf(const io::TomlValue& value) {
  SweepValue v;
  if (value.IsNumber()) v.number = value.Number();
  v.toml = ValueText(value);
  return v;
}

std::string ShortestDecimal(double value) {
  if (std::isnan(value)) return "nan";  // not to_chars' "-nan" for a negative NaN
  std::string out;
  AppendShortest(out, value);  // io/trajectory_output.h: to_chars' shortest round trip
  return out;
}

SweepAxis ParseVary(std::string_view text, std::string_view origin) {
  const std::size_t equals = text.find('=');
  if (equals == std::string_view::npos) Fail(origin, text, "no '='");
  SweepAxis axis;
  axis.key = std::string(Trim(text.substr(0, equals)));
  axis.spec = std::string(Trim(text.substr(equals + 1)));
  if (axis.key.empty()) Fail(origin, text, "no KEY before '='");
  if (axis.key == "sweep" || axis.key.rfind("sweep.", 0) == 0)
    Fail(origin, text, "the [sweep] table describes the study and is not a scene key");
  if (axis.spec.empty()) Fail(origin, text, "no SPEC after '='");

  if (axis.spec.front() == '[') {
    axis.spacing = AxisSpacing::kList;
    std::optional<io::TomlDocument> document;
    try {
      document.emplace("v = " + axis.spec, io::TomlReading{.file = "spec"});
    } catch (const InputError&) {
      Fail(origin, text, "SPEC is not one TOML array");
    }
    const auto value = document->Root().Find("v");
    if (!value || !value->IsArray()) Fail(origin, text, "SPEC is not one TOML array");
    const std::vector<io::TomlValue> elements = value->Elements();
    if (elements.empty()) Fail(origin, text, "an empty list");
    if (elements.size() > kMaxAxisValues) Fail(origin, text, "more than 1000000 values");
    for (const io::TomlValue& e : elements) {
      SweepValue v = SweepValueOf(e);
      if (v.toml.find("…") != std::string::npos)
        Fail(origin, text, "an element longer than 80 characters");
      axis.values.push_back(std::move(v));
    }
    return axis;
  }

  const std::vector<std::string_view> parts = SplitColons(axis.spec);
  if (parts.size() != 3 && parts.size() != 4)
    Fail(origin, text, "SPEC is neither start:stop:count[:log] nor a [list]");
  const std::optional<double> start = ParseNumber(Trim(parts[0]));
  const std::optional<double> stop = ParseNumber(Trim(parts[1]));
  if (!start || !std::isfinite(*start)) Fail(origin, text, "start is not a finite number");
  if (!stop || !std::isfinite(*stop)) Fail(origin, text, "stop is not a finite number");
  const std::string_view count_text = Trim(parts[2]);
  std::size_t count = 0;
  const auto parsed =
      std::from_chars(count_text.data(), count_text.data() + count_text.size(), count);
  if (parsed.ec != std::errc() || parsed.ptr != count_text.data() + count_text.size() ||
      count < 1 || count > kMaxAxisValues)
    Fail(origin, text, "count is not an integer in 1..1000000");
  axis.spacing = AxisSpacing::kLinear;
  if (parts.size() == 4) {
    if (Trim(parts[3]) != "log") Fail(origin, text, "the fourth part is not 'log'");
    if (!(*start > 0.0) || !(*stop > 0.0)) Fail(origin, text, "a log range needs start, stop > 0");
    axis.spacing = AxisSpacing::kLog;
  }
  if (count == 1 && *start != *stop) Fail(origin, text, "count 1 with start != stop");
  if (count > 1 && *start == *stop) Fail(origin, text, "start == stop with count > 1");
  axis.values.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    double x = *start;
    if (i + 1 == count) {
      x = *stop;
    } else if (i > 0) {
      const double f = static_cast<double>(i) / static_cast<double>(count - 1);
      x = axis.spacing == AxisSpacing::kLog
              ? std::exp(std::log(*start) + (std::log(*stop) - std::log(*start)) * f)
              : *start + (*stop - *start) * f;
    }
    // The 15-digit decimal nearest the value (within 5e-16 of it): 0.01:0.03:5 gives 0.02 as
    // the user would write it, not 0.019999999999999997.
    char digits[32];
    std::snprintf(digits, sizeof digits, "%.15g", x);
    x = std::strtod(digits, nullptr);
    axis.values.push_back({ShortestDecimal(x), x});
  }
  return axis;
}

}  // namespace gyrophase::sweep

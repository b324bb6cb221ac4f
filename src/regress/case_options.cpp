#include "regress/case_options.h"

#include <sstream>

#include "model/error.h"

namespace gyrophase::regress {
namespace {

std::string Shown(const OptionValue& value) {
  std::ostringstream s;
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>)
          s << '"' << v << '"';
        else if constexpr (std::is_same_v<T, bool>)
          s << (v ? "true" : "false");
        else
          s << v;
      },
      value);
  return s.str();
}

[[noreturn]] void Fail(const Case& c, const std::string& key, const std::string& problem,
                       const std::string& allowed) {
  std::string message = c.where + ": case '" + c.name + "' option " + key;
  if (auto it = c.options.find(key); it != c.options.end()) message += " = " + Shown(it->second);
  throw InputError(message + ": " + problem + "; allowed: " + allowed);
}

template <typename T>
const T* Get(const Case& c, const std::string& key, const char* type, const std::string& allowed) {
  auto it = c.options.find(key);
  if (it == c.options.end()) return nullptr;
  const T* value = std::get_if<T>(&it->second);
  if (value == nullptr) Fail(c, key, std::string("not ") + type, allowed);
  return value;
}

}  // namespace

void RequireKnownOptions(const Case& c, std::initializer_list<std::string_view> allowed) {
  for (const auto& [key, value] : c.options) {
    bool known = false;
    for (auto a : allowed) known = known || a == key;
    if (known) continue;
    std::string list;
    for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    Fail(c, key, "unknown option for a case of kind " + c.kind, list.empty() ? "none" : list);
  }
}

std::string StringOption(const Case& c, const std::string& key, const std::string& fallback) {
  const auto* v = Get<std::string>(c, key, "a string", "a string");
  return v ? *v : fallback;
}

std::int64_t IntegerOption(const Case& c, const std::string& key, std::int64_t fallback,
                           std::int64_t minimum, std::int64_t maximum) {
  const std::string allowed =
      "an integer " + std::to_string(minimum) + ".." + std::to_string(maximum);
  const auto* v = Get<std::int64_t>(c, key, "an integer", allowed);
  if (v == nullptr) return fallback;
  if (*v < minimum || *v > maximum) Fail(c, key, "out of range", allowed);
  return *v;
}

double NumberOption(const Case& c, const std::string& key, double fallback) {
  auto it = c.options.find(key);
  if (it == c.options.end()) return fallback;
  if (const auto* i = std::get_if<std::int64_t>(&it->second)) return static_cast<double>(*i);
  if (const auto* d = std::get_if<double>(&it->second)) return *d;
  Fail(c, key, "not a number", "a number");
}

bool BooleanOption(const Case& c, const std::string& key, bool fallback) {
  const auto* v = Get<bool>(c, key, "a boolean", "true or false");
  return v ? *v : fallback;
}

}  // namespace gyrophase::regress

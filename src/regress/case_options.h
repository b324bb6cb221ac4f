#pragma once
// Typed access to a case's options (manifest.h), for case renderers. Every failure throws
// InputError naming the manifest position of the case, the option, its value and what is
// allowed, e.g. "set.toml:12:1: case 'spin' option frame = "x": not an integer; allowed: …".

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include "regress/manifest.h"

namespace gyrophase::regress {

// Throws for an option not in `allowed`.
void RequireKnownOptions(const Case& c, std::initializer_list<std::string_view> allowed);

std::string StringOption(const Case& c, const std::string& key, const std::string& fallback);
// Integers only, in [minimum, maximum].
std::int64_t IntegerOption(const Case& c, const std::string& key, std::int64_t fallback,
                           std::int64_t minimum, std::int64_t maximum);
// Integers are accepted as numbers too.
double NumberOption(const Case& c, const std::string& key, double fallback);
bool BooleanOption(const Case& c, const std::string& key, bool fallback);

}  // namespace gyrophase::regress

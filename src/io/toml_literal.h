#pragma once
// TOML literals as gyrophase writes them, in files (FormatManifest) and in messages (the key
// names and values of toml_reader.h): strings as basic strings, keys bare when they can be.

#include <string>
#include <string_view>

namespace gyrophase::io {

// A basic string: "…" with \" \\ \n \t escaped, other control characters as \uXXXX, everything
// else (UTF-8 included) as it is.
std::string TomlString(std::string_view text);

// A key: bare when it is non-empty and only [A-Za-z0-9_-], else TomlString(key).
std::string TomlKey(std::string_view key);

}  // namespace gyrophase::io

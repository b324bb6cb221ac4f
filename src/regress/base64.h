#pragma once
// Base64 (RFC 4648, standard alphabet, with '=' padding), for data: URIs in HTML reports.

#include <cstdint>
#include <span>
#include <string>

namespace gyrophase::regress {

std::string Base64(std::span<const std::uint8_t> bytes);

}  // namespace gyrophase::regress

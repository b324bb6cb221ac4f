#pragma once
// Generated scene files for the property test: every key of README.md's table, each present
// with some probability, its value drawn (deterministically from a seed) mostly inside the
// key's allowed range (log-uniform where the range spans decades), sometimes at an end of the
// range, just outside it, or of the wrong kind (a string, a non-finite float, an integer beyond
// 2^53, an array of the wrong length).

#include <cstdint>
#include <string>

namespace gyrophase::fuzz {

std::string GenerateScene(std::uint64_t seed);

}  // namespace gyrophase::fuzz

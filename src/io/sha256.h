#pragma once
// SHA-256 digests (OpenSSL libcrypto, EVP interface), as 64 lower-case hex digits.
//
// Failure: std::runtime_error if libcrypto cannot compute the digest (an internal failure);
// Sha256OfFile throws InputError naming the file when it cannot be read.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace gyrophase::io {

// Incremental digest: Update() any number of times, then Finish() once.
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  void Update(std::span<const std::uint8_t> bytes);
  void Update(std::string_view text);
  // The digest of everything passed to Update(), as 64 hex digits.
  std::string Finish();

 private:
  void* context_;  // EVP_MD_CTX*
};

std::string Sha256Hex(std::span<const std::uint8_t> bytes);
std::string Sha256OfFile(const std::filesystem::path& path);

}  // namespace gyrophase::io

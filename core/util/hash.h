// SHA-256 for content addressing (stage keys, artifact contents, job hashes). OpenSSL's libcrypto
// computes it (SHA-NI where the CPU has it: 1.9 GB/s here, against 317 MB/s idle for the portable
// implementation this replaced; every cache read of a 386 MB full-profile distance matrix is
// hashed, see docs/chapter3.md).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace hribench {

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  Sha256& Update(const void* data, size_t n);
  Sha256& Update(std::string_view s) { return Update(s.data(), s.size()); }
  // Finishes and returns the 32-byte digest; the object must not be updated afterwards.
  std::array<uint8_t, 32> Digest();
  // Lower-case hex of Digest().
  std::string HexDigest();

 private:
  void* ctx_;  // EVP_MD_CTX (OpenSSL stays inside hash.cpp)
};

// Hex SHA-256 of a string.
std::string Sha256Hex(std::string_view data);
// Hex SHA-256 of a file's bytes; throws hribench::Error naming the file when it cannot be read.
std::string Sha256File(const std::string& path);
// First 8 bytes of a hex digest as an integer (for seeds derived from hashes).
uint64_t HexPrefixToU64(std::string_view hex);

}  // namespace hribench

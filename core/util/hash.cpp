#include "core/util/hash.h"

#include <openssl/evp.h>

#include <cstring>
#include <fstream>

#include "core/util/error.h"
#include "core/util/read_observer.h"

namespace hribench {
namespace {
EVP_MD_CTX* Ctx(void* p) { return static_cast<EVP_MD_CTX*>(p); }
}  // namespace

Sha256::Sha256() : ctx_(EVP_MD_CTX_new()) {
  HRIBENCH_CHECK_MSG(ctx_ != nullptr && EVP_DigestInit_ex(Ctx(ctx_), EVP_sha256(), nullptr) == 1,
                     "OpenSSL: cannot initialise SHA-256");
}

Sha256::~Sha256() { EVP_MD_CTX_free(Ctx(ctx_)); }

Sha256& Sha256::Update(const void* data, size_t n) {
  if (n > 0)
    HRIBENCH_CHECK_MSG(EVP_DigestUpdate(Ctx(ctx_), data, n) == 1, "OpenSSL: SHA-256 update failed");
  return *this;
}

std::array<uint8_t, 32> Sha256::Digest() {
  std::array<uint8_t, 32> out{};
  unsigned int len = 0;
  HRIBENCH_CHECK_MSG(EVP_DigestFinal_ex(Ctx(ctx_), out.data(), &len) == 1 && len == out.size(),
                     "OpenSSL: SHA-256 final failed");
  return out;
}

std::string Sha256::HexDigest() {
  static const char* kHex = "0123456789abcdef";
  std::string s;
  for (uint8_t b : Digest()) {
    s.push_back(kHex[b >> 4]);
    s.push_back(kHex[b & 15]);
  }
  return s;
}

std::string Sha256Hex(std::string_view data) { return Sha256().Update(data).HexDigest(); }

std::string Sha256File(const std::string& path) {
  FileStat id;
  const bool have_id = StatFile(path, &id);  // before the bytes, as ReadFile does
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open file for hashing");
  Sha256 h;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof(buf));
    h.Update(buf, static_cast<size_t>(in.gcount()));
  }
  std::string hex = h.HexDigest();
  if (ReadObserver* obs = CurrentReadObserver(); obs && have_id) obs->OnRead(path, id, {}, &hex);
  return hex;
}

uint64_t HexPrefixToU64(std::string_view hex) {
  uint64_t v = 0;
  for (size_t i = 0; i < 16 && i < hex.size(); ++i) {
    const char c = hex[i];
    const uint64_t d = (c >= '0' && c <= '9') ? c - '0' : (c >= 'a' && c <= 'f') ? c - 'a' + 10 : 0;
    v = (v << 4) | d;
  }
  return v;
}

}  // namespace hribench

#include <demir/distributed/hello_proof.hpp>

#include <sodium.h>

#include <stdexcept>

namespace demir::distributed {

namespace {

const unsigned char* bytes(std::string_view s) { return reinterpret_cast<const unsigned char*>(s.data()); }

void init() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium failed to initialise");
}

}  // namespace

std::string make_nonce() {
  init();
  std::string n(kNonceBytes, '\0');
  randombytes_buf(n.data(), n.size());
  return n;
}

std::string hello_proof(std::string_view key, std::string_view nonce, std::string_view robot) {
  init();
  if (key.size() < crypto_generichash_KEYBYTES_MIN || key.size() > crypto_generichash_KEYBYTES_MAX)
    throw std::logic_error("hello_proof: the key must be a config digest");
  // A domain label, so that this MAC is never valid for another use of the same key.
  static constexpr char kLabel[] = "demir-join-v2";
  crypto_generichash_state st;
  crypto_generichash_init(&st, bytes(key), key.size(), kProofBytes);
  crypto_generichash_update(&st, reinterpret_cast<const unsigned char*>(kLabel), sizeof kLabel);  // with its 0
  crypto_generichash_update(&st, bytes(nonce), nonce.size());
  crypto_generichash_update(&st, bytes(robot), robot.size());
  std::string mac(kProofBytes, '\0');
  crypto_generichash_final(&st, reinterpret_cast<unsigned char*>(mac.data()), mac.size());
  return mac;
}

bool proof_matches(std::string_view mac, std::string_view key, std::string_view nonce, std::string_view robot) {
  if (mac.size() != kProofBytes) return false;
  const std::string want = hello_proof(key, nonce, robot);
  return sodium_memcmp(mac.data(), want.data(), kProofBytes) == 0;
}

}  // namespace demir::distributed

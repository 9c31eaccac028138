#pragma once
// CURVE keys (ZeroMQ's CurveZMQ, Curve25519): 32 bytes, stored in files as 40 Z85 characters.
// A principal (the world, or a robot) has `<id>.key` (secret, mode 0600) and `<id>.pub`.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>

namespace demir::distributed {

struct CurveKey {
  std::array<std::uint8_t, 32> bytes{};
  [[nodiscard]] std::string z85() const;  // 40 characters
  // The raw 32 bytes as a string: the map key of a public-key set, and the ZAP credential.
  [[nodiscard]] std::string binary() const { return {bytes.begin(), bytes.end()}; }
  friend bool operator==(const CurveKey&, const CurveKey&) = default;
};

struct CurveKeyPair {
  CurveKey public_key;
  CurveKey secret_key;
};

// True when this libzmq was built with CURVE (libsodium); everything below needs it.
[[nodiscard]] bool curve_available();

// A fresh key pair from the system's randomness (zmq_curve_keypair). Throws std::runtime_error
// when CURVE is not available.
[[nodiscard]] CurveKeyPair generate_curve_keypair();
// The public half of a secret key (zmq_curve_public).
[[nodiscard]] CurveKey public_of(const CurveKey& secret);

// Decodes 40 Z85 characters (one trailing newline, or CRLF, is allowed). Throws InputError
// "WHERE: expected a 40-character Z85 CURVE key, ..." naming what was found.
[[nodiscard]] CurveKey parse_curve_key(const std::string& text, const std::string& where);
// Reads and decodes a key file. Throws InputError "FILE: ..." when it cannot be read or is not a key.
[[nodiscard]] CurveKey load_curve_key(const std::filesystem::path& file);

// Writes DIR/ID.key (secret, created with mode 0600 from the start, so it is never readable by
// others) and DIR/ID.pub. Refuses (InputError) to overwrite either file unless `force`.
void write_curve_keypair(const std::filesystem::path& dir, const std::string& id, const CurveKeyPair& pair,
                         bool force);

}  // namespace demir::distributed

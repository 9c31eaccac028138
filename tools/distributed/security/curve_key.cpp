// CURVE keys: generation, Z85 files, and the checks that make a bad key file a clear error.
#include "security/curve_key.hpp"

#include <demir/core/error.hpp>

#include <zmq.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace demir::distributed {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kZ85Length = 40;
constexpr std::string_view kZ85Alphabet =
    "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ.-:+=^!/*?&<>()[]{}@%$#";
// A key file is 41 bytes; anything much larger is not a key and is not read whole.
constexpr std::size_t kMaxKeyFile = 4096;

void require_curve() {
  if (!curve_available())
    throw std::runtime_error("this libzmq was built without CURVE support (libsodium); CURVE security is unavailable");
}

std::string printable(char c) {
  if (c >= 0x21 && c <= 0x7e) return std::string("'") + c + "'";
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", static_cast<unsigned char>(c));
  return buf;
}

void write_file(const fs::path& path, const std::string& text, mode_t mode, bool force) {
  const int flags = O_WRONLY | O_CREAT | (force ? O_TRUNC : O_EXCL) | O_CLOEXEC;
  const int fd = ::open(path.c_str(), flags, mode);
  if (fd < 0) throw InputError(path.string() + ": cannot write: " + std::strerror(errno));
  // An overwritten file keeps its old mode otherwise: a secret must end up 0600 whatever it was.
  bool ok = ::fchmod(fd, mode) == 0;
  ok = ok && ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  const int err = errno;
  ok = (::close(fd) == 0) && ok;
  if (!ok) throw InputError(path.string() + ": cannot write: " + std::strerror(err));
}

}  // namespace

std::string CurveKey::z85() const {
  char out[kZ85Length + 1];
  zmq_z85_encode(out, bytes.data(), bytes.size());
  return {out, kZ85Length};
}

bool curve_available() { return zmq_has("curve") != 0; }

CurveKeyPair generate_curve_keypair() {
  require_curve();
  char pub[kZ85Length + 1];
  char sec[kZ85Length + 1];
  if (zmq_curve_keypair(pub, sec) != 0)
    throw std::runtime_error(std::string("zmq_curve_keypair failed: ") + zmq_strerror(zmq_errno()));
  return {parse_curve_key(pub, "generated public key"), parse_curve_key(sec, "generated secret key")};
}

CurveKey public_of(const CurveKey& secret) {
  require_curve();
  char pub[kZ85Length + 1];
  const std::string sec = secret.z85();
  if (zmq_curve_public(pub, sec.c_str()) != 0)
    throw std::runtime_error(std::string("zmq_curve_public failed: ") + zmq_strerror(zmq_errno()));
  return parse_curve_key(pub, "derived public key");
}

CurveKey parse_curve_key(const std::string& text, const std::string& where) {
  std::string t = text;
  if (t.ends_with('\n')) t.pop_back();
  if (t.ends_with('\r')) t.pop_back();
  const std::string expected = where + ": expected a 40-character Z85 CURVE key";
  if (t.size() != kZ85Length)
    throw InputError(expected + ", found " + std::to_string(t.size()) + " characters" +
                     (t.find('\n') != std::string::npos ? " on several lines" : ""));
  for (std::size_t i = 0; i < t.size(); ++i)
    if (kZ85Alphabet.find(t[i]) == std::string_view::npos)
      throw InputError(expected + ", found " + printable(t[i]) + " at character " + std::to_string(i + 1) +
                       ", which is not Z85");
  CurveKey key;
  if (zmq_z85_decode(key.bytes.data(), t.c_str()) == nullptr)
    throw InputError(expected + ", found characters that do not decode (a 5-character group above 2^32)");
  return key;
}

CurveKey load_curve_key(const fs::path& file) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw InputError(file.string() + ": cannot read a key: is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read a key: " + std::strerror(errno));
  std::string text(kMaxKeyFile + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxKeyFile)
    throw InputError(file.string() + ": expected a 40-character Z85 CURVE key, found a file over " +
                     std::to_string(kMaxKeyFile) + " bytes");
  return parse_curve_key(text, file.string());
}

void write_curve_keypair(const fs::path& dir, const std::string& id, const CurveKeyPair& pair, bool force) {
  const fs::path sec = dir / (id + ".key");
  const fs::path pub = dir / (id + ".pub");
  // Both are checked before either is written, so a refusal never leaves half a pair.
  if (!force)
    for (const auto& p : {sec, pub}) {
      std::error_code ec;
      if (fs::exists(fs::symlink_status(p, ec)))
        throw InputError(p.string() + ": already exists; not overwritten (use --force to replace the key pair)");
    }
  write_file(sec, pair.secret_key.z85() + "\n", 0600, force);
  write_file(pub, pair.public_key.z85() + "\n", 0644, force);
}

}  // namespace demir::distributed

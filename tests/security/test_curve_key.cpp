// CURVE key files: generation, modes, no silent overwrite, and every bad file refused clearly.
#include "security/curve_key.hpp"
#include "security/key_files.hpp"
#include "temp_dir.hpp"

#include <demir/core/error.hpp>

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <functional>
#include <set>

namespace {

namespace fs = std::filesystem;
using demir::distributed::CurveKey;
using demir::distributed::load_curve_key;
using demir::test::TempDir;

#define REQUIRE_CURVE() \
  if (!demir::distributed::curve_available()) GTEST_SKIP() << "libzmq built without CURVE (libsodium)"

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

unsigned mode_of(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::stat(p.c_str(), &st), 0);
  return st.st_mode & 0777;
}

// The message of the InputError `f` throws ("" when it throws none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const demir::InputError& e) {
    return e.what();
  }
  return "";
}

// A valid key from the ZeroMQ reference (RFC 32's test vector), so these tests need no CURVE.
const std::string kZ85 = "rq:rM>}U?@Lns47E1%kR.o@n%FcmmsL/@{H8]yf7";

TEST(CurveKey, Z85RoundTripsThroughTheBytes) {
  const CurveKey k = demir::distributed::parse_curve_key(kZ85, "test");
  EXPECT_EQ(k.z85(), kZ85);
  EXPECT_EQ(k.binary().size(), 32u);
}

TEST(CurveKey, GeneratedPairIsWrittenAndLoadsBack) {
  REQUIRE_CURVE();
  TempDir dir;
  const auto pair = demir::distributed::generate_curve_keypair();
  demir::distributed::write_curve_keypair(dir.path(), "r1", pair, false);
  EXPECT_EQ(mode_of(dir / "r1.key"), 0600u);
  EXPECT_EQ(read(dir / "r1.key"), pair.secret_key.z85() + "\n");
  EXPECT_EQ(read(dir / "r1.pub"), pair.public_key.z85() + "\n");
  EXPECT_EQ(load_curve_key(dir / "r1.key"), pair.secret_key);
  EXPECT_EQ(load_curve_key(dir / "r1.pub"), pair.public_key);
  EXPECT_EQ(demir::distributed::public_of(pair.secret_key), pair.public_key);
  EXPECT_NE(demir::distributed::generate_curve_keypair().secret_key, pair.secret_key);
}

TEST(CurveKey, ExistingFilesAreNotOverwrittenUnlessForced) {
  REQUIRE_CURVE();
  TempDir dir;
  write(dir / "r1.pub", "keep me\n");
  const auto pair = demir::distributed::generate_curve_keypair();
  const std::string msg = error_of([&] { demir::distributed::write_curve_keypair(dir.path(), "r1", pair, false); });
  EXPECT_NE(msg.find("r1.pub: already exists; not overwritten (use --force"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(dir / "r1.key")) << "half a pair was written";
  EXPECT_EQ(read(dir / "r1.pub"), "keep me\n");

  // Forced over a world-readable secret: the secret ends up 0600 all the same.
  write(dir / "r1.key", "old\n");
  fs::permissions(dir / "r1.key", fs::perms(0644));
  demir::distributed::write_curve_keypair(dir.path(), "r1", pair, true);
  EXPECT_EQ(mode_of(dir / "r1.key"), 0600u);
  EXPECT_EQ(load_curve_key(dir / "r1.key"), pair.secret_key);
  EXPECT_EQ(load_curve_key(dir / "r1.pub"), pair.public_key);
}

TEST(CurveKey, TrailingNewlineOrCrlfIsAccepted) {
  TempDir dir;
  write(dir / "a.pub", kZ85 + "\r\n");
  EXPECT_EQ(load_curve_key(dir / "a.pub").z85(), kZ85);
  write(dir / "b.pub", kZ85);
  EXPECT_EQ(load_curve_key(dir / "b.pub").z85(), kZ85);
}

TEST(CurveKey, BadFilesAreRefusedNamingTheFileAndTheProblem) {
  TempDir dir;
  const auto refused = [&](const std::string& name, const std::string& content) {
    write(dir / name, content);
    return error_of([&] { (void)load_curve_key(dir / name); });
  };
  const std::string expected = ": expected a 40-character Z85 CURVE key, found ";
  std::string msg = refused("short.pub", "abc\n");
  EXPECT_NE(msg.find((dir / "short.pub").string() + expected + "3 characters"), std::string::npos) << msg;
  msg = refused("empty.pub", "");
  EXPECT_NE(msg.find(expected + "0 characters"), std::string::npos) << msg;
  msg = refused("two.pub", kZ85 + "\n" + kZ85 + "\n");
  EXPECT_NE(msg.find(expected + "81 characters on several lines"), std::string::npos) << msg;
  msg = refused("space.pub", std::string(kZ85).replace(5, 1, " ") + "\n");
  EXPECT_NE(msg.find(expected + "0x20 at character 6, which is not Z85"), std::string::npos) << msg;
  msg = refused("quote.pub", std::string(kZ85).replace(0, 1, "\"") + "\n");
  EXPECT_NE(msg.find(expected + "'\"' at character 1, which is not Z85"), std::string::npos) << msg;
  // '#' is the largest Z85 digit: "#####" is 85^5 - 1, above 2^32.
  msg = refused("overflow.pub", "#####" + kZ85.substr(5));
  EXPECT_NE(msg.find(expected + "characters that do not decode"), std::string::npos) << msg;
  msg = refused("big.pub", std::string(100000, 'a'));
  EXPECT_NE(msg.find(expected + "a file over 4096 bytes"), std::string::npos) << msg;

  msg = error_of([&] { (void)load_curve_key(dir / "missing.pub"); });
  EXPECT_NE(msg.find((dir / "missing.pub").string() + ": cannot read a key: No such file or directory"), std::string::npos) << msg;
  msg = error_of([&] { (void)load_curve_key(dir.path()); });
  EXPECT_NE(msg.find(": cannot read a key: is a directory"), std::string::npos) << msg;
}

}  // namespace

namespace {

using demir::distributed::generate_key_files;

std::string all_errors(const std::function<void()>& f) {
  try {
    f();
  } catch (const demir::InputErrors& e) {
    std::string out;
    for (const auto& x : e.errors()) out += std::string(x.what()) + "\n";
    return out;
  }
  return "";
}

TEST(KeyFiles, OnePairPerPrincipalInANewPrivateFolder) {
  REQUIRE_CURVE();
  TempDir tmp;
  const fs::path dir = tmp / "keys";
  const auto written = generate_key_files(dir, {"world", "r1", "r2"}, false);
  ASSERT_EQ(written.size(), 6u);
  EXPECT_EQ(written[0], dir / "world.key");
  EXPECT_EQ(written[5], dir / "r2.pub");
  EXPECT_EQ(mode_of(dir), 0700u);
  std::set<std::string> publics;
  for (const std::string id : {"world", "r1", "r2"}) {
    EXPECT_EQ(mode_of(dir / (id + ".key")), 0600u);
    EXPECT_EQ(demir::distributed::public_of(load_curve_key(dir / (id + ".key"))), load_curve_key(dir / (id + ".pub")));
    publics.insert(load_curve_key(dir / (id + ".pub")).z85());
  }
  EXPECT_EQ(publics.size(), 3u);
}

TEST(KeyFiles, EverythingIsCheckedBeforeAnythingIsWritten) {
  REQUIRE_CURVE();
  TempDir tmp;
  write(tmp / "r2.pub", "mine\n");
  write(tmp / "world.key", "mine\n");
  std::string msg = all_errors([&] { (void)generate_key_files(tmp.path(), {"world", "r1", "r2"}, false); });
  EXPECT_NE(msg.find((tmp / "world.key").string() + ": already exists"), std::string::npos) << msg;
  EXPECT_NE(msg.find((tmp / "r2.pub").string() + ": already exists"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(tmp / "r1.key")) << "a pair was written although the command was refused";
  EXPECT_EQ(read(tmp / "r2.pub"), "mine\n");

  msg = all_errors([&] { (void)generate_key_files(tmp.path(), {"r1", "../x", "r1", "", "a b"}, false); });
  EXPECT_NE(msg.find("'../x' cannot name key files"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'r1' is named twice"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'' cannot name key files"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'a b' cannot name key files"), std::string::npos) << msg;
  msg = all_errors([&] { (void)generate_key_files(tmp.path(), {}, false); });
  EXPECT_NE(msg.find("nothing to generate"), std::string::npos) << msg;
  msg = all_errors([&] { (void)generate_key_files(tmp / "r2.pub", {"r1"}, false); });
  EXPECT_NE(msg.find("r2.pub: exists and is not a folder"), std::string::npos) << msg;

  generate_key_files(tmp.path(), {"world", "r2"}, true);
  EXPECT_EQ(demir::distributed::public_of(load_curve_key(tmp / "r2.key")), load_curve_key(tmp / "r2.pub"));
  EXPECT_EQ(mode_of(tmp / "world.key"), 0600u);
}

}  // namespace

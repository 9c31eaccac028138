// `demir keys generate` as a user runs it: files, modes, refusals and exit statuses.
#include "security/curve_key.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using demir::test::TempDir;

// `demir ARGS`, stderr into `err`; the exit status.
int demir(const std::string& args, const fs::path& err) {
  const int st = std::system((std::string(DEMIR_CLI) + " " + args + " >/dev/null 2>" + err.string()).c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(KeysCli, GeneratesThePairsAndRefusesToOverwriteThemUnlessForced) {
  if (!demir::distributed::curve_available()) GTEST_SKIP() << "libzmq built without CURVE (libsodium)";
  TempDir tmp;
  const fs::path keys = tmp / "keys";
  ASSERT_EQ(demir("keys generate " + keys.string() + " --world --robots r1 r2", tmp / "err"), 0) << slurp(tmp / "err");
  for (const std::string id : {"world", "r1", "r2"}) {
    struct stat st {};
    ASSERT_EQ(::stat((keys / (id + ".key")).c_str(), &st), 0) << id;
    EXPECT_EQ(st.st_mode & 0777, 0600u) << id;
    EXPECT_EQ(demir::distributed::public_of(demir::distributed::load_curve_key(keys / (id + ".key"))),
              demir::distributed::load_curve_key(keys / (id + ".pub")));
  }
  const std::string before = slurp(keys / "r1.key");
  EXPECT_EQ(demir("keys generate " + keys.string() + " --robots r1 r3", tmp / "err"), 2);
  EXPECT_NE(slurp(tmp / "err").find("r1.key: already exists; not overwritten (use --force"), std::string::npos)
      << slurp(tmp / "err");
  EXPECT_FALSE(fs::exists(keys / "r3.key"));
  EXPECT_EQ(slurp(keys / "r1.key"), before);
  EXPECT_EQ(demir("keys generate " + keys.string() + " --robots r1 r3 --force", tmp / "err"), 0) << slurp(tmp / "err");
  EXPECT_NE(slurp(keys / "r1.key"), before);
  EXPECT_TRUE(fs::exists(keys / "r3.pub"));
}

TEST(KeysCli, TakesTheWorldAndTheTeamFromAConfig) {
  if (!demir::distributed::curve_available()) GTEST_SKIP() << "libzmq built without CURVE (libsodium)";
  TempDir tmp;
  ASSERT_EQ(demir("keys generate " + (tmp / "k").string() + " --config " DEMIR_SOURCE_DIR "/configs/warmup.yaml",
                  tmp / "err"),
            0)
      << slurp(tmp / "err");
  for (const std::string id : {"world", "r1", "r2", "r3", "r4"}) EXPECT_TRUE(fs::exists(tmp / "k" / (id + ".pub"))) << id;
  EXPECT_EQ(std::distance(fs::directory_iterator(tmp / "k"), fs::directory_iterator()), 10);
}

TEST(KeysCli, BadInputExitsTwoWithAClearMessage) {
  TempDir tmp;
  EXPECT_EQ(demir("keys generate " + (tmp / "k").string(), tmp / "err"), 2);
  EXPECT_NE(slurp(tmp / "err").find("nothing to generate"), std::string::npos) << slurp(tmp / "err");
  EXPECT_EQ(demir("keys generate " + (tmp / "k").string() + " --robots ../evil", tmp / "err"), 2);
  EXPECT_NE(slurp(tmp / "err").find("'../evil' cannot name key files"), std::string::npos) << slurp(tmp / "err");
  EXPECT_EQ(demir("keys generate " + (tmp / "k").string() + " --robots world", tmp / "err"), 2);
  EXPECT_NE(slurp(tmp / "err").find("a robot named 'world'"), std::string::npos) << slurp(tmp / "err");
  EXPECT_EQ(demir("keys generate " + (tmp / "k").string() + " --config " + (tmp / "none.yaml").string(), tmp / "err"), 2);
  EXPECT_NE(slurp(tmp / "err").find("none.yaml: cannot read"), std::string::npos) << slurp(tmp / "err");
  EXPECT_FALSE(fs::exists(tmp / "k"));
}

}  // namespace

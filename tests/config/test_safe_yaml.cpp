// load_yaml_string / load_yaml_file: what every file demir reads goes through.
#include "expect_errors.hpp"

#include <demir/config/run_config.hpp>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

using demir::load_yaml_file;
using demir::load_yaml_string;
using demir::test::errors_of;
using demir::test::has_error;

// Nine levels of ten aliases each: 10^9 nodes once expanded, 100 lines of text.
std::string billion_laughs() {
  std::ostringstream y;
  y << "a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (char level = 'b'; level <= 'i'; ++level) {
    const char prev = static_cast<char>(level - 1);
    y << level << ": &" << level << " [";
    for (int i = 0; i < 10; ++i) y << (i ? ", " : "") << "*" << prev;
    y << "]\n";
  }
  return y.str();
}

TEST(SafeYaml, RefusesBillionLaughsBeforeBuildingANode) {
  const std::string text = billion_laughs();
  const auto errors = errors_of([&] { (void)load_yaml_string(text, "laughs.yaml"); });
  ASSERT_EQ(errors.size(), 1u) << demir::test::listing(errors);
  const auto& e = errors.front();
  EXPECT_EQ(e.where().file, "laughs.yaml");
  EXPECT_NE(e.message().find("alias expansion too large (more than 1000000 nodes"), std::string::npos) << e.what();
  // Levels a..e expand to 111 111 nodes at most; level f (line 6) is the first to pass a million.
  EXPECT_EQ(e.where().line, 6);
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_GT(e.where().column, 0);
  EXPECT_EQ(lines[5][static_cast<std::size_t>(e.where().column - 1)], '*') << "the column points at the alias";
}

TEST(SafeYaml, AcceptsModestAliasesAndSharesThem) {
  const auto root = load_yaml_string("base: &b {mass: 0.5, size: [0.1, 0.1]}\nother: *b\n", "ok.yaml");
  EXPECT_DOUBLE_EQ(root["other"]["mass"].as<double>(), 0.5);
}

TEST(SafeYaml, RefusesEmptyDocument) {
  for (const char* text : {"", "# only a comment\n", "---\n"}) {
    const auto errors = errors_of([&] { (void)load_yaml_string(text, "empty.yaml"); });
    ASSERT_EQ(errors.size(), 1u) << "for: '" << text << "'";
    EXPECT_EQ(std::string(errors[0].what()).rfind("empty.yaml: empty document; expected a mapping with", 0), 0u)
        << errors[0].what();
  }
}

TEST(SafeYaml, RefusesTextThatIsNotYaml) {
  const auto errors = errors_of([] { (void)load_yaml_string("tasks:\n  - id: [a, b\n", "bad.yaml"); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].where().file, "bad.yaml");
  EXPECT_GT(errors[0].where().line, 0);
  EXPECT_EQ(errors[0].message().rfind("not valid YAML: ", 0), 0u) << errors[0].what();
  EXPECT_EQ(std::string(errors[0].what()).rfind("bad.yaml:" + std::to_string(errors[0].where().line) + ":", 0), 0u);
}

TEST(SafeYaml, NotYamlNamesTheParsersPlace) {
  const auto errors = errors_of([] { (void)load_yaml_string("a: b: c\n", "q.yaml"); });
  EXPECT_TRUE(has_error(errors, 1, 5, "not valid YAML: illegal map value"));
}

TEST(SafeYaml, RefusesNestingTooDeep) {
  const std::string deep = "a: " + std::string(5000, '[') + std::string(5000, ']') + "\n";
  const auto errors = errors_of([&] { (void)load_yaml_string(deep, "deep.yaml"); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message().find("not valid YAML"), std::string::npos) << errors[0].what();
}

TEST(SafeYaml, RefusesRecursiveAlias) {
  // yaml-cpp itself accepts this and builds a node that contains itself: any walk never ends.
  const auto errors = errors_of([] { (void)load_yaml_string("a: &x [1, *x]\n", "loop.yaml"); });
  EXPECT_TRUE(has_error(errors, 1, 11, "alias refers to a node that contains it (a recursive structure)"));
}

TEST(SafeYaml, RefusesTopLevelThatIsNotAMapping) {
  auto errors = errors_of([] { (void)load_yaml_string("- a\n- b\n", "list.yaml"); });
  EXPECT_TRUE(has_error(errors, 1, 1, "expected a mapping of keys at the top level, found a list"));
  errors = errors_of([] { (void)load_yaml_string("just text\n", "scalar.yaml"); });
  EXPECT_TRUE(has_error(errors, 1, 1, "expected a mapping of keys at the top level, found a scalar"));
}

TEST(SafeYaml, RefusesDuplicateKeys) {
  const auto errors = errors_of([] { (void)load_yaml_string("seed: 1\nname: x\nseed: 2\n", "dup.yaml"); });
  EXPECT_TRUE(has_error(errors, 3, 1, "duplicate key 'seed' (first at line 1, column 1)"));
}

// Found by fuzzing: an id that is not UTF-8 loaded fine, then protobuf refused every message
// that named it. Refused at load, with the place.
// Refused at the first byte that is not UTF-8, before the parser could quote it in a message.
TEST(SafeYaml, RefusesTextThatIsNotUtf8) {
  for (const std::string bad : {"\xff", "r\xc3", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80"}) {
    const auto errors = errors_of([&] { (void)load_yaml_string("seed: 1\nname: " + bad + "\n", "u.yaml"); });
    const int column = bad[0] == 'r' ? 8 : 7;
    EXPECT_TRUE(has_error(errors, 2, column, "not valid UTF-8")) << "bytes of length " << bad.size();
  }
  const auto key = errors_of([] { (void)load_yaml_string("seed: 1\nna\xffme: x\n", "u.yaml"); });
  EXPECT_TRUE(has_error(key, 2, 3, "not valid UTF-8"));
}

TEST(SafeYaml, AcceptsUtf8Text) {
  const auto node = load_yaml_string("name: \"Gr\xc3\xbc\xc3\x9f" "e \xe2\x86\x92 \xf0\x9f\xa4\x96\"\n", "u.yaml");
  EXPECT_EQ(node["name"].as<std::string>(), "Gr\xc3\xbc\xc3\x9f" "e \xe2\x86\x92 \xf0\x9f\xa4\x96");
}

TEST(SafeYaml, DuplicateKeysInNestedMapsAreFoundToo) {
  const auto errors = errors_of([] { (void)load_yaml_string("a:\n  b: 1\n  c: {x: 1, x: 2}\n", "dup.yaml"); });
  EXPECT_TRUE(has_error(errors, 3, 13, "duplicate key 'x'"));
}

TEST(SafeYaml, SameKeyInSiblingMapsIsFine) {
  EXPECT_NO_THROW((void)load_yaml_string("a: {id: 1}\nb: {id: 1}\nc: [{id: 1}, {id: 2}]\n", "ok.yaml"));
}

TEST(SafeYaml, RefusesKeysThatAreNotPlainNames) {
  auto errors = errors_of([] { (void)load_yaml_string("tasks: []\n? [a, b]\n: 1\n", "k.yaml"); });
  EXPECT_TRUE(has_error(errors, 2, 3, "a mapping key must be a plain name"));
  errors = errors_of([] { (void)load_yaml_string("a: {~: 1}\n", "k.yaml"); });
  EXPECT_TRUE(has_error(errors, 1, 5, "a mapping key must be a plain name"));
  errors = errors_of([] { (void)load_yaml_string("k: &k name\nm: {*k : 1}\n", "k.yaml"); });
  EXPECT_TRUE(has_error(errors, 2, 5, "a mapping key must be a plain name"));
}

TEST(SafeYaml, RefusesSeveralDocuments) {
  const auto errors = errors_of([] { (void)load_yaml_string("a: 1\n---\nb: 2\n", "two.yaml"); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message().find("more than one YAML document"), std::string::npos) << errors[0].what();
  EXPECT_EQ(errors[0].where().line, 2);
}

TEST(SafeYaml, RefusesMissingFileAndDirectory) {
  auto errors = errors_of([] { (void)load_yaml_file("/nonexistent/demir/mission.yaml"); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_STREQ(errors[0].what(), "/nonexistent/demir/mission.yaml: cannot read: no such file");
  const std::string dir = testing::TempDir();
  errors = errors_of([&] { (void)load_yaml_file(dir); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message().find("is a directory"), std::string::npos);
}

// Neither is opened for reading: a FIFO without a writer would block the reader for ever.
TEST(SafeYaml, RefusesFifosAndDevicesWithoutBlocking) {
  const auto fifo = std::filesystem::path(testing::TempDir()) / "demir_safe_yaml_fifo.yaml";
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto errors = errors_of([&] { (void)load_yaml_file(fifo.string()); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].what(), fifo.string() + ": cannot read: not a regular file (a FIFO)");
  std::filesystem::remove(fifo);
  errors = errors_of([] { (void)load_yaml_file("/dev/zero"); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_STREQ(errors[0].what(), "/dev/zero: cannot read: not a regular file (a character device)");
}

// Without aliases, the node limit is the document's own size, and the message says so.
TEST(SafeYaml, NodeLimitWithoutAliasesNamesTheLimit) {
  std::string text = "list: [0";
  for (int i = 0; i < 1'000'000; ++i) text += ",0";
  text += "]\n";
  const auto errors = errors_of([&] { (void)load_yaml_string(text, "big.yaml"); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message().find("document too large (more than 1000000 nodes"), std::string::npos) << errors[0].what();
  EXPECT_EQ(errors[0].message().find("alias"), std::string::npos) << errors[0].what();
}

TEST(SafeYaml, ReadsAFile) {
  const auto path = std::filesystem::path(testing::TempDir()) / "demir_safe_yaml_ok.yaml";
  {
    std::ofstream out(path);
    out << "name: x\n";
  }
  EXPECT_EQ(load_yaml_file(path.string())["name"].as<std::string>(), "x");
  std::filesystem::remove(path);
}

TEST(SafeYaml, RefusesAFileTooLargeToBeAConfigWithoutReadingIt) {
  const auto path = std::filesystem::path(testing::TempDir()) / "demir_safe_yaml_huge.yaml";
  { std::ofstream out(path); }
  std::filesystem::resize_file(path, 65ull << 20);  // sparse: no 65 MiB written
  const auto errors = errors_of([&] { (void)load_yaml_file(path.string()); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(std::string(errors[0].what()).rfind(path.string() + ": file too large (68157440 bytes, limit 67108864)", 0), 0u)
      << errors[0].what();
  std::filesystem::remove(path);
}

TEST(SafeYaml, EmptyFileNamesTheFile) {
  const auto path = std::filesystem::path(testing::TempDir()) / "demir_safe_yaml_empty.yaml";
  { std::ofstream out(path); }
  const auto errors = errors_of([&] { (void)load_yaml_file(path.string()); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(std::string(errors[0].what()).rfind(path.string() + ": empty document; expected a mapping with", 0), 0u);
  std::filesystem::remove(path);
}

}  // namespace

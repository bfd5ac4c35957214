#include "world/yaml_reader.h"

#include <gtest/gtest.h>

#include "world/input_error.h"

using world::InputError;
using world::YamlNode;

namespace {
// Runs f, expects an InputError, returns it.
template <class F>
InputError error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError("", 0, "", "");
}
}  // namespace

TEST(YamlNode, ReadsTypedValuesWithDefaults) {
  const YamlNode n = YamlNode::load_string("a: 1.5\nb: 3\nc: true\nd: hello\np: [1, 2]\n", "t.yaml");
  EXPECT_DOUBLE_EQ(n["a"].as_double(), 1.5);
  EXPECT_EQ(n["b"].as_int(), 3);
  EXPECT_TRUE(n["c"].as_bool());
  EXPECT_EQ(n["d"].as_string(), "hello");
  EXPECT_EQ(n["p"].as_vec2(), Eigen::Vector2d(1, 2));
  EXPECT_DOUBLE_EQ(n.get_double("missing", 7.0), 7.0);
  EXPECT_EQ(n.keys(), (std::vector<std::string>{"a", "b", "c", "d", "p"}));
}

TEST(YamlNode, DuplicateKeyNamesKeyAndLine) {
  const InputError e = error_of([] { YamlNode::load_string("a: 1\nb:\n  x: 1\n  x: 2\n", "dup.yaml"); });
  EXPECT_EQ(e.file(), "dup.yaml");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "b.x");
  EXPECT_NE(std::string(e.what()).find("duplicate"), std::string::npos);
}

TEST(YamlNode, UnknownKeyListsAllowedKeys) {
  const YamlNode n = YamlNode::load_string("robot:\n  speed: 1\n  sped: 2\n", "u.yaml");
  const InputError e = error_of([&] { n["robot"].allow_only({"speed"}); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "robot.sped");
  EXPECT_NE(std::string(e.what()).find("expected one of: speed"), std::string::npos);
}

TEST(YamlNode, WrongTypeNamesKey) {
  const YamlNode n = YamlNode::load_string("robot:\n  speed: fast\n", "w.yaml");
  const InputError e = error_of([&] { n["robot"]["speed"].as_double(); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "robot.speed");
  EXPECT_EQ(std::string(e.what()), "w.yaml:2: 'robot.speed': expected a number, got 'fast'");
}

TEST(YamlNode, RejectsTrailingGarbageInNumbers) {
  const YamlNode n = YamlNode::load_string("a: 1.5m\nb: 2.5\nc: nan\n", "g.yaml");
  EXPECT_THROW(n["a"].as_double(), InputError);
  EXPECT_THROW(n["b"].as_int(), InputError);
  EXPECT_THROW(n["c"].as_double(), InputError);
}

TEST(YamlNode, MissingKeyAndMissingFile) {
  const YamlNode n = YamlNode::load_string("a: {b: 1}\n", "m.yaml");
  EXPECT_EQ(error_of([&] { n["a"]["c"]; }).key(), "a.c");
  const InputError e = error_of([] { YamlNode::load_file("/nonexistent/x.yaml"); });
  EXPECT_EQ(e.file(), "/nonexistent/x.yaml");
  EXPECT_EQ(e.line(), 0);
}

TEST(YamlNode, SyntaxErrorHasLine) {
  const InputError e = error_of([] { YamlNode::load_string("a: 1\nb: [1, 2\n", "s.yaml"); });
  EXPECT_GE(e.line(), 2);
  EXPECT_NE(std::string(e.what()).find("syntax"), std::string::npos);
}

// yaml-cpp quotes the offending byte ("unknown escape character: " and a
// carriage return, a form feed, an escape); the message stays one line, the
// byte written as \xNN. A random-bytes file found this in CI. (A backslash
// before a line feed is YAML's line continuation, no error.)
TEST(YamlNode, ASyntaxErrorQuotingAControlCharacterIsOneLine) {
  for (const char c : {'\r', '\f', '\v', '\x01', '\x1b'}) {
    const std::string text = std::string("a: \"\\") + c + "\"\n";
    const InputError e = error_of([&] { YamlNode::load_string(text, "esc.yaml"); });
    const std::string what = e.what();
    EXPECT_EQ(what.find_first_of("\n\r\f\v\x01\x1b"), std::string::npos) << what;
    EXPECT_EQ(what.rfind("esc.yaml:1: YAML syntax error: ", 0), 0u) << what;
  }
}

TEST(InputError, ControlCharactersAreWrittenAsHexAndTheRestIsKept) {
  EXPECT_EQ(world::one_line("a\nb\tc\x7f d\xc3\xa9"), "a\\x0ab\\x09c\\x7f d\xc3\xa9");
  const InputError e("f\n.yaml", 3, "k\x1b", "expected x\r");
  EXPECT_STREQ(e.what(), "f\\x0a.yaml:3: 'k\\x1b': expected x\\x0d");
  EXPECT_EQ(e.file(), "f\n.yaml");  // the fields keep the bytes
}

TEST(YamlNode, RangeHelpers) {
  const YamlNode n = YamlNode::load_string("a: -1\nb: 0\nc: 5\n", "r.yaml");
  EXPECT_THROW(world::positive(n["a"]), InputError);
  EXPECT_THROW(world::positive(n["b"]), InputError);
  EXPECT_DOUBLE_EQ(world::non_negative(n["b"]), 0.0);
  EXPECT_THROW(world::in_range(n["c"], 0, 1), InputError);
  EXPECT_DOUBLE_EQ(world::in_range(n["c"], 0, 5), 5.0);
}

TEST(YamlNode, ResolvesPathsRelativeToTheFile) {
  const YamlNode n = YamlNode::load_string("a: 1\n", "/data/maps/x.yaml");
  EXPECT_EQ(n.resolve_path("y.pgm"), "/data/maps/y.pgm");
  EXPECT_EQ(n.resolve_path("../z.pgm"), "/data/z.pgm");
  EXPECT_EQ(n.resolve_path("/abs.pgm"), "/abs.pgm");
}

// Aliases make a graph of the tree: one that refers to itself is a cycle,
// aliases of aliases expand exponentially. Both are refused with the line,
// at once; plain aliases read as copies.
TEST(YamlNode, AliasThatRefersToItselfIsRefusedWithItsLine) {
  const InputError e = error_of([] { YamlNode::load_string("a: 1\nb: &self [1, *self]\n", "self.yaml"); });
  EXPECT_EQ(e.file(), "self.yaml");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(std::string(e.what()).find("refers to itself"), std::string::npos) << e.what();
}

TEST(YamlNode, AliasesOfAliasesAreRefusedBeforeTheyExpand) {
  // Ten levels of ten aliases: 10^10 values once expanded.
  std::string text = "a: &a [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]\n";
  for (char c = 'b'; c <= 'k'; ++c) {
    const std::string prev = std::string("*") + static_cast<char>(c - 1);
    text += std::string(1, c) + ": &" + c + " [" + prev;
    for (int i = 1; i < 10; ++i) text += ", " + prev;
    text += "]\n";
  }
  const InputError e = error_of([&] { YamlNode::load_string(text, "bomb.yaml"); });
  EXPECT_NE(std::string(e.what()).find("at most 1000000 values"), std::string::npos) << e.what();
}

TEST(YamlNode, PlainAliasesReadAsCopies) {
  const YamlNode n = YamlNode::load_string("p: &p [1, 2]\nq: *p\n", "alias.yaml");
  EXPECT_EQ(n["q"].as_vec2(), Eigen::Vector2d(1, 2));
}

TEST(YamlNode, NestingPast64LevelsIsRefused) {
  const std::string text = "a: " + std::string(100, '[') + std::string(100, ']') + "\n";
  const InputError e = error_of([&] { YamlNode::load_string(text, "deep.yaml"); });
  EXPECT_NE(std::string(e.what()).find("levels of nesting"), std::string::npos) << e.what();
}

TEST(YamlNode, AFolderOrAMissingFileIsOneMessage) {
  EXPECT_NE(std::string(error_of([] { YamlNode::load_file("/"); }).what()).find("is a folder"), std::string::npos);
  EXPECT_NE(std::string(error_of([] { YamlNode::load_file("/nonexistent/x.yaml"); }).what()).find("no such file"),
            std::string::npos);
}

// The strict YAML reader against hand-written documents: values land in their fields, absent
// keys keep the defaults, and each kind of mistake is an error whose message names the document
// and the key's full path.
#include "stride/common/yaml_section.hpp"

#include <gtest/gtest.h>

#include <string>

namespace stride {
namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(YamlSection, ReadsEveryTypeAndKeepsDefaults) {
  YamlSection root = YamlSection::parse(
      "a: 1.5\nn: 7\nflag: true\nname: trot\nv: [1, 2, 3]\nsub: {x: -2}\n", "config f.yaml");
  double a = 0.0, x = 5.0, absent = 9.0;
  int n = 0;
  bool flag = false;
  std::string name;
  Vector3 v = Vector3::Zero();
  root.read("a", a);
  root.read("n", n);
  root.read("flag", flag);
  root.read("name", name);
  root.read("v", v);
  root.read("absent", absent);
  YamlSection sub = root.section("sub");
  sub.read("x", x);
  sub.finish();
  root.finish();
  EXPECT_EQ(a, 1.5);
  EXPECT_EQ(n, 7);
  EXPECT_TRUE(flag);
  EXPECT_EQ(name, "trot");
  EXPECT_EQ(v, Vector3(1, 2, 3));
  EXPECT_EQ(x, -2.0);
  EXPECT_EQ(absent, 9.0);
}

TEST(YamlSection, KeysAreListedInFileOrderAndAComplexKeyIsAConfigError) {
  YamlSection root = YamlSection::parse("legs: {RF: 1, LF: 2}\n", "config f.yaml");
  EXPECT_EQ(root.section("legs").keys(), (std::vector<std::string>{"RF", "LF"}));
  EXPECT_EQ(errorOf([] { YamlSection::parse("? [a, b]\n: 1\n", "config f.yaml").finish(); }),
            "config f.yaml: top level: a key must be a plain name, not a sequence or a mapping");
  EXPECT_EQ(
      errorOf([] { YamlSection::parse("s: {? [a]: 1}\n", "config f.yaml").section("s").keys(); }),
      "config f.yaml: s: a key must be a plain name, not a sequence or a mapping");
}

TEST(YamlSection, EmptyDocumentIsAnEmptyMapping) {
  YamlSection root = YamlSection::parse("", "config e.yaml");
  double a = 3.0;
  root.section("s").read("a", a);
  root.finish();
  EXPECT_EQ(a, 3.0);
}

TEST(YamlSection, MessagesNameTheDocumentAndThePath) {
  EXPECT_EQ(errorOf([] {
              YamlSection::parse("a: [1", "config f.yaml");
            }).rfind("config f.yaml: invalid YAML at line ", 0),
            0u);
  EXPECT_EQ(errorOf([] { YamlSection::parse("- 1\n- 2\n", "config f.yaml"); }),
            "config f.yaml: the top level must be a mapping of keys");
  EXPECT_EQ(errorOf([] {
              YamlSection root = YamlSection::parse("s: {typo: 1}\n", "config f.yaml");
              double a = 0.0;
              YamlSection s = root.section("s");
              s.read("a", a);
              s.finish();
            }),
            "config f.yaml: s.typo: unknown key");
  EXPECT_EQ(errorOf([] {
              YamlSection root = YamlSection::parse("s: {a: .nan}\n", "config f.yaml");
              double a = 0.0;
              root.section("s").read("a", a);
            }),
            "config f.yaml: s.a: expected a finite number, got '.nan'");
  EXPECT_EQ(errorOf([] {
              YamlSection root = YamlSection::parse("n: 1.5\n", "config f.yaml");
              int n = 0;
              root.read("n", n);
            }),
            "config f.yaml: n: expected an integer, got '1.5'");
  EXPECT_EQ(errorOf([] {
              YamlSection root = YamlSection::parse("v: [1, 2]\n", "config f.yaml");
              Vector3 v;
              root.read("v", v);
            }),
            "config f.yaml: v: expected [x, y, z]");
  EXPECT_EQ(errorOf([] {
              YamlSection root = YamlSection::parse("s: 3\n", "config f.yaml");
              root.section("s");
            }),
            "config f.yaml: s: expected a mapping of keys");
  EXPECT_EQ(errorOf([] {
              YamlSection root = YamlSection::parse("a: 1\n", "config f.yaml");
              root.fail("a", "must be > 2");
            }),
            "config f.yaml: a: must be > 2");
}

}  // namespace
}  // namespace stride

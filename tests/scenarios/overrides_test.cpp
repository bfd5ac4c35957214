#include "scenarios/overrides.h"

#include <gtest/gtest.h>

#include "world/input_error.h"

using scenarios::apply_overrides;
using scenarios::parse_override;

TEST(Overrides, ParsesPathsWithDotsAndBrackets) {
  const auto o = parse_override("localizers[1].max_particles=2000");
  EXPECT_EQ(o.path, (std::vector<std::string>{"localizers", "1", "max_particles"}));
  EXPECT_EQ(o.value_text, "2000");
  EXPECT_THROW(parse_override("novalue"), world::InputError);
  EXPECT_THROW(parse_override("=3"), world::InputError);
  EXPECT_THROW(parse_override("a..b=3"), world::InputError);
}

TEST(Overrides, SetsScalarsListsAndNewKeys) {
  YAML::Node root = YAML::Load("seed: 1\nrobot: {speed: 0.3}\nlocalizers:\n  - {name: a}\n  - {name: b}\n");
  apply_overrides(root, {parse_override("seed=7"), parse_override("robot.speed=0.5"),
                         parse_override("localizers.1.max_particles=100"), parse_override("robot.start=[1, 2, 0]"),
                         parse_override("outputs.frames=true")});
  EXPECT_EQ(root["seed"].as<int>(), 7);
  EXPECT_DOUBLE_EQ(root["robot"]["speed"].as<double>(), 0.5);
  EXPECT_EQ(root["localizers"][1]["max_particles"].as<int>(), 100);
  EXPECT_EQ(root["localizers"][0]["name"].as<std::string>(), "a");  // untouched
  EXPECT_EQ(root["robot"]["start"].size(), 3u);
  EXPECT_TRUE(root["outputs"]["frames"].as<bool>());
}

TEST(Overrides, BadPathsNameTheOverride) {
  YAML::Node root = YAML::Load("seed: 1\nlocalizers: [{name: a}]\n");
  try {
    apply_overrides(root, {parse_override("localizers.3.x=1")});
    FAIL();
  } catch (const world::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("localizers.3.x=1"), std::string::npos);
  }
  EXPECT_THROW(apply_overrides(root, {parse_override("seed.x=1")}), world::InputError);
  EXPECT_THROW(apply_overrides(root, {parse_override("seed=[1,")}), world::InputError);
}

TEST(Overrides, LoaderKeyPathAndBlame) {
  const auto o = parse_override("localizers.0.likelihood_field.max_beams=abc");
  EXPECT_EQ(scenarios::loader_key_path(o), "localizers[0].likelihood_field.max_beams");
  const world::InputError at("s.yaml", 1, "localizers[0].likelihood_field.max_beams", "expected an integer");
  const world::InputError blamed = scenarios::blame_override(at, {o}, "s.yaml");
  EXPECT_EQ(blamed.file(), "--set");
  EXPECT_EQ(blamed.key(), o.original);
  EXPECT_EQ(blamed.expected(), "expected an integer");
  // Another key, a key that only shares a prefix, or another file: unchanged.
  for (const world::InputError& e : {world::InputError("s.yaml", 4, "localizers[0].name", "x"),
                                     world::InputError("s.yaml", 4, "localizers[0].likelihood_field.max_beams_x", "x"),
                                     world::InputError("w.yaml", 0, "localizers[0].likelihood_field.max_beams", "x")}) {
    const world::InputError kept = scenarios::blame_override(e, {o}, "s.yaml");
    EXPECT_EQ(kept.file(), e.file());
    EXPECT_EQ(kept.key(), e.key());
  }
}

// The key-declaration helper: ranges with open and closed ends, lists, enums read and written
// by their one table of names, and errors that name the key.
#include "options/option_keys.h"

#include <gtest/gtest.h>

namespace standoff::options {
namespace {

enum class Colour { Red, Green, Blue };
inline constexpr EnumName<Colour> kColourNames[] = {
    {Colour::Red, "red"}, {Colour::Green, "green"}, {Colour::Blue, "blue"}};
constexpr const auto& enumNames(Colour) { return kColourNames; }

struct Paint {
  static constexpr const char* kSection = "paint";
  double thickness_mm = 1.0;
  int coats = 2;
  bool glossy = false;
  std::string label = "wall";
  std::vector<double> layers_mm{0.5, 0.5};
  Colour colour = Colour::Green;
  double opacity = 0.5;

  static const std::vector<Key<Paint>>& keys() {
    static const std::vector<Key<Paint>> k = {
        {"thickness_mm", &Paint::thickness_mm, leftOpen(0, 10), "wet film, mm"},
        {"coats", &Paint::coats, closed(1, 5)},
        {"glossy", &Paint::glossy, "a shiny finish"},
        {"label", &Paint::label},
        {"layers_mm", &Paint::layers_mm, above(0)},
        {"colour", &Paint::colour, "the one colour"},
        {"opacity", &Paint::opacity, rightOpen(0, 1)},
    };
    return k;
  }
};

std::string errorOf(const Paint& p) {
  try {
    checkRanges(p);
  } catch (const OptionError& e) {
    return e.what();
  }
  return "";
}

TEST(OptionKeys, DefaultsWithinTheirRangesPass) { EXPECT_EQ(errorOf(Paint{}), ""); }

TEST(OptionKeys, RangeEndsAreOpenOrClosedAsDeclared) {
  Paint p;
  p.thickness_mm = 0;  // (0, 10]: 0 is out, 10 is in
  EXPECT_EQ(errorOf(p), "'paint.thickness_mm' = 0 is out of range (0, 10]");
  p.thickness_mm = 10;
  EXPECT_EQ(errorOf(p), "");
  p.opacity = 1;  // [0, 1): 1 is out, 0 is in
  EXPECT_EQ(errorOf(p), "'paint.opacity' = 1 is out of range [0, 1)");
  p.opacity = 0;
  EXPECT_EQ(errorOf(p), "");
  p.coats = 6;
  EXPECT_EQ(errorOf(p), "'paint.coats' = 6 is out of range [1, 5]");
}

TEST(OptionKeys, EveryValueOfAListIsCheckedAndAListIsNeverEmpty) {
  Paint p;
  p.layers_mm = {0.5, -1};
  EXPECT_EQ(errorOf(p), "'paint.layers_mm' = -1 is out of range (0, .inf]");
  p.layers_mm = {};
  EXPECT_EQ(errorOf(p), "'paint.layers_mm' needs at least one value");
}

TEST(OptionKeys, AnEnumOutsideItsTableIsRefused) {
  Paint p;
  p.colour = static_cast<Colour>(7);
  EXPECT_EQ(errorOf(p), "'paint.colour' is not one of: red, green, blue");
}

TEST(OptionKeys, EnumNamesRoundTripThroughParseAndToString) {
  for (const EnumName<Colour>& n : kColourNames) {
    EXPECT_STREQ(enumToString(n.value), n.name);
    EXPECT_EQ(parseEnum<Colour>("paint.colour", enumToString(n.value)), n.value);
  }
  EXPECT_STREQ(enumToString(static_cast<Colour>(7)), "?");
}

TEST(OptionKeys, AnUnknownEnumNameIsAnErrorNamingTheKeyAndTheChoices) {
  try {
    parseEnum<Colour>("paint.colour", "purple");
    FAIL() << "purple was accepted";
  } catch (const OptionError& e) {
    EXPECT_STREQ(e.what(), "'paint.colour' = 'purple' is not one of: red, green, blue");
  }
}

TEST(OptionKeys, AnEnumKeyReadsAndWritesItsMemberByName) {
  const Key<Paint>* key = findKey<Paint>("colour");
  ASSERT_NE(key, nullptr);
  Paint p;
  std::get<EnumField<Paint>>(key->field).parse(p, "paint.colour", "blue");
  EXPECT_EQ(p.colour, Colour::Blue);
  EXPECT_EQ(valueText(p, *key), "blue");
  EXPECT_EQ(acceptedText(*key), "one of: red, green, blue");
}

TEST(OptionKeys, KeysAreFoundByLeafAndNamedWithTheirSection) {
  EXPECT_EQ(findKey<Paint>("nope"), nullptr);
  const Key<Paint>* key = findKey<Paint>("coats");
  ASSERT_NE(key, nullptr);
  EXPECT_EQ(keyName(*key), "paint.coats");
  EXPECT_STREQ(findKey<Paint>("thickness_mm")->doc, "wet film, mm");
}

TEST(OptionKeys, ValuesAndRangesReadAsText) {
  const Paint p;
  auto value = [&](const char* leaf) { return valueText(p, *findKey<Paint>(leaf)); };
  auto accepted = [&](const char* leaf) { return acceptedText(*findKey<Paint>(leaf)); };
  EXPECT_EQ(value("thickness_mm"), "1");
  EXPECT_EQ(value("coats"), "2");
  EXPECT_EQ(value("glossy"), "false");
  EXPECT_EQ(value("label"), "\"wall\"");
  EXPECT_EQ(value("layers_mm"), "[0.5, 0.5]");
  EXPECT_EQ(accepted("glossy"), "true or false");
  EXPECT_EQ(accepted("label"), "text");
  EXPECT_EQ(accepted("layers_mm"), "list of (0, .inf]");
  EXPECT_EQ(accepted("coats"), "[1, 5]");
}

TEST(OptionKeys, NumbersAreWrittenShortestAndReadBackExactly) {
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(std::stod(formatNumber(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(formatNumber(-std::numeric_limits<double>::infinity()), "-.inf");
}

}  // namespace
}  // namespace standoff::options

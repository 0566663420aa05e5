// The field tables' value kinds beyond the required numbers of config/controller.yaml: optional
// fields (absent: the default or std::nullopt stays), [min, max] pairs, names (enums by name),
// strings and unsigned seeds; every error names the dotted field and the expected form.
#include "cmpc/config/field_table.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "cmpc/config/reader.hpp"

namespace cmpc::config {
namespace {

enum class Colour { kRed, kGreen, kBlue };

struct Sample {
  double gain = 2.0;
  std::optional<double> limit_m;
  std::optional<bool> strict;
  std::optional<Pair> band_m;
  Pair size_m{0.0, 0.0};
  std::string label;
  std::uint64_t seed = 7;
  std::optional<int> count;
  Colour colour = Colour::kRed;
};

const FieldTable<Sample>& sample_fields() {
  static const FieldTable<Sample> t = {
      {"gain", &Sample::gain, "", above(0), "a gain", kOptional},
      {"limit_m", &Sample::limit_m, "m", above(0), "a limit"},
      {"strict", &Sample::strict, "", {}, "a flag"},
      {"band_m", &Sample::band_m, "m", {}, "a band"},
      {"size_m", &Sample::size_m, "m", above(0), "a size"},
      {"label", &Sample::label, "", {}, "a name"},
      {"seed", &Sample::seed, "", closed(0, 2e9), "a seed", kOptional},
      {"count", &Sample::count, "", at_least(0), "a count"},
      {"colour",
       Choice<Sample>{{"red", "green", "blue"}, [](Sample& s, std::size_t i) { s.colour = static_cast<Colour>(i); },
                      "colour"},
       "", {}, "a colour", kOptional},
  };
  return t;
}

Sample read(const std::string& yaml) {
  const YamlMap m(YAML::Load(yaml), "sample.yaml", "section");
  Sample s;
  read_fields(m, sample_fields(), s);
  return s;
}

std::string error_of(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const YamlError& e) {
    return e.field() + ": " + e.problem();
  }
  return "no error";
}

TEST(FieldTable, OptionalFieldsKeepTheirDefaultsWhenAbsent) {
  const Sample s = read("{size_m: [0.1, 0.2], label: a}");
  EXPECT_DOUBLE_EQ(s.gain, 2.0);
  EXPECT_FALSE(s.limit_m.has_value());
  EXPECT_FALSE(s.strict.has_value());
  EXPECT_FALSE(s.band_m.has_value());
  EXPECT_FALSE(s.count.has_value());
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.colour, Colour::kRed);
  EXPECT_EQ(s.size_m, (Pair{0.1, 0.2}));
  EXPECT_EQ(s.label, "a");
}

TEST(FieldTable, ReadsEveryKind) {
  const Sample s = read(
      "{gain: 3, limit_m: 0.5, strict: false, band_m: [-1, 1], size_m: [0.2, 0.2], label: b, seed: 12, count: 4,"
      " colour: blue}");
  EXPECT_DOUBLE_EQ(s.gain, 3.0);
  EXPECT_DOUBLE_EQ(*s.limit_m, 0.5);
  EXPECT_FALSE(*s.strict);
  EXPECT_EQ(*s.band_m, (Pair{-1.0, 1.0}));
  EXPECT_EQ(s.seed, 12u);
  EXPECT_EQ(*s.count, 4);
  EXPECT_EQ(s.colour, Colour::kBlue);
}

TEST(FieldTable, ErrorsNameTheFieldAndTheForm) {
  EXPECT_EQ(error_of("{label: a}"), "section.size_m: missing; expected a list of 2 numbers");
  EXPECT_EQ(error_of("{size_m: [0.1, 0.2]}"), "section.label: missing; expected a string");
  EXPECT_EQ(error_of("{size_m: [0.3, 0.2], label: a}"), "section.size_m: expected [min, max] with min <= max");
  EXPECT_EQ(error_of("{size_m: [0, 0.2], label: a}"), "section.size_m[0]: expected a number > 0 (m), got 0");
  EXPECT_EQ(error_of("{size_m: [0.1, 0.2], label: a, limit_m: -1}"), "section.limit_m: expected a number > 0 (m), got -1");
  EXPECT_EQ(error_of("{size_m: [0.1, 0.2], label: a, count: -1}"), "section.count: expected an integer >= 0, got -1");
  EXPECT_EQ(error_of("{size_m: [0.1, 0.2], label: a, count: 3e9}"),
            "section.count: expected an integer in [0, 2147483647], got 3000000000");
  EXPECT_EQ(error_of("{size_m: [0.1, 0.2], label: a, seed: -1}"),
            "section.seed: expected an integer in [0, 2000000000], got -1");
  EXPECT_EQ(error_of("{size_m: [0.1, 0.2], label: a, colour: pink}"),
            "section.colour: unknown colour 'pink'; expected one of: red, green, blue");
  EXPECT_EQ(error_of("{size_m: [0.1, 0.2], label: a, colour: [red]}"),
            "section.colour: expected one of: red, green, blue, got a list");
  EXPECT_EQ(error_of("{size_m: [0.1, 0.2], label: a, strict: maybe}"), "section.strict: expected true or false, got 'maybe'");
}

TEST(FieldTable, DocumentsOptionalFieldsAndChoices) {
  std::vector<FieldDoc> docs;
  document_fields(sample_fields(), "section", docs);
  ASSERT_EQ(docs.size(), sample_fields().size());
  EXPECT_EQ(docs[0].form, "a number > 0 (optional)");
  EXPECT_EQ(docs[3].form, "[min, max], min <= max (optional)");
  EXPECT_EQ(docs[4].form, "[min, max], min <= max, each > 0");
  EXPECT_EQ(docs[5].form, "a string");
  EXPECT_EQ(docs[8].key, "section.colour");
  EXPECT_EQ(docs[8].form, "one of: red, green, blue (optional)");
}

TEST(FieldTable, ChoiceTextForOneTwoAndMoreNames) {
  EXPECT_EQ(choice_text({"push"}), "push");
  EXPECT_EQ(choice_text({"world", "body"}), "world or body");
  EXPECT_EQ(choice_text({"a", "b", "c"}), "one of: a, b, c");
}

}  // namespace
}  // namespace cmpc::config

#include "pipeline/core/yaml_archive.h"

#include <gtest/gtest.h>

namespace bifurc {

// Enum names must be declared in namespace bifurc (not in an anonymous namespace).
enum class Colour { kRed, kGreen };
BIFURC_ENUM_NAMES(Colour, {Colour::kRed, "red"}, {Colour::kGreen, "green"});

namespace {

struct Inner {
  std::array<double, 3> p_mm{0, 0, 0};
  int count = 2;
  template <typename A>
  void Serialize(A* a) {
    a->Visit("p_mm", &p_mm, "a point", Range::Any());
    a->Visit("count", &count, "how many", Range::Closed(1, 10));
  }
  void Validate() const {
    if (p_mm[2] > 0) throw ValidationError("p_mm", "must be below the skin (z <= 0)", p_mm[2]);
  }
};

struct Outer {
  double angle_deg = 30;
  bool on = true;
  std::string name = "x";
  Colour colour = Colour::kRed;
  std::vector<double> radii_mm{1, 2};
  Inner inner;
  std::vector<Inner> items;
  template <typename A>
  void Serialize(A* a) {
    a->Visit("angle_deg", &angle_deg, "an angle", Range::Open(0, 90));
    a->Visit("on", &on);
    a->Visit("name", &name);
    a->Visit("colour", &colour);
    a->Visit("radii_mm", &radii_mm, "radii", Range::Positive());
    a->Visit("inner", &inner);
    a->Visit("items", &items);
  }
};

// A range handed down to a struct's own visitor (a phantom Distribution's pattern).
struct ArchiveSpread {
  double lo = 1, hi = 2;
  template <typename A>
  void Serialize(A* a) {
    a->Visit("lo", &lo, "low end", a->ParentRange());
    a->Visit("hi", &hi, "high end", a->ParentRange());
  }
};
struct ArchiveHolder {
  ArchiveSpread width_mm;
  template <typename A>
  void Serialize(A* a) {
    a->Visit("width_mm", &width_mm, "a width", Range::LeftOpen(0, 30).Because("a femoral artery"));
  }
};

std::string ErrorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
  YamlSource src{"test.yaml", {}, {}};
  try {
    YAML::Node root = ParseYamlText(text, "test.yaml");
    for (const auto& s : sets) ApplyOverride(&root, s, &src);
    Outer o;
    ReadConfig(root, "", &src, &o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(YamlArchive, ErrorsNameFileLineKeyAndValue) {
  EXPECT_EQ(ErrorOf("angle_deg: 120\n"), "test.yaml:1:12: angle_deg: must be in (0, 90) (got 120)");
  EXPECT_EQ(ErrorOf("on: true\nangel_deg: 3\n"),
            "test.yaml:2:1: angel_deg: unknown key (known keys here: angle_deg, on, name, colour, "
            "radii_mm, inner, items)");
  EXPECT_EQ(ErrorOf("angle_deg: steep\n"), "test.yaml:1:12: angle_deg: must be a number (got 'steep')");
  EXPECT_EQ(ErrorOf("on: 1\n"), "test.yaml:1:5: on: must be true or false (got '1')");
  EXPECT_EQ(ErrorOf("colour: blue\n"), "test.yaml:1:9: colour: must be one of red | green (got blue)");
  EXPECT_EQ(ErrorOf("inner:\n  count: 2.5\n"), "test.yaml:2:10: inner.count: must be an integer (got '2.5')");
  EXPECT_EQ(ErrorOf("inner:\n  p_mm: [1, 2]\n"),
            "test.yaml:2:9: inner.p_mm: must be a list of 3 numbers (got [1, 2])");
  EXPECT_EQ(ErrorOf("radii_mm: [1, -2]\n"), "test.yaml:1:15: radii_mm: must be > 0 (got -2)");
  EXPECT_EQ(ErrorOf("angle_deg: .nan\n"), "test.yaml:1:12: angle_deg: must be finite (got '.nan')");
  EXPECT_EQ(ErrorOf("inner:\n  p_mm: [0, 0, 4]\n"),
            "test.yaml:2:9: inner.p_mm: must be below the skin (z <= 0) (got 4)");
  EXPECT_EQ(ErrorOf("items:\n  - count: 11\n"),
            "test.yaml:2:12: items[0].count: must be in [1, 10] (got 11)");
  EXPECT_EQ(ErrorOf("angle_deg: [1\n"), "test.yaml:2:1: invalid YAML: end of sequence flow not found");
  EXPECT_EQ(ErrorOf("- 1\n- 2\n"), "test.yaml:1:1: document: must be a mapping of keys (got - 1 - 2)");
}

// What yaml-cpp accepts silently (it keeps one of two equal keys, reads the first document only,
// shares aliased nodes) and strict loading rejects, naming file:line:col and the dotted key.
TEST(YamlArchive, DuplicateKeysDocumentsAndAliasesAreRejected) {
  EXPECT_EQ(ErrorOf("angle_deg: 10\non: true\nangle_deg: 20\n"),
            "test.yaml:3:1: angle_deg: duplicate key (first at line 1)");
  EXPECT_EQ(ErrorOf("inner:\n  count: 2\n  p_mm: [0, 0, 0]\n  count: 3\n"),
            "test.yaml:4:3: inner.count: duplicate key (first at line 2)");
  EXPECT_EQ(ErrorOf("items:\n  - count: 2\n  - {count: 3, count: 4}\n"),
            "test.yaml:3:16: items[1].count: duplicate key (first at line 3)");
  EXPECT_EQ(ErrorOf("\"on\": true\non: false\n"), "test.yaml:2:1: on: duplicate key (first at line 1)");
  // Equal keys in different mappings are not duplicates.
  EXPECT_EQ(ErrorOf("items:\n  - count: 2\n  - count: 3\ninner: {count: 4}\n"), "<no error>");
  EXPECT_EQ(ErrorOf("angle_deg: 10\n---\nangle_deg: 20\n"),
            "test.yaml:2:1: a second YAML document (---): a file holds exactly one");
  EXPECT_EQ(ErrorOf("inner: &a {count: 2}\n"),
            "test.yaml:1:8: inner: anchors (&name) are not supported: write the value out");
  EXPECT_EQ(ErrorOf("radii_mm: [1]\nitems: [*a]\n"), "test.yaml:2:9: invalid YAML: the referenced anchor is not defined");
  EXPECT_EQ(ErrorOf("? [a, b]\n: 1\n"), "test.yaml:1:3: document: a key must be a plain string (got a list)");
  EXPECT_EQ(ErrorOf(": 1\n"), "test.yaml:1:1: document: a key must be a plain string (got an empty key)");
  std::string deep;
  for (int i = 0; i < 100; ++i) deep = "[" + deep + "]";
  EXPECT_EQ(ErrorOf("radii_mm: " + deep + "\n"), "test.yaml:1:75: radii_mm[0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0]: nested deeper than 64 levels");
}

// Integers: decimal digits within the type's range (no silent wrap, no hex read as 0).
TEST(YamlArchive, IntegersAreDecimalAndInRange) {
  EXPECT_EQ(ErrorOf("inner:\n  count: 0x10\n"), "test.yaml:2:10: inner.count: must be an integer (got '0x10')");
  EXPECT_EQ(ErrorOf("inner:\n  count: 99999999999\n"),
            "test.yaml:2:10: inner.count: must be an integer in [-2147483648, 2147483647] (got '99999999999')");
  EXPECT_EQ(ErrorOf("angle_deg: 1e999\n"), "test.yaml:1:12: angle_deg: is out of the range of a double (got '1e999')");
  EXPECT_EQ(ErrorOf("name: \"a\\nb\"\nangle_deg: \"x\\ty\"\n"),
            "test.yaml:2:12: angle_deg: must be a number (got 'x\\ty')");
}

TEST(YamlArchive, OverridesApplyAndAreNamedInErrors) {
  EXPECT_EQ(ErrorOf("angle_deg: 10\n", {"inner.count=0"}),
            "--set inner.count=0: inner.count: must be in [1, 10] (got 0)");
  EXPECT_EQ(ErrorOf("", {"nonsense"}), "--set nonsense: expected KEY=VALUE (e.g. pipeline.delta_n_px=4)");
  // A one-segment key over a document that is a scalar (found by the scenario fuzzer: the error
  // message read the key segment before the first one).
  EXPECT_EQ(ErrorOf("scan:no_space_after_the_colon\n", {"angle_deg=1"}),
            "--set angle_deg=1: the document is not a mapping");
  EXPECT_EQ(ErrorOf("", {"inner.colour=red"}),
            "--set inner.colour=red: inner.colour: unknown key (known keys here: p_mm, count)");
  YamlSource src{"t", {}, {}};
  YAML::Node root = ParseYamlText("angle_deg: 10\n", "t");
  ApplyOverride(&root, "inner.p_mm=[1, 2, -3]", &src);
  ApplyOverride(&root, "angle_deg=45", &src);
  Outer o;
  ReadConfig(root, "", &src, &o);
  EXPECT_EQ(o.angle_deg, 45);
  EXPECT_EQ(o.inner.p_mm[2], -3);
}

TEST(YamlArchive, LoadSaveLoadRoundTrip) {
  Outer o;
  o.angle_deg = 0.1 + 0.2;  // a value with no short decimal form
  o.on = false;
  o.name = "with space";
  o.colour = Colour::kGreen;
  o.radii_mm = {3.25};
  o.inner.p_mm = {1, -2, -3.5};
  o.items = {Inner{{0, 0, -1}, 4}};
  const std::string text = EmitYaml(YamlWriter::Write(o));
  YamlSource src{"roundtrip", {}, {}};
  Outer back;
  ReadConfig(ParseYamlText(text, "roundtrip"), "", &src, &back);
  EXPECT_EQ(back.angle_deg, o.angle_deg);
  EXPECT_EQ(back.on, false);
  EXPECT_EQ(back.name, "with space");
  EXPECT_EQ(back.colour, Colour::kGreen);
  EXPECT_EQ(back.radii_mm, o.radii_mm);
  EXPECT_EQ(back.inner.p_mm, o.inner.p_mm);
  ASSERT_EQ(back.items.size(), 1u);
  EXPECT_EQ(back.items[0].count, 4);
  EXPECT_EQ(EmitYaml(YamlWriter::Write(back)), text);
}

TEST(YamlArchive, KeyDocsListEveryLeafKey) {
  const auto rows = KeyDocWriter::List(Outer{}, "top");
  std::vector<std::string> keys;
  for (const auto& r : rows) keys.push_back(r.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"top.angle_deg", "top.on", "top.name", "top.colour",
                                            "top.radii_mm", "top.inner.p_mm", "top.inner.count",
                                            "top.items"}));
  EXPECT_EQ(rows[0].allowed, "must be in (0, 90)");
  EXPECT_EQ(rows[3].allowed, "red | green");
  EXPECT_EQ(rows[0].default_value, "30");
}

TEST(YamlArchive, TinyNumbersAreNumbersAndOnlyOverflowIsOutOfRange) {
  // A subnormal just past a bound of 0 is refused by the range, not as "out of the range of a
  // double" (stod reports its underflow as ERANGE); an overflow is.
  EXPECT_EQ(ErrorOf("radii_mm: [-4.9406564584124654e-324]\n"),
            "test.yaml:1:12: radii_mm: must be > 0 (got -4.9406564584124654e-324)");
  EXPECT_EQ(ErrorOf("radii_mm: [1e-320]\n"), "<no error>");
  EXPECT_EQ(ErrorOf("radii_mm: [1e400]\n"),
            "test.yaml:1:12: radii_mm: is out of the range of a double (got '1e400')");
}

TEST(YamlArchive, AnUnknownKeyWithControlCharactersIsShownOnOneLine) {
  // Fuzzing found (scenario_parse): a key holding a form feed and a NUL, which yaml-cpp reads
  // as a line break, printed raw made the one-line error two lines.
  const std::string error = ErrorOf(std::string("sd\x0c\0ne: 1\n", 10));
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_EQ(error.substr(0, 17), "test.yaml:1:1: sd") << error;
  EXPECT_NE(error.find("\\x0C"), std::string::npos) << error;
  EXPECT_NE(error.find(": unknown key (known keys here: angle_deg, "), std::string::npos) << error;
}

TEST(YamlArchive, RangesWithReasonsAndTheParentRange) {
  // The reason travels with the range into the key docs; a struct's Visit hands its range to
  // the struct's own visitor (ParentRange), as a phantom Distribution reads it.
  const auto rows = KeyDocWriter::List(ArchiveHolder{}, "");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].key, "width_mm.hi");
  EXPECT_EQ(rows[1].allowed, "must be in (0, 30]");
  EXPECT_EQ(rows[1].doc, "high end (bounds: a femoral artery)");
  EXPECT_TRUE(rows[1].numeric);
  EXPECT_TRUE(rows[1].range.IsBounded());
  YamlSource src{"h.yaml", {}, {}};
  ArchiveHolder h;
  try {
    ReadConfig(ParseYamlText("width_mm: {lo: 1, hi: 31}\n", "h.yaml"), "", &src, &h);
    ADD_FAILURE() << "31 accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "h.yaml:1:23: width_mm.hi: must be in (0, 30] (got 31)");
  }
}

}  // namespace
}  // namespace bifurc

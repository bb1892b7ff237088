// core::KeyVisitor (core/keys.hpp): a choice held as an enum is visited as its name and takes the name the
// visitor leaves, and keeps its value when the visitor leaves a name that is none of its choices.

#include "autotelic/core/keys.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace autotelic;

namespace {

enum class Colour { kRed, kGreen };
inline constexpr core::Named<Colour> kColourNames[] = {{Colour::kRed, "red"}, {Colour::kGreen, "green"}};
constexpr std::span<const core::Named<Colour>> choices(Colour) { return kColourNames; }

// Records what it is shown and writes `next` into every choice (a parser that accepts anything).
struct Recorder final : core::KeyVisitor {
  std::string next;
  std::vector<std::string> seen;
  void key(std::string_view, double&, std::string_view, const core::KeyRange&) override {}
  void key(std::string_view, float&, std::string_view, const core::KeyRange&) override {}
  void key(std::string_view, int&, std::string_view, const core::KeyRange&) override {}
  void key(std::string_view, bool&, std::string_view) override {}
  void key(std::string_view, std::string&, std::string_view) override {}
  void choice(std::string_view name, std::string& field, std::span<const std::string_view> names,
              std::string_view) override {
    std::string line(name);
    line.append("=").append(field).append(" of");
    for (std::string_view n : names) line.append(" ").append(n);
    seen.push_back(line);
    field = next;
  }
};

}  // namespace

TEST(KeyVisitor, AnEnumChoiceIsVisitedAsItsNameAmongItsNames) {
  Recorder r;
  r.next = "green";
  Colour c = Colour::kRed;
  static_cast<core::KeyVisitor&>(r).choice("paint.colour", c, "the paint's colour");
  ASSERT_EQ(r.seen.size(), 1u);
  EXPECT_EQ(r.seen[0], "paint.colour=red of red green");
  EXPECT_EQ(c, Colour::kGreen);
}

TEST(KeyVisitor, AnEnumChoiceKeepsItsValueWhenTheNameIsNoneOfItsChoices) {
  Recorder r;
  r.next = "blue";
  Colour c = Colour::kGreen;
  static_cast<core::KeyVisitor&>(r).choice("paint.colour", c, "the paint's colour");
  EXPECT_EQ(c, Colour::kGreen);
}

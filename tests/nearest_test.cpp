// core/nearest: the edit distance and the nearest known name for "did you mean".

#include "autotelic/core/nearest.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "autotelic/core/rng.hpp"

using autotelic::core::edit_distance;
using autotelic::core::nearest;

TEST(Nearest, EditDistanceCountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("", ""), 0);
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("trial", "trials"), 1);
  EXPECT_EQ(edit_distance("sigal", "signal"), 1);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
  EXPECT_EQ(edit_distance("flaw", "lawn"), 2);
}

TEST(Nearest, EditDistanceIsSymmetricAndBoundedByTheLongerLength) {
  autotelic::core::Rng rng(7);
  for (int i = 0; i < 200; ++i) {
    std::string a, b;
    const int na = static_cast<int>(rng.uniform() * 8), nb = static_cast<int>(rng.uniform() * 8);
    for (int k = 0; k < na; ++k) a += static_cast<char>('a' + static_cast<int>(rng.uniform() * 3));
    for (int k = 0; k < nb; ++k) b += static_cast<char>('a' + static_cast<int>(rng.uniform() * 3));
    const int d = edit_distance(a, b);
    EXPECT_EQ(d, edit_distance(b, a)) << a << " " << b;
    EXPECT_LE(d, static_cast<int>(std::max(a.size(), b.size())));
    EXPECT_GE(d, std::abs(static_cast<int>(a.size()) - static_cast<int>(b.size())));
    EXPECT_EQ(d == 0, a == b);
  }
}

TEST(Nearest, PicksTheClosestCandidateAndTheEarlierOnATie) {
  const std::vector<std::string> flags{"set", "seed", "seeds", "trials", "out", "frames"};
  EXPECT_EQ(nearest("trial", flags), "trials");
  EXPECT_EQ(nearest("seds", flags), "seeds");
  EXPECT_EQ(nearest("ab", std::vector<std::string>{"ax", "ay"}), "ax");  // both 1 away: the earlier
  EXPECT_EQ(nearest("frame", flags), "frames");
  EXPECT_EQ(nearest("ot", flags), "out");
  EXPECT_EQ(nearest("frmes", flags), "frames");
  EXPECT_EQ(nearest("tirals", flags), "trials");  // two slips
}

TEST(Nearest, NothingCloseGivesNothing) {
  const std::vector<std::string> flags{"set", "seed", "trials", "out"};
  EXPECT_EQ(nearest("xyz", flags), "");         // 3 away from set, no closer than its own length
  EXPECT_EQ(nearest("x", flags), "");           // one character matches nothing
  EXPECT_EQ(nearest("completely", flags), "");  // far from every one
  EXPECT_EQ(nearest("anything", {}), "");
}

TEST(Nearest, APrefixOfACandidateFindsItWhenTheDistanceIsLarge) {
  const std::vector<std::string> flags{"set", "out", "init-network"};
  EXPECT_EQ(nearest("init", flags), "init-network");  // 3 from set and from out, but the start of this one
  EXPECT_EQ(nearest("learning.sigal", std::vector<std::string>{"learning.eta", "learning.signal"}),
            "learning.signal");
}

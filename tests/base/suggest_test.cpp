// Tests of base/suggest.h: the edit distance's closed forms, and which known names a typo, a
// missing parent, a wrong parent or a truncated name finds.
#include "cac/base/suggest.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace cac {
namespace {

TEST(EditDistance, CountsSingleCharacterEdits) {
  EXPECT_EQ(edit_distance("", ""), 0U);
  EXPECT_EQ(edit_distance("abc", ""), 3U);
  EXPECT_EQ(edit_distance("", "abc"), 3U);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3U);
  EXPECT_EQ(edit_distance("a_max", "amax"), 1U);
  EXPECT_EQ(edit_distance("flaw", "lawn"), 2U);
  // Symmetric, and zero only for equal strings.
  EXPECT_EQ(edit_distance("noise", "noise_std"), edit_distance("noise_std", "noise"));
  EXPECT_EQ(edit_distance("noise", "noise_std"), 4U);
  EXPECT_GT(edit_distance("ab", "ba"), 0U);
}

const std::vector<std::string> kKeys{"agent.actor.noise_std",
                                     "agent.actor.hidden_units",
                                     "agent.critic.hidden_units",
                                     "agent.critic.gamma",
                                     "agent.asace.gamma",
                                     "agent.asace.noise_std",
                                     "task.a_max",
                                     "task.f_max",
                                     "task.substeps"};

TEST(NearestNames, FindsTyposTruncationsAndWrongParents) {
  // Truncated: the known last segment starts with the typed one; the same parent first.
  EXPECT_EQ(nearest_names("agent.actor.noise", kKeys),
            (std::vector<std::string>{"agent.actor.noise_std", "agent.asace.noise_std"}));
  // A typo, under its parent and (by the last segment) under the other one.
  EXPECT_EQ(nearest_names("agent.critic.hiden_units", kKeys),
            (std::vector<std::string>{"agent.critic.hidden_units", "agent.actor.hidden_units"}));
  EXPECT_EQ(nearest_names("task.amax", kKeys).front(), "task.a_max");
  // The parent missing: found by the last segment.
  EXPECT_EQ(nearest_names("substeps", kKeys), (std::vector<std::string>{"task.substeps"}));
  // Nothing near: no suggestion at all rather than a random one.
  EXPECT_TRUE(nearest_names("zzzzzzzz", kKeys).empty());
  EXPECT_TRUE(nearest_names("agent.nope", kKeys).empty());
}

TEST(NearestNames, ListsAtMostTheLimitAndNeverTheNameItself) {
  const auto near = nearest_names("agent.gamma", kKeys);
  // Both are the typed segment exactly; the whole-name distance breaks the tie.
  EXPECT_EQ(near, (std::vector<std::string>{"agent.asace.gamma", "agent.critic.gamma"}));
  EXPECT_EQ(nearest_names("agent.gamma", kKeys, 1).size(), 1U);
  const std::vector<std::string> many{"ab1", "ab2", "ab3", "ab4", "ab5"};
  EXPECT_EQ(nearest_names("ab", many).size(), kMaxSuggestions);
  EXPECT_TRUE(nearest_names("ab1", {"ab1"}).empty());
  // A name this long is no typo (and would cost its length times every key's).
  EXPECT_TRUE(nearest_names(std::string(100000, 'a') + ".ab", many).empty());
}

TEST(DidYouMean, FormatsOneTwoOrThreeNames) {
  EXPECT_EQ(did_you_mean("task.amax", {"task.a_max"}), " (did you mean task.a_max?)");
  EXPECT_EQ(did_you_mean("agent.gamma", kKeys),
            " (did you mean agent.asace.gamma or agent.critic.gamma?)");
  EXPECT_EQ(did_you_mean("ab", {"ab1", "ab2", "ab3", "ab4"}), " (did you mean ab1, ab2 or ab3?)");
  EXPECT_EQ(did_you_mean("zzzzzzzz", kKeys), "");
}

}  // namespace
}  // namespace cac

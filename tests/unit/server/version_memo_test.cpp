// VersionMemo (server/data/version_memo.hpp): a value built once per version and digest, at most
// `capacity` kept (least recently used out), nothing kept for a build that throws or at capacity 0,
// a library's or a skill's entries dropped by forget, and a build that a forget overtook
// (forget called from inside the build: the race, interleaved by hand) not kept after it.
#include <gtest/gtest.h>

#include <stdexcept>

#include "server/data/version_memo.hpp"

using mimic::server::VersionMemo;

namespace {

struct Counted {
  int builds = 0;
  int operator()() { return ++builds; }
};

}  // namespace

TEST(VersionMemo, BuildsOncePerVersionAndDigestAndKeepsAtMostItsCapacity) {
  VersionMemo<int> memo(2);
  Counted make;
  EXPECT_EQ(*memo.get({"lib", "a", 1, "d1"}, make), 1);
  EXPECT_EQ(*memo.get({"lib", "a", 1, "d1"}, make), 1);  // kept
  EXPECT_EQ(*memo.get({"lib", "a", 1, "d2"}, make), 2);  // learned again at its number: another digest
  EXPECT_EQ(*memo.get({"lib", "a", 1, "d1"}, make), 1);  // the most recent now
  EXPECT_EQ(*memo.get({"lib", "b", 1, "d1"}, make), 3);  // a third: d2, least recently used, goes
  EXPECT_EQ(memo.size(), 2u);
  EXPECT_EQ(*memo.get({"lib", "a", 1, "d2"}, make), 4);
  EXPECT_THROW(memo.get({"lib", "c", 1, "d"}, [] { return (throw std::runtime_error("no"), 0); }), std::runtime_error);
  EXPECT_EQ(*memo.get({"lib", "c", 1, "d"}, make), 5);  // the failed build kept nothing
  VersionMemo<int> none(0);
  none.get({"lib", "a", 1, "d"}, make);
  EXPECT_EQ(*none.get({"lib", "a", 1, "d"}, make), 7);
  EXPECT_EQ(none.size(), 0u);
}

TEST(VersionMemo, ForgetsALibraryOrOneSkill) {
  VersionMemo<int> memo(8);
  Counted make;
  for (const char* lib : {"x", "y"})
    for (const char* skill : {"a", "b"}) memo.get({lib, skill, 1, "d"}, make);
  memo.forget("x", std::string("a"));
  EXPECT_EQ(memo.size(), 3u);
  EXPECT_EQ(*memo.get({"x", "b", 1, "d"}, make), 2);  // still kept
  EXPECT_EQ(*memo.get({"x", "a", 1, "d"}, make), 5);  // built again
  memo.forget("x", std::nullopt);
  EXPECT_EQ(memo.size(), 2u);  // y's two
  EXPECT_EQ(*memo.get({"y", "a", 1, "d"}, make), 3);
}

// A request still parsing a version when this instance deletes its skill (or library) must not
// put the entry back after the delete's forget: the next request builds afresh.
TEST(VersionMemo, ABuildAForgetOvertookIsNotKept) {
  for (const std::optional<std::string>& skill : {std::optional<std::string>("a"), std::optional<std::string>()}) {
    VersionMemo<int> memo(8);
    Counted make;
    const auto overtaken = [&] {
      memo.forget("lib", skill);  // the delete, landing while this build runs
      return make();
    };
    EXPECT_EQ(*memo.get({"lib", "a", 1, "d"}, overtaken), 1);  // its caller still gets its value
    EXPECT_EQ(memo.size(), 0u);
    EXPECT_EQ(*memo.get({"lib", "a", 1, "d"}, make), 2);  // not kept: built again
    EXPECT_EQ(*memo.get({"lib", "a", 1, "d"}, make), 2);  // and that one, begun after the forget, kept
    EXPECT_EQ(memo.size(), 1u);
  }
}

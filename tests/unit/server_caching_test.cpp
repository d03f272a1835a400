// HTTP caching below the socket: entity tags, If-None-Match as RFC 9110 reads it, the 304.
#include <gtest/gtest.h>

#include "server/caching.hpp"

namespace mimic::server {
namespace {

Request with_if_none_match(const std::string& value) {
  Request r;
  r.headers.set(http::field::if_none_match, value);
  return r;
}

TEST(ServerCaching, EntityTagsAreQuotedAndTellPartsApart) {
  const std::string tag = entity_tag({"digest", "json"});
  EXPECT_EQ(tag.size(), 18u);
  EXPECT_EQ(tag.front(), '"');
  EXPECT_EQ(tag.back(), '"');
  EXPECT_EQ(tag, entity_tag({"digest", "json"}));
  EXPECT_NE(tag, entity_tag({"digest", "csv"}));
  EXPECT_NE(entity_tag({"ab", "c"}), entity_tag({"a", "bc"}));
}

TEST(ServerCaching, IfNoneMatchListsWeakTagsAndTheWildcard) {
  const std::string tag = "\"0123456789abcdef\"";
  EXPECT_TRUE(none_match(with_if_none_match(tag), tag));
  EXPECT_TRUE(none_match(with_if_none_match("W/" + tag), tag));
  EXPECT_TRUE(none_match(with_if_none_match("\"x\", " + tag + " ,\"y\""), tag));
  EXPECT_TRUE(none_match(with_if_none_match("*"), tag));
  EXPECT_FALSE(none_match(with_if_none_match("\"x\""), tag));
  EXPECT_FALSE(none_match(with_if_none_match("0123456789abcdef"), tag));  // unquoted: another tag
  EXPECT_FALSE(none_match(Request{}, tag));
}

TEST(ServerCaching, NotModifiedCarriesTheTagAndNoBody) {
  const std::string tag = entity_tag({"v"});
  const auto r = not_modified(with_if_none_match(tag), tag, kCacheImmutable);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, http::status::not_modified);
  EXPECT_TRUE(r->body.empty());
  EXPECT_EQ(r->headers.at("ETag"), tag);
  EXPECT_EQ(r->headers.at("Cache-Control"), kCacheImmutable);
  EXPECT_FALSE(not_modified(with_if_none_match("\"other\""), tag, kCacheImmutable));
}

TEST(ServerCaching, TheCanonicalQueryIsInKeyOrder) {
  Request a, b;
  a.query = {{"start", "0,0,0"}, {"goal", "1,1,1"}};
  b.query = {{"goal", "1,1,1"}, {"start", "0,0,0"}};
  EXPECT_EQ(canonical_query(a), canonical_query(b));
  EXPECT_EQ(canonical_query(a), "goal=1,1,1&start=0,0,0&");
}

}  // namespace
}  // namespace mimic::server

// HTTP caching below the socket: entity tags, If-None-Match as RFC 9110 reads it, the 304.
#include <gtest/gtest.h>

#include "server/http/caching.hpp"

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
  EXPECT_NE(entity_tag({"a", ""}), entity_tag({"", "a"}));
}

TEST(ServerCaching, IfNoneMatchListsWeakTagsAndTheWildcard) {
  const std::string tag = "\"0123456789abcdef\"";
  EXPECT_TRUE(if_none_match_hits(with_if_none_match(tag), tag));
  EXPECT_TRUE(if_none_match_hits(with_if_none_match("W/" + tag), tag));
  EXPECT_TRUE(if_none_match_hits(with_if_none_match("\"x\", " + tag + " ,\"y\""), tag));
  EXPECT_TRUE(if_none_match_hits(with_if_none_match("*"), tag));
  EXPECT_FALSE(if_none_match_hits(with_if_none_match("\"x\""), tag));
  EXPECT_FALSE(if_none_match_hits(with_if_none_match("0123456789abcdef"), tag));  // unquoted: another tag
  EXPECT_FALSE(if_none_match_hits(Request{}, tag));
}

TEST(ServerCaching, NotModifiedCarriesTheTagAndNoBody) {
  const std::string tag = entity_tag({"v"});
  const auto r = not_modified(with_if_none_match(tag), tag, true);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, http::status::not_modified);
  EXPECT_TRUE(r->body.empty());
  EXPECT_EQ(r->headers.at("ETag"), tag);
  EXPECT_EQ(r->headers.at("Cache-Control"), "no-cache");
  EXPECT_EQ(r->headers.at("Vary"), "Accept");  // the format came from Accept
  EXPECT_EQ(not_modified(with_if_none_match(tag), tag, false)->headers.count("Vary"), 0u);
  EXPECT_FALSE(not_modified(with_if_none_match("\"other\""), tag, true));
}

TEST(ServerCaching, TheCanonicalQueryIsOneToOne) {
  // Keys and values holding the separators a plain "k=v&" join would confuse.
  Request a, b, c;
  a.query = {{"a", "b=c"}};
  b.query = {{"a=b", "c"}};
  c.query = {{"a", "b"}, {"c", ""}};
  EXPECT_NE(canonical_query(a), canonical_query(b));
  EXPECT_NE(canonical_query(a), canonical_query(c));
  EXPECT_NE(canonical_query(b), canonical_query(c));
  EXPECT_EQ(canonical_query(a), "1:a3:b=c");
}

}  // namespace
}  // namespace mimic::server

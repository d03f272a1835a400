// The server's request parsing below the socket: request targets, percent-escapes, typed query
// values and path ids, each error a 4xx naming the field.
#include <gtest/gtest.h>

#include <functional>

#include "server/http/query.hpp"

namespace mimic::server {
namespace {

// The ApiError `f` throws (status, field), or a test failure when it throws none.
ApiError error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ApiError& e) {
    return e;
  }
  ADD_FAILURE() << "no ApiError";
  return ApiError(http::status::ok, "", "");
}

Request with_query(const std::string& target) {
  Request r;
  parse_target(target, r);
  return r;
}

TEST(ServerQuery, TargetSplitsIntoDecodedPathAndQuery) {
  const Request r = with_query("/v1/libraries/a%20b/skills?start=0.4,-0.2,0.2&name=x+y&flag");
  EXPECT_EQ(r.path, "/v1/libraries/a b/skills");
  EXPECT_EQ(r.query.at("start"), "0.4,-0.2,0.2");
  EXPECT_EQ(r.query.at("name"), "x y");  // '+' is a space in a query only
  EXPECT_EQ(r.query.at("flag"), "");
  EXPECT_EQ(with_query("/a+b").path, "/a+b");
}

TEST(ServerQuery, MalformedTargetsAreBadRequests) {
  EXPECT_EQ(error_of([] { with_query("/v1/x%2"); }).status(), http::status::bad_request);
  EXPECT_EQ(error_of([] { with_query("/v1/x%zz"); }).status(), http::status::bad_request);
  EXPECT_EQ(error_of([] { with_query("/v1/x%00"); }).status(), http::status::bad_request);  // NUL
  EXPECT_EQ(error_of([] { with_query("v1/x"); }).status(), http::status::bad_request);
  const ApiError twice = error_of([] { with_query("/v1/x?dt=0.1&dt=0.2"); });
  EXPECT_EQ(twice.status(), http::status::bad_request);
  EXPECT_EQ(twice.field(), "dt");
}

TEST(ServerQuery, NumbersAndPointsAreFiniteAndWithinBounds) {
  const Request r = with_query("/t?dt=0.01&big=2e9&nan=nan&start=0.4,-0.2,%2B0.2&short=1,2&far=0,0,11&q=1,0,0,0&zero=0,0,0,0&n=7&x=7.5");
  const QueryReader q(r);
  EXPECT_DOUBLE_EQ(*q.number("dt", 1e-4, 1), 0.01);
  EXPECT_FALSE(q.number("absent", 0, 1).has_value());
  EXPECT_EQ(error_of([&] { q.number("big", 0, 10); }).field(), "big");
  EXPECT_EQ(error_of([&] { q.number("nan", 0, 10); }).field(), "nan");
  EXPECT_TRUE(q.point("start", 10)->isApprox(Vec3(0.4, -0.2, 0.2)));  // an encoded "+": a raw one is a space
  EXPECT_EQ(error_of([&] { q.point("short", 10); }).field(), "short");
  EXPECT_EQ(error_of([&] { q.point("far", 10); }).field(), "far");
  EXPECT_TRUE(q.quaternion("q")->isApprox(Quat::Identity()));
  EXPECT_EQ(error_of([&] { q.quaternion("zero"); }).field(), "zero");
  EXPECT_EQ(*q.integer("n", 1, 10), 7);
  EXPECT_EQ(error_of([&] { q.integer("x", 1, 10); }).field(), "x");
  EXPECT_EQ(error_of([&] { q.integer("n", 8, 10); }).field(), "n");
}

TEST(ServerQuery, PathIdsAreDecimalPositiveOrNotFound) {
  Request r;
  r.params["id"] = "42";
  EXPECT_EQ(path_id(r, "id", "demo"), 42);
  for (const char* bad : {"0", "-1", "+1", " 1", "1x", "", "0x10", "99999999999999999999"}) {
    r.params["id"] = bad;
    const ApiError e = error_of([&] { path_id(r, "id", "demo"); });
    EXPECT_EQ(e.status(), http::status::not_found) << bad;
    EXPECT_EQ(std::string(e.what()), "no demo '" + std::string(bad) + "'");
  }
}

}  // namespace
}  // namespace mimic::server

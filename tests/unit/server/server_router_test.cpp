// Routing below the socket: patterns with {parameters}, 404 for unknown paths, 405 with Allow for
// a known path under another method, HEAD by the GET route, the matched pattern reported for
// metrics; error replies as RFC 9457 problem documents.
#include <gtest/gtest.h>

#include "server/http/router.hpp"

namespace mimic::server {
namespace {

Response echo(Request& r) {
  std::string body;
  for (const auto& [k, v] : r.params) body += k + "=" + v + ";";
  return {http::status::ok, "text/plain", body, {}};
}

Request request(http::verb method, const std::string& path) {
  Request r;
  r.method = method;
  r.path = path;
  return r;
}

class ServerRouter : public ::testing::Test {
 protected:
  void SetUp() override {
    router.add(http::verb::get, "/v1/libraries", echo);
    router.add(http::verb::get, "/v1/libraries/{lib}/skills/{skill}/versions/{n}", echo);
    router.add(http::verb::put, "/v1/libraries/{lib}/skills/{skill}/aliases/{alias}", echo);
    router.add(http::verb::delete_, "/v1/libraries/{lib}/skills/{skill}/aliases/{alias}", echo);
  }
  Router router;
  std::string route;
};

TEST_F(ServerRouter, HeadIsAnsweredByTheGetRoute) {
  Request r = request(http::verb::head, "/v1/libraries/lab/skills/pick/versions/3");
  EXPECT_EQ(router.dispatch(r, route).body, "lib=lab;n=3;skill=pick;");  // the transport drops it
  Request put_only = request(http::verb::head, "/v1/libraries/lab/skills/pick/aliases/stable");
  EXPECT_EQ(router.dispatch(put_only, route).status, http::status::method_not_allowed);
}

TEST_F(ServerRouter, FillsThePatternsParameters) {
  Request r = request(http::verb::get, "/v1/libraries/lab/skills/pick/versions/3");
  EXPECT_EQ(router.dispatch(r, route).body, "lib=lab;n=3;skill=pick;");
  EXPECT_EQ(route, "/v1/libraries/{lib}/skills/{skill}/versions/{n}");
}

TEST_F(ServerRouter, UnknownPathsAndEmptySegmentsAreNotFound) {
  for (const char* path : {"/v1/nothing", "/v1/libraries/lab", "/v1/libraries//skills/pick/versions/3",
                           "/v1/libraries/lab/skills/pick/versions/3/extra", "/v1/libraries/"}) {
    Request r = request(http::verb::get, path);
    try {
      router.dispatch(r, route);
      ADD_FAILURE() << path << " was routed";
    } catch (const ApiError& e) {
      EXPECT_EQ(e.status(), http::status::not_found) << path;
      EXPECT_EQ(route, "unmatched");
    }
  }
}

TEST_F(ServerRouter, AnotherMethodIsNotAllowedAndSaysWhichAre) {
  Request r = request(http::verb::post, "/v1/libraries/lab/skills/pick/aliases/stable");
  const Response res = router.dispatch(r, route);
  EXPECT_EQ(res.status, http::status::method_not_allowed);
  EXPECT_EQ(res.headers.at("Allow"), "PUT, DELETE");
  EXPECT_NE(res.body.find("method_not_allowed"), std::string::npos);
  EXPECT_EQ(route, "/v1/libraries/{lib}/skills/{skill}/aliases/{alias}");
}

TEST(ServerErrors, AreProblemDocumentsWithCodeAndField) {
  const Response res = error_response(http::status::bad_request, "invalid_parameter", "dt must be positive", "dt");
  EXPECT_EQ(res.content_type, "application/problem+json");
  const Json p = Json::parse(res.body);
  EXPECT_EQ(p["type"], "urn:mimic:problem:invalid_parameter");
  EXPECT_EQ(p["title"], "Bad Request");
  EXPECT_EQ(p["status"], 400);
  EXPECT_EQ(p["detail"], "dt must be positive");
  EXPECT_EQ(p["code"], "invalid_parameter");
  EXPECT_EQ(p["field"], "dt");
  EXPECT_TRUE(Json::parse(error_response(http::status::not_found, "not_found", "no such skill").body)["field"].is_null());
}

}  // namespace
}  // namespace mimic::server

// The HTTP face's header rules (server/http/request_policy.hpp), below the socket: framing by
// Transfer-Encoding (RFC 9112, 6.3), and the Host and Origin of writes.
#include <gtest/gtest.h>

#include "server/http/request_policy.hpp"

using namespace mimic::server;

namespace {

http::fields te(std::initializer_list<const char*> values) {
  http::fields f;
  for (const char* v : values) f.insert(http::field::transfer_encoding, v);
  return f;
}

Request write(const std::string& host, const std::string& origin = "", http::verb method = http::verb::post,
              const std::string& path = "/v1/libraries") {
  Request r;
  r.method = method;
  r.path = path;
  if (!host.empty()) r.headers.set(http::field::host, host);
  if (!origin.empty()) r.headers.set(http::field::origin, origin);
  return r;
}

int status(const std::optional<Response>& r) { return r ? static_cast<int>(r->status) : 0; }

const OriginPolicy kPolicy = [] {
  OriginPolicy p = OriginPolicy::from({"robot.lab"}, {"http://dashboard.lab:3000"});
  p.machine_name = "robot-pc";
  return p;
}();

}  // namespace

TEST(Framing, OnlyAFinalChunkedCodingFramesABody) {
  EXPECT_EQ(status(check_framing(te({}))), 0);
  EXPECT_EQ(status(check_framing(te({"chunked"}))), 0);
  EXPECT_EQ(status(check_framing(te({"Chunked "}))), 0);
  // Read as "no body", each of these would let the body run as the next request.
  for (const auto& bad : {te({"xchunked"}), te({"chunked, identity"}), te({"identity"}), te({"chunked", "identity"}), te({""})})
    EXPECT_EQ(status(check_framing(bad)), 400);
  EXPECT_EQ(status(check_framing(te({"gzip, chunked"}))), 501);  // framed, but a coding we do not undo
  http::fields both = te({"chunked"});
  both.set(http::field::content_length, "5");
  EXPECT_EQ(status(check_framing(both)), 400);
}

TEST(Origins, ReadsAreNotChecked) {
  EXPECT_FALSE(check_origin(write("evil.example", "http://evil.example", http::verb::get), kPolicy));
  // The batch of trajectories is a read sent as a POST.
  EXPECT_FALSE(check_origin(write("evil.example", "", http::verb::post, "/v1/libraries/a/skills/b/trajectories"), kPolicy));
}

TEST(Origins, AWriteNamesThisServerInHost) {
  for (const char* host : {"127.0.0.1:8080", "[::1]:8080", "10.0.0.7", "localhost:8080", "app.localhost", "robot-pc:8080",
                           "ROBOT.lab:9000"})
    EXPECT_FALSE(check_origin(write(host), kPolicy)) << host;
  const auto rebound = check_origin(write("evil.example:8080"), kPolicy);
  EXPECT_EQ(status(rebound), 403);
  EXPECT_EQ(rebound->body.find("--allowed-hosts evil.example") != std::string::npos, true) << rebound->body;
  EXPECT_EQ(status(check_origin(write(""), kPolicy)), 400);
  EXPECT_FALSE(check_origin(write("anything.at.all"), OriginPolicy::from({"*"}, {})));
}

TEST(Origins, AWriteFromAPageComesFromThisServersOwn) {
  EXPECT_FALSE(check_origin(write("127.0.0.1:8080", "http://127.0.0.1:8080"), kPolicy));
  EXPECT_FALSE(check_origin(write("robot.lab", "http://robot.lab:80"), kPolicy));  // the default port either way
  EXPECT_FALSE(check_origin(write("127.0.0.1:8080", "http://dashboard.lab:3000"), kPolicy));
  for (const char* origin : {"http://evil.example", "http://127.0.0.1:8081", "null", "https://127.0.0.1:8080x"}) {
    const auto refused = check_origin(write("127.0.0.1:8080", origin), kPolicy);
    EXPECT_EQ(status(refused), 403) << origin;
    EXPECT_NE(refused->body.find("\"field\":\"Origin\""), std::string::npos);
  }
  Request fetched = write("127.0.0.1:8080");
  fetched.headers.set("Sec-Fetch-Site", "cross-site");
  EXPECT_EQ(status(check_origin(fetched, kPolicy)), 403);
  fetched.headers.set("Sec-Fetch-Site", "same-origin");
  EXPECT_FALSE(check_origin(fetched, kPolicy));
}

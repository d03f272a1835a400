// Content negotiation below the socket (RFC 9110 12.5.1): q-values, wildcards, the most specific
// range deciding, q=0 as a refusal, 406 naming Accept.
#include <gtest/gtest.h>

#include "server/http/negotiation.hpp"

namespace mimic::server {
namespace {

const std::vector<Offer> kTrajectory = {
    {"json", "application/json"}, {"csv", "text/csv"}, {"msgpack", "application/msgpack"}, {"svg", "image/svg+xml"}};

TEST(ServerNegotiation, PicksThePreferredOffer) {
  EXPECT_EQ(negotiate("", kTrajectory), "json");
  EXPECT_EQ(negotiate("*/*", kTrajectory), "json");
  EXPECT_EQ(negotiate("text/csv", kTrajectory), "csv");
  EXPECT_EQ(negotiate("TEXT/CSV; charset=utf-8", kTrajectory), "csv");
  EXPECT_EQ(negotiate("text/csv;q=0.5, application/json", kTrajectory), "json");
  EXPECT_EQ(negotiate("application/json;q=0.2, image/*;q=0.9", kTrajectory), "svg");
  // A browser: everything at q=0.8 through */*, so the route's first format.
  EXPECT_EQ(negotiate("text/html,application/xhtml+xml,application/xml;q=0.9,*/*;q=0.8", kTrajectory), "json");
}

TEST(ServerNegotiation, TheMostSpecificRangeDecidesAndZeroRefuses) {
  EXPECT_EQ(negotiate("application/json;q=0, */*", kTrajectory), "csv");
  EXPECT_FALSE(acceptable("text/csv;q=0, */*", "text/csv"));
  EXPECT_TRUE(acceptable("text/csv;q=0, */*", "application/json"));
  EXPECT_TRUE(acceptable("", "application/json"));
  EXPECT_TRUE(acceptable("application/*", "application/json; charset=utf-8"));
  EXPECT_FALSE(acceptable("image/png", "application/json"));
  EXPECT_EQ(negotiate("image/png, text/html", kTrajectory), "");
}

TEST(ServerNegotiation, NothingAcceptableIsA406NamingAccept) {
  Request r;
  r.headers.set(http::field::accept, "image/png");
  try {
    negotiate_or_406(r, kTrajectory);
    FAIL();
  } catch (const ApiError& e) {
    EXPECT_EQ(e.status(), http::status::not_acceptable);
    EXPECT_EQ(e.field(), "Accept");
    EXPECT_NE(std::string(e.what()).find("text/csv"), std::string::npos);
  }
}

}  // namespace
}  // namespace mimic::server

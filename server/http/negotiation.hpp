#pragma once
// Content negotiation by Accept (RFC 9110 12.5.1): media ranges with q-values, wildcards
// (*/* and type/*), q=0 as "not this". A route that serves several formats picks the one the
// client prefers; a reply the client does not accept is a 406 naming Accept.
#include <string>
#include <vector>

#include "server/http/api.hpp"

namespace mimic::server {

struct Offer {
  std::string format;      // the route's name for it ("json", "csv", ...)
  std::string media_type;  // "application/json"
};

// The preferred offer: the highest q, ties to the offers' order (the first offer for an absent or
// empty Accept). Empty when nothing offered is acceptable.
std::string negotiate(const std::string& accept, const std::vector<Offer>& offers);

// negotiate() on the request's Accept; throws a 406 ApiError naming Accept (and listing what the
// route serves) when nothing offered is acceptable.
std::string negotiate_or_406(const Request& r, const std::vector<Offer>& offers);

// Whether `media_type` (parameters ignored) is acceptable; true for an absent Accept.
bool acceptable(const std::string& accept, const std::string& media_type);

}  // namespace mimic::server

// The web face: the single page at / and its files at /ui/<name> (server/web/, docs/web.md).
// They hold no data, so they need no token: the page asks for one when the API refuses it.
#include "server/http/caching.hpp"
#include "server/routes/routes.hpp"
#include "server/routes/web_assets.hpp"

namespace mimic::server {
namespace {

// Scripts, styles and images from this server only, nothing inline, no framing; connections to
// this server only (the API). blob: images are frames and figures fetched with the token.
constexpr const char* kContentSecurityPolicy =
    "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' blob: data:; connect-src 'self'; "
    "font-src 'self'; manifest-src 'self'; base-uri 'none'; form-action 'self'; frame-ancestors 'none'";

Response asset_response(const Request& r, const WebAsset& asset) {
  const std::string etag(asset.etag);
  Response res;
  if (auto hit = not_modified(r, etag, false)) {
    res = *hit;
  } else {
    res = Response{http::status::ok, std::string(asset.content_type), std::string(asset.body), {}};
    set_cache_headers(res, etag, false);  // no-cache: a new build's files are fetched at once
  }
  res.headers["Content-Security-Policy"] = kContentSecurityPolicy;
  res.headers["X-Content-Type-Options"] = "nosniff";
  res.headers["Referrer-Policy"] = "no-referrer";
  res.headers["X-Frame-Options"] = "DENY";
  return res;
}

}  // namespace

void add_web_routes(Router& router, App&) {
  router.add(http::verb::get, "/", [](Request& r) { return asset_response(r, *find_web_asset("index.html")); });
  router.add(http::verb::get, "/ui/{file}", [](Request& r) {
    const WebAsset* asset = find_web_asset(r.param("file"));
    if (!asset) throw ApiError(http::status::not_found, "not_found", "no file '" + r.param("file") + "' in the web face", "file");
    return asset_response(r, *asset);
  });
}

}  // namespace mimic::server

// API tokens: issued, listed and revoked by an admin token (server/app/auth.hpp, docs/api.md#tokens).
#include "server/routes/routes.hpp"

namespace mimic::server {
namespace {

Json token_view(const storage::TokenRow& t) {
  return {{"id", t.id},
          {"name", t.name},
          {"scope", t.scope},
          {"created_at", t.created_at},
          {"revoked_at", t.revoked_at ? Json(*t.revoked_at) : Json(nullptr)}};
}

// Tokens mean something only when the server asks for them.
void require_auth(App& app) {
  if (!app.auth().enabled())
    throw ApiError(http::status::conflict, "auth_disabled",
                   "this server runs without --token: no request needs a token, so none is issued");
}

}  // namespace

void add_token_routes(Router& router, App& app) {
  router.add(http::verb::post, "/v1/tokens", [&app](Request& r) {
    require_auth(app);
    const Json body = json_body(r);
    if (!body.is_object()) throw ApiError(http::status::bad_request, "invalid_field", "the body must be an object", "body");
    for (const auto& [key, value] : body.items())
      if (key != "name" && key != "scope")
        throw ApiError(http::status::bad_request, "unknown_field", "unknown field '" + key + "' (name, scope)", key);
    const std::string name = text_field(body, "name", "", 200);
    if (name.empty()) throw ApiError(http::status::bad_request, "invalid_field", "name is required: who or what holds the token", "name");
    const auto scope = parse_scope(text_field(body, "scope", "", 16));
    if (!scope) throw ApiError(http::status::bad_request, "invalid_field", "scope must be read, write or admin", "scope");
    const auto issued = app.auth().issue(name, *scope);
    Json j = token_view(issued.row);
    j["token"] = issued.token;
    Response res = json_response(http::status::created, j);
    res.headers["Location"] = "/v1/tokens/" + issued.row.id;
    res.headers["Cache-Control"] = "no-store";  // a secret
    return res;
  });
  router.add(http::verb::get, "/v1/tokens", [&app](Request&) {
    require_auth(app);
    Json items = Json::array();
    for (const auto& t : app.store().tokens()) items.push_back(token_view(t));
    return json_response(http::status::ok, {{"tokens", items}});
  });
  router.add(http::verb::delete_, "/v1/tokens/{id}", [&app](Request& r) {
    require_auth(app);
    app.auth().revoke(r.param("id"));
    return Response{http::status::no_content, "", "", {}};
  });
}

}  // namespace mimic::server

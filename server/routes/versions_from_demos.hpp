#pragma once
// POST /v1/libraries/{lib}/skills/{skill}/versions with demos: [ids] (docs/promp.md, docs/api.md):
// one version learned from several extracted demos, their distribution stored beside it. Learning
// from extracted demos takes milliseconds (bench_promp), so it is done in the request, not as a job:
// the reply is the version (201), or the identical one an earlier request made (200).
#include <string>

#include "server/app/app.hpp"

namespace mimic::server {

// Throws ApiError: 400 naming demos, params or exclude_outliers; 404 (a library or demo); 409
// (a demo failed or not yet extracted, naming demos); 422 naming the field learning refuses.
Response learn_version_from_demos(App& app, const std::string& library, const std::string& skill, const Json& body);

}  // namespace mimic::server

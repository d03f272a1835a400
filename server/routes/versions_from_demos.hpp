#pragma once
// POST /v1/libraries/{lib}/skills/{skill}/versions with demos: [ids] (docs/promp.md, docs/api.md):
// one version learned from several extracted demos, their distribution stored beside it. Learned
// as one demo's version is, by a job (server/jobs/learn_from_demos.hpp) under the workers' limits:
// the reply is 202 with the job (GET /v1/jobs/{id} follows it to its version), or 200 with the
// identical version an earlier request made. What the request itself can tell is checked here,
// before anything is queued.
#include <string>

#include "server/app/app.hpp"

namespace mimic::server {

// Throws ApiError: 400 naming demos, params or exclude_outliers; 404 for the library, or naming
// demos for a demo that does not exist; 409 (a demo failed or not yet extracted, naming demos);
// 422 naming formulation; 503 when the job queue is full.
Response learn_version_from_demos(App& app, const std::string& library, const std::string& skill, const Json& body);

}  // namespace mimic::server

#pragma once
// GET /v1/libraries/{lib}/skills/{skill}/versions/{n}/aligned_demos (docs/promp.md#time-alignment,
// docs/api.md): the demos a version was learned from, each prepared as learning prepared it (with
// the version's params) and aligned in time as learning aligned them (learn/promp/time_alignment),
// on the common clock: what the web explorer draws behind the served band. Every input is aligned,
// an outlier left out by exclude_outliers too, so each is seen where it lies against the others.
#include "server/app/app.hpp"

namespace mimic::server {

// 404 (the version), 422 no_distribution naming version for a version learned from one demo.
// Registered by add_aligned_demo_routes (routes.hpp).
Response aligned_demos(App& app, const std::string& library, const std::string& skill, std::int64_t version);

}  // namespace mimic::server

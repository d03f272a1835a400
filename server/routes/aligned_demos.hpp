#pragma once
// GET /v1/libraries/{lib}/skills/{skill}/versions/{n}/aligned_demos (docs/promp.md#stored-and-served,
// docs/api.md): the demos a version was learned from as learning aligned them, read from its stored
// distribution (the worker keeps them there: server/jobs/learn_from_demos.cpp), on the learned
// clock: what the web explorer draws behind the served band. Every input, an outlier left out by
// exclude_outliers too (warped onto the learned reference), so each is seen where it lies.
#include "server/app/app.hpp"

namespace mimic::server {

// 404 (the version), 422 no_distribution naming version for a version with no aligned demos kept
// (learned from one demo, or imported from an export made before they were kept).
// Registered by add_aligned_demo_routes (routes.hpp).
Response aligned_demos(App& app, const std::string& library, const std::string& skill, std::int64_t version);

}  // namespace mimic::server

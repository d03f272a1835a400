#pragma once
// The API's routes, one file per resource, each registering its own on the App's routing table.
// add_routes() registers them all: what mimicd's main (and any harness driving the App) calls once
// the App is made, before a request is handled.
#include "server/app/app.hpp"
#include "server/http/router.hpp"

namespace mimic::server {

void add_routes(App& app);

void add_ops_routes(Router& r, App& app);         // ops.cpp: liveness, readiness, metrics, the build, the API description
void add_token_routes(Router& r, App& app);       // tokens.cpp
void add_demo_routes(Router& r, App& app);        // demos.cpp: uploads, demos, jobs, frames, tracks
void add_library_routes(Router& r, App& app);     // library.cpp: libraries, skills, versions, aliases
void add_trajectory_routes(Router& r, App& app);  // trajectory.cpp
void add_web_routes(Router& r, App& app);         // web.cpp: the web face's files
void add_aligned_demo_routes(Router& r, App& app);  // aligned_demos.cpp: a version's demos aligned in time

}  // namespace mimic::server

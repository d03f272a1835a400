#include "server/routes/routes.hpp"

namespace mimic::server {

void add_routes(App& app) {
  Router& r = app.router();
  add_ops_routes(r, app);
  add_token_routes(r, app);
  add_demo_routes(r, app);
  add_library_routes(r, app);
  add_trajectory_routes(r, app);
  add_aligned_demo_routes(r, app);
  add_web_routes(r, app);
}

}  // namespace mimic::server

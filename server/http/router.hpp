#pragma once
// Routes: a method and a path pattern with {parameters}, e.g.
// "/v1/libraries/{lib}/skills/{skill}/versions/{n}". Unknown paths give 404, known paths with
// another method 405 (with Allow).
#include <functional>
#include <string>
#include <vector>

#include "server/http/api.hpp"

namespace mimic::server {

using Handler = std::function<Response(Request&)>;

class Router {
 public:
  void add(http::verb method, const std::string& pattern, Handler handler);
  // Finds the route, fills request.params, runs the handler. Throws ApiError (404, 405).
  // `route_name` receives the matched pattern (for metrics), or "unmatched".
  Response dispatch(Request& request, std::string& route_name) const;
  struct Entry {
    http::verb method;
    std::string pattern;
    std::vector<std::string> segments;
    Handler handler;
  };
  const std::vector<Entry>& entries() const { return routes_; }

 private:
  std::vector<Entry> routes_;
};

}  // namespace mimic::server

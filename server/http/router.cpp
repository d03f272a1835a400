#include "server/http/router.hpp"

namespace mimic::server {
namespace {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> out;
  std::size_t start = 1;
  while (start <= path.size()) {
    std::size_t slash = path.find('/', start);
    if (slash == std::string::npos) slash = path.size();
    out.push_back(path.substr(start, slash - start));
    start = slash + 1;
  }
  return out;
}

bool match(const std::vector<std::string>& pattern, const std::vector<std::string>& path,
           std::map<std::string, std::string>& params) {
  if (pattern.size() != path.size()) return false;
  std::map<std::string, std::string> found;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    const std::string& p = pattern[i];
    if (p.size() > 2 && p.front() == '{' && p.back() == '}') {
      if (path[i].empty()) return false;
      found[p.substr(1, p.size() - 2)] = path[i];
    } else if (p != path[i]) {
      return false;
    }
  }
  params = std::move(found);
  return true;
}

}  // namespace

void Router::add(http::verb method, const std::string& pattern, Handler handler) {
  routes_.push_back({method, pattern, split_path(pattern), std::move(handler)});
}

Response Router::dispatch(Request& request, std::string& route_name) const {
  const auto segments = split_path(request.path);
  // HEAD is GET without the body (RFC 9110 9.3.2): the transport sends the headers only.
  const http::verb method = request.method == http::verb::head ? http::verb::get : request.method;
  std::string allowed;
  for (const Entry& e : routes_) {
    std::map<std::string, std::string> params;
    if (!match(e.segments, segments, params)) continue;
    if (e.method != method) {
      allowed += (allowed.empty() ? "" : ", ") + std::string(http::to_string(e.method));
      route_name = e.pattern;
      continue;
    }
    route_name = e.pattern;
    request.params = std::move(params);
    return e.handler(request);
  }
  if (!allowed.empty()) {
    Response r = error_response(http::status::method_not_allowed, "method_not_allowed",
                                std::string(http::to_string(request.method)) + " is not allowed here; use " + allowed);
    r.headers["Allow"] = allowed;
    return r;
  }
  route_name = "unmatched";
  throw ApiError(http::status::not_found, "not_found", "no such resource: " + request.path);
}

}  // namespace mimic::server

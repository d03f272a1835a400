// Operations: liveness, readiness, metrics and the API description.
#include "server/app.hpp"
#include "server/openapi_json.hpp"

namespace mimic::server {

void add_ops_routes(Router& router, App& app) {
  router.add(http::verb::get, "/healthz", [](Request&) { return json_response(http::status::ok, {{"status", "ok"}}); });
  router.add(http::verb::get, "/readyz", [&app](Request&) {
    if (app.draining())
      return error_response(http::status::service_unavailable, "draining", "mimicd is shutting down");
    app.store().job_counts();  // the database answers
    return json_response(http::status::ok, {{"status", "ready"}});
  });
  router.add(http::verb::get, "/metrics", [&app](Request&) {
    std::string extra = "# HELP mimic_jobs Jobs by state.\n# TYPE mimic_jobs gauge\n";
    for (const auto& [state, n] : app.store().job_counts())
      extra += "mimic_jobs{state=\"" + state + "\"} " + std::to_string(n) + "\n";
    extra += "# HELP mimic_jobs_active Jobs running on a worker now.\n# TYPE mimic_jobs_active gauge\n";
    extra += "mimic_jobs_active " + std::to_string(app.jobs().active()) + "\n";
    extra += "# HELP mimic_database_bytes Size of the SQLite database.\n# TYPE mimic_database_bytes gauge\n";
    extra += "mimic_database_bytes " + std::to_string(app.store().database_bytes()) + "\n";
    return Response{http::status::ok, "text/plain; version=0.0.4", app.metrics().render(extra), {}};
  });
  router.add(http::verb::get, "/v1/openapi.json",
             [](Request&) { return Response{http::status::ok, "application/json", std::string(openapi_json()), {}}; });
}

}  // namespace mimic::server

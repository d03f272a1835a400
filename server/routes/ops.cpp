// Operations: liveness, readiness, metrics, the build and the API description.
#include "core/build_info.hpp"
#include "server/routes/openapi_json.hpp"
#include "server/routes/routes.hpp"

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
    const BuildInfo& build = build_info();
    extra += "# HELP mimic_build_info The running build (always 1).\n# TYPE mimic_build_info gauge\n";
    extra += "mimic_build_info{version=\"" + build.version + "\",build_type=\"" + build.build_type + "\"} 1\n";
    extra += "# HELP mimic_job_worker_peak_rss_bytes The largest peak resident memory of a job's worker process since start.\n"
             "# TYPE mimic_job_worker_peak_rss_bytes gauge\n";
    extra += "mimic_job_worker_peak_rss_bytes " + std::to_string(app.jobs().peak_worker_rss()) + "\n";
    extra += app.jobs().metrics().render() + process_metrics();
    return Response{http::status::ok, "text/plain; version=0.0.4", app.metrics().render(extra), {}};
  });
  router.add(http::verb::get, "/v1/version", [](Request&) {
    const BuildInfo& b = build_info();
    return json_response(http::status::ok, {{"name", "mimicd"},
                                            {"version", b.version},
                                            {"build_type", b.build_type},
                                            {"compiler", b.compiler},
                                            {"skill_schema_version", b.skill_schema_version}});
  });
  router.add(http::verb::get, "/v1/openapi.json",
             [](Request&) { return Response{http::status::ok, "application/json", std::string(openapi_json()), {}}; });
}

}  // namespace mimic::server

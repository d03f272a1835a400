#include "client/commands/server/server_calls.hpp"

#include <chrono>
#include <thread>

#include "client/commands/commands.hpp"
#include "client/output.hpp"
#include "core/error.hpp"

namespace mimic::cli {

nlohmann::json call(HttpClient& c, const std::string& method, const std::string& target, const nlohmann::json& body) {
  const HttpReply reply = HttpClient::expect_ok(c.request(method, target, body.is_null() ? "" : body.dump()));
  return reply.body.empty() ? nlohmann::json::object() : reply.json();
}

nlohmann::json key_values(const std::vector<std::string>& pairs, const std::string& option) {
  nlohmann::json out = nlohmann::json::object();
  for (const std::string& kv : pairs) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError(option, "must be KEY=VALUE, got '" + kv + "'");
    out[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  return out;
}

nlohmann::json all_pages(HttpClient& c, const std::string& path, const std::string& key, const std::string& filter) {
  nlohmann::json items = nlohmann::json::array();
  std::string after;
  for (;;) {
    const nlohmann::json page = call(c, "GET", path + "?limit=1000" + (after.empty() ? "" : "&after=" + url_encode(after)) + filter);
    for (const nlohmann::json& item : page[key]) items.push_back(item);
    const nlohmann::json& next = page["next_after"];
    if (next.is_null()) return items;
    after = next.is_string() ? next.get<std::string>() : next.dump();
  }
}

nlohmann::json wait_for_job(HttpClient& c, long long id, int timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  const std::string job_path = "/v1/jobs/" + std::to_string(id);
  Progress progress("job " + std::to_string(id));
  while (std::chrono::steady_clock::now() < deadline) {
    const nlohmann::json job = call(c, "GET", job_path);
    const std::string state = job["state"];
    if (job["kind"] == "extract") {
      const nlohmann::json demo = call(c, "GET", "/v1/demos/" + std::to_string(job["demo"].get<long long>()));
      const auto total = demo["progress"]["frames_total"].get<std::uint64_t>();
      if (total > 0)
        progress.update(demo["progress"]["frames_done"].get<std::uint64_t>(), total, "frames", state);
      else
        progress.state(state);  // the frames are not counted yet
    } else {
      progress.state("learn " + state);
    }
    if (state == "done" || state == "failed") {
      progress.finish();
      if (state == "failed")
        throw ExitStatus{kExitTaskFailed, "job " + std::to_string(id) + " failed: " + job["error"].value("message", std::string("?"))};
      return job;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  progress.finish();
  throw ExitStatus{kExitTaskFailed, "job " + std::to_string(id) + " did not finish within " + std::to_string(timeout_s) + " s"};
}

nlohmann::json learned_version(HttpClient& c, const std::string& skill_path, const nlohmann::json& reply, int timeout_s) {
  if (!reply["version"].is_null()) return reply["version"];
  const nlohmann::json job = wait_for_job(c, reply["job"]["id"].get<long long>(), timeout_s);
  return call(c, "GET", skill_path + "/versions/" + std::to_string(job["result_version"].get<long long>()));
}

}  // namespace mimic::cli

#pragma once
// App: mimicd's API, independent of the transport. It owns the routing table (filled by
// add_routes(), server/routes/routes.hpp, so this layer knows no route) and turns every failure
// into the JSON error body with the right status; the HTTP server (server/transport/) only moves
// bytes. Tests drive it through the real server on 127.0.0.1.
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

#include "server/app/auth.hpp"
#include "server/app/config.hpp"
#include "server/data/data_dir.hpp"
#include "server/data/demo_frames.hpp"
#include "server/data/skill_model_cache.hpp"
#include "server/http/request_policy.hpp"
#include "server/http/router.hpp"
#include "server/jobs/job_runner.hpp"
#include "server/metrics/metrics.hpp"
#include "storage/skill_store.hpp"

namespace mimic::server {

class App {
 public:
  App(ServerConfig config, DataDir& data, storage::SkillStore& store, JobRunner& jobs);

  // Handles one request: auth, routing, error mapping, metrics. Never throws.
  Response handle(Request& request);
  // Auth check on the header alone (uploads are refused before their body is read).
  std::optional<Response> check_auth(const Request& request);
  bool is_upload(const Request& request) const;

  const ServerConfig& config() const { return config_; }
  DataDir& data() { return data_; }
  storage::SkillStore& store() { return store_; }
  JobRunner& jobs() { return jobs_; }
  SkillModelCache& skill_models() { return skill_models_; }
  DemoFrames& demo_frames() { return demo_frames_; }
  Metrics& metrics() { return metrics_; }
  Authenticator& auth() { return auth_; }
  // The routing table: empty until add_routes() (server/routes/routes.hpp) fills it.
  Router& router() { return router_; }
  const Router& router() const { return router_; }
  // Admission control, before a byte of body is read: the upload's query and header
  // (server/app/upload_query.hpp), the free space, then one of config.max_uploads slots held from its
  // header to its reply; a full set, or a job queue of config.max_queued_jobs, is a 429
  // (Retry-After), so a flood of uploads cannot starve trajectory reads. Never throws.
  std::optional<Response> admit_upload(const Request& request, std::uint64_t content_length);
  void end_upload() { --uploads_in_flight_; }
  // 429 when the job queue is full (uploads and learn requests). Throws ApiError.
  void require_job_capacity();
  std::atomic<int>& connections() { return connections_; }
  // One address's share of the connection cap: false (and nothing counted) when `address` holds
  // its share already (config.max_connections_per_client, else a quarter of the cap).
  bool admit_client(const std::string& address);
  void leave_client(const std::string& address);
  int client_share() const;
  const OriginPolicy& origin_policy() const { return origin_policy_; }
  void set_draining(bool v) { draining_ = v; }
  bool draining() const { return draining_; }

 private:
  void build_frames(const std::string& recording, const std::string& folder);
  ServerConfig config_;
  DataDir& data_;
  storage::SkillStore& store_;
  JobRunner& jobs_;
  SkillModelCache skill_models_;
  DemoFrames demo_frames_;
  Metrics metrics_;
  Router router_;
  Authenticator auth_;
  std::atomic<bool> draining_{false};
  std::atomic<int> uploads_in_flight_{0};
  std::atomic<int> connections_{0};
  std::mutex clients_mutex_;
  std::unordered_map<std::string, int> clients_;  // open connections by remote address
  OriginPolicy origin_policy_;
};

// The reply for the exception being handled (call inside a catch block): each failure type to its
// status, a 500 (logged) for anything unexpected. What App::handle answers a throwing route with.
Response current_failure(const Request& request);

// Library, skill and alias names: 1 to 64 of [A-Za-z0-9._-], not starting with '.'.
void require_name(const std::string& value, const std::string& field);
// A JSON request body, or 400/415.
Json json_body(const Request& r);
// An id or version number given in a JSON body: an integer from 1 to 2^63 - 1, else 400 naming
// `field` (a larger one must not wrap to a negative number on its way to the store).
std::int64_t positive_id(const Json& value, const std::string& field);
// body[key] as a string of at most `max` bytes, `fallback` when absent; 400 naming the key otherwise.
std::string text_field(const Json& body, const std::string& key, const std::string& fallback, std::size_t max);

}  // namespace mimic::server

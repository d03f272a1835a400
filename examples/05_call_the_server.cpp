// 05: the same learn-then-rollout as 01, through mimicd's HTTP API.
//
//   mimicd --port 8080 --data-dir /tmp/mimic-data &
//   05_call_the_server http://127.0.0.1:8080 examples/pick-and-place.csv
//
// The server stores recordings and versioned skills and does the work in background jobs: an
// upload answers at once with a demo and a job to poll. HttpClient is the CLI's own small client
// (client/http/http_client.hpp); any HTTP client does, the API is plain JSON (schema/openapi.yaml).
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "client/http/http_client.hpp"

using mimic::cli::HttpClient;

namespace {

// Polls GET /v1/jobs/ID until the job is done (or failed: expect_ok does not cover that).
nlohmann::json wait_for(HttpClient& c, long long job) {
  for (int i = 0; i < 600; ++i) {
    nlohmann::json j = HttpClient::expect_ok(c.request("GET", "/v1/jobs/" + std::to_string(job))).json();
    const std::string state = j["state"];  // queued, running, done or failed
    if (state == "done") return j;
    if (state == "failed") throw mimic::cli::ServerError("job failed: " + j["error"].dump());
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  throw mimic::cli::ServerError("job " + std::to_string(job) + " did not finish within 60 s");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s http://HOST:PORT DEMO.csv\n", argv[0]);
    return 2;
  }
  HttpClient c(argv[1], "");  // no token: a server started without --token
  // Skills live in libraries. 409: it exists already (a second run), which is fine here.
  const auto lib = c.request("POST", "/v1/libraries", R"({"name": "examples"})");
  if (lib.status != 409) HttpClient::expect_ok(lib);

  // Upload the recording and ask for a skill learned from it: extraction, then learning.
  const nlohmann::json created = HttpClient::expect_ok(
      c.upload("/v1/demos?format=csv&learn=examples/pick-and-place", argv[2], "text/csv")).json();
  const nlohmann::json extracted = wait_for(c, created["job"]["id"]);
  const nlohmann::json learned = wait_for(c, extracted["next_job"]);
  std::printf("demo %lld stored, skill examples/pick-and-place v%lld learned\n",
              created["demo"]["id"].get<long long>(), learned["result_version"].get<long long>());

  // A rollout for a new start and goal, computed by the server (the latest version by default).
  const nlohmann::json traj = HttpClient::expect_ok(c.request(
      "GET", "/v1/libraries/examples/skills/pick-and-place/trajectory?start=0.40,-0.20,0.20&goal=0.40,0.25,0.30&format=json")).json();
  const nlohmann::json& end = traj["position"].back();
  std::printf("trajectory: %zu samples over %.3f s, ends at (%.3f, %.3f, %.3f), %.3f mm from the goal\n",
              traj["t"].size(), traj["t"].back().get<double>(), end[0].get<double>(), end[1].get<double>(),
              end[2].get<double>(), traj["goal_distance"].get<double>() * 1e3);
  return traj["reached_goal"].get<bool>() ? 0 : 1;
}

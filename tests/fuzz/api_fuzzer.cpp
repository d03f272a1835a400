// Fuzzes mimicd's API below the socket: the request target (percent-decoding, the query, the
// path and its parameters), every route's query values and JSON body, auth and uploads, on a
// real SQLite library seeded with one learned skill. Input: a byte choosing the method, the
// content type, the token and whether the body is an upload; the target up to '\n'; the body.
// Oracle: never a 500 (an error the API did not foresee), and a JSON body that parses.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "server/app/app.hpp"
#include "server/data/data_dir.hpp"
#include "server/http/query.hpp"
#include "server/jobs/job_runner.hpp"
#include "server/routes/routes.hpp"
#include "storage/sqlite/sqlite_store.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {
using namespace mimic::server;
namespace fs = std::filesystem;

constexpr const char* kToken = "fuzz-token";

struct World {
  DataDir data{(mimic::fuzz::scratch() / "data").string()};
  mimic::storage::SqliteStore store{data.database_path(), 4};
  JobRunner jobs{store, data, 1, JobSettings{}};  // jobs in this process: the fuzzer has no worker binary
  App app{[] {
            ServerConfig c;
            c.token = kToken;
            c.max_trajectory_samples = 2000;  // keeps every trajectory request quick
            return c;
          }(),
          data, store, jobs};
  std::string library_export;  // the seeded library, to re-import when an input deletes it
};

Response call(App& app, http::verb method, const std::string& target, std::string body = {},
              std::optional<std::string> upload = std::nullopt) {
  Request r;
  r.method = method;
  parse_target(target, r);
  r.headers.set(http::field::authorization, std::string("Bearer ") + kToken);
  r.headers.set(http::field::content_type, upload ? "text/csv" : "application/json");
  r.body = std::move(body);
  if (upload) {
    r.upload_path = *upload;
    r.upload_size = fs::file_size(*upload);
  }
  return app.handle(r);
}

// One library "paper" with skill "demo" version 1, learned from a CSV demonstration by the job
// runner; then the runner stops, so the inputs' jobs stay queued and every run is the same.
World& world() {
  static World* w = [] {
    auto* world = new World;
    add_routes(world->app);
    std::string csv = "t,x,y,z,grip\n";
    for (int i = 0; i <= 60; ++i) {
      const double t = i / 20.0;
      csv += std::to_string(t) + "," + std::to_string(0.4 + 0.05 * t) + "," + std::to_string(-0.2 + 0.1 * t) + "," +
             std::to_string(0.2 + 0.02 * t * (3 - t)) + "," + (i > 20 && i < 40 ? "1" : "0") + "\n";
    }
    const auto csv_path = mimic::fuzz::scratch() / "seed.csv";
    mimic::fuzz::write_file(csv_path, csv);
    const auto up = world->data.new_upload_path();
    fs::copy_file(csv_path, up);
    call(world->app, http::verb::post, "/v1/libraries", R"({"name": "paper"})");
    call(world->app, http::verb::post, "/v1/demos?format=csv&learn=paper/demo", {}, up);
    for (int i = 0; i < 300; ++i) {
      if (call(world->app, http::verb::get, "/v1/libraries/paper/skills/demo/versions/1").status == http::status::ok) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    world->jobs.stop();
    const auto exported = call(world->app, http::verb::get, "/v1/libraries/paper/export");
    if (exported.status != http::status::ok) {
      std::fprintf(stderr, "api_fuzzer: seeding the library failed: %s\n", exported.body.c_str());
      std::abort();
    }
    world->library_export = exported.body;
    return world;
  }();
  return *w;
}

constexpr http::verb kMethods[] = {http::verb::get, http::verb::post, http::verb::put, http::verb::patch,
                                   http::verb::delete_, http::verb::head, http::verb::options, http::verb::get};

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  world();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  World& w = world();
  const std::uint8_t flags = data[0];
  const std::string rest(reinterpret_cast<const char*>(data + 1), size - 1);
  const auto nl = rest.find('\n');
  const std::string target = rest.substr(0, nl);
  const std::string body = nl == std::string::npos ? std::string() : rest.substr(nl + 1);

  Request r;
  r.method = kMethods[flags & 7];
  try {
    parse_target(target, r);
  } catch (const ApiError& e) {
    if (static_cast<int>(e.status()) != 400) std::abort();  // a bad target is the client's fault
    return 0;
  }
  r.headers.set(http::field::content_type, (flags & 8) ? "text/csv" : "application/json");
  if (flags & 16) r.headers.set(http::field::authorization, std::string("Bearer ") + kToken);
  if (flags & 32) r.headers.set(http::field::accept, (flags & 64) ? "text/csv" : "application/msgpack");
  std::string upload;
  if (w.app.is_upload(r) && (flags & 128)) {  // the body as an uploaded recording
    upload = w.data.new_upload_path();
    mimic::fuzz::write_file(upload, body);
    r.upload_path = upload;
    r.upload_size = body.size();
  } else {
    r.body = body;
  }
  const Response res = w.app.handle(r);
  if (!upload.empty()) {
    std::error_code ec;
    fs::remove(upload, ec);
  }
  if (std::getenv("MIMIC_FUZZ_VERBOSE"))
    std::fprintf(stderr, "%d %s %s: %.200s\n", static_cast<int>(res.status), std::string(http::to_string(r.method)).c_str(), target.c_str(), res.body.c_str());
  if (res.status == http::status::internal_server_error) {
    std::fprintf(stderr, "500 for %s %s: %s\n", std::string(http::to_string(r.method)).c_str(), target.c_str(), res.body.c_str());
    std::abort();
  }
  if (res.content_type == "application/json" && !res.body.empty() &&
      nlohmann::json::parse(res.body, nullptr, false).is_discarded()) {
    std::fprintf(stderr, "unparsable JSON for %s: %s\n", target.c_str(), res.body.c_str());
    std::abort();
  }
  // Inputs may delete the seeded library; put it back so the next input finds it.
  if (call(w.app, http::verb::get, "/v1/libraries/paper").status == http::status::not_found)
    call(w.app, http::verb::post, "/v1/libraries/import", w.library_export);
  return 0;
}

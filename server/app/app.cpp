#include "server/app/app.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <new>

#include "core/error.hpp"
#include "core/json/json_text.hpp"
#include "server/app/upload_query.hpp"
#include "server/http/negotiation.hpp"
#include "storage/skill_store.hpp"

namespace mimic::server {
namespace {
constexpr const char* kInternal = "an internal error (the server's log has the details)";
}  // namespace

Response current_failure(const Request& request) {
  try {
    throw;
  } catch (const ApiError& e) {
    Response res = error_response(e.status(), e.code(), e.what(), e.field());
    if (e.status() == http::status::too_many_requests) res.headers["Retry-After"] = "5";
    return res;
  } catch (const InputError& e) {
    return error_response(http::status::unprocessable_entity, "invalid_input", e.what(), e.field());
  } catch (const FrameNotFound& e) {
    return error_response(http::status::not_found, "frame_not_found", e.what(), "n");
  } catch (const storage::NotFound& e) {
    return error_response(http::status::not_found, "not_found", e.what());
  } catch (const storage::Conflict& e) {
    return error_response(http::status::conflict, "conflict", e.what());
  } catch (const storage::StoreError& e) {
    using Kind = storage::StoreError::Kind;
    switch (e.kind()) {
      case Kind::full:
        return error_response(http::status::insufficient_storage, "disk_full", "the database has no space left; nothing was stored");
      case Kind::busy:
        return error_response(http::status::service_unavailable, "busy", "the database is busy; try again");
      case Kind::unavailable: {
        Response res = error_response(http::status::service_unavailable, "database_unavailable",
                                      "the database cannot be reached; try again");
        res.headers["Retry-After"] = "1";
        return res;
      }
      case Kind::other: break;
    }
    std::fprintf(stderr, "mimicd: %s %s: %s\n", std::string(http::to_string(request.method)).c_str(),
                 request.path.c_str(), e.what());
    return error_response(http::status::internal_server_error, "internal", kInternal);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "mimicd: %s %s: out of memory\n", std::string(http::to_string(request.method)).c_str(),
                 request.path.c_str());
    return error_response(http::status::service_unavailable, "out_of_memory", "the server has no memory for this request now; try again");
  } catch (const std::exception& e) {
    // The log has it whole; the reply names no path, library or type of the machine (docs/reliability.md#hostile-input).
    std::fprintf(stderr, "mimicd: %s %s: %s\n", std::string(http::to_string(request.method)).c_str(),
                 request.path.c_str(), e.what());
    return error_response(http::status::internal_server_error, "internal", kInternal);
  }
}

App::App(ServerConfig config, DataDir& data, storage::SkillStore& store, JobRunner& jobs)
    : config_(std::move(config)),
      data_(data),
      store_(store),
      jobs_(jobs),
      demo_frames_(data, [this](const std::string& recording, const std::string& folder) { build_frames(recording, folder); }),
      auth_(store, config_.token),
      origin_policy_(OriginPolicy::from(config_.allowed_hosts, config_.allowed_origins)) {}

// A recording's frame cache is decoded in a worker process, as an extraction is: the frames route
// answers a reader's failure (or a worker's death) as the job would, 422 naming it.
void App::build_frames(const std::string& recording, const std::string& folder) {
  const ScratchFolder scratch(data_.scratch_dir(), "frames");
  JobInput input;
  input.kind = "frames";
  input.recording = recording;
  input.scratch = scratch.path();
  input.frames_dir = folder;
  const JobOutcome out = jobs_.executor().run(input, {});
  if (!out.ok) {
    const std::string field = out.error.contains("field") && out.error["field"].is_string() ? out.error["field"].get<std::string>() : "recording";
    throw InputError(field, out.error.value("message", "the recording's frames cannot be read"));
  }
}

int App::client_share() const {
  return config_.max_connections_per_client > 0 ? config_.max_connections_per_client : std::max(1, config_.max_connections / 4);
}

bool App::admit_client(const std::string& address) {
  std::lock_guard lock(clients_mutex_);
  int& open = clients_[address];
  if (open >= client_share()) {
    if (open == 0) clients_.erase(address);
    return false;
  }
  ++open;
  return true;
}

void App::leave_client(const std::string& address) {
  std::lock_guard lock(clients_mutex_);
  const auto it = clients_.find(address);
  if (it != clients_.end() && --it->second <= 0) clients_.erase(it);
}

void require_name(const std::string& v, const std::string& field) {
  bool ok = !v.empty() && v.size() <= 64 && v.front() != '.';
  for (char c : v) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-');
  if (!ok)
    throw ApiError(http::status::bad_request, "invalid_name",
                   field + " must be 1 to 64 letters, digits, '.', '_' or '-' (not starting with '.'), got '" + v + "'",
                   field);
}

Json json_body(const Request& r) {
  const std::string type = r.header(http::field::content_type);
  // A body must say it is JSON: a browser sends text/plain, or no type, across sites without
  // asking first (CORS's "simple" requests); application/json it may not.
  if ((!r.body.empty() || !type.empty()) && type.rfind("application/json", 0) != 0)
    throw ApiError(http::status::unsupported_media_type, "unsupported_media_type",
                   "the request body must be application/json, got " + (type.empty() ? std::string("no Content-Type") : type),
                   "Content-Type");
  if (r.body.empty()) return Json::object();
  try {
    return parse_json_text(r.body, "body");  // nesting limited: a deep document would overflow a stack when written out
  } catch (const InputError& e) {
    throw ApiError(http::status::bad_request, "invalid_json", "the body " + e.reason(), "body");
  }
}

std::int64_t positive_id(const Json& v, const std::string& field) {
  const bool fits = v.is_number_unsigned() ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(INT64_MAX)
                                           : v.is_number_integer() && v.get<std::int64_t>() >= 1;
  if (!fits || (v.is_number_unsigned() && v.get<std::uint64_t>() == 0))
    throw ApiError(http::status::bad_request, "invalid_field", field + " must be an integer from 1 to " + std::to_string(INT64_MAX), field);
  return v.get<std::int64_t>();
}

std::string text_field(const Json& body, const std::string& key, const std::string& fallback, std::size_t max) {
  if (!body.contains(key)) return fallback;
  if (!body[key].is_string())
    throw ApiError(http::status::bad_request, "invalid_field", key + " must be a string", key);
  std::string v = body[key].get<std::string>();
  if (v.size() > max)
    throw ApiError(http::status::bad_request, "invalid_field", key + " is longer than " + std::to_string(max), key);
  return v;
}

std::optional<Response> App::admit_upload(const Request& request, std::uint64_t content_length) {
  try {
    parse_upload_query(*this, request);  // the route reads it again; here it costs no upload
  } catch (...) {
    return current_failure(request);
  }
  const std::uint64_t free = data_.free_space();
  if (content_length + config_.min_free_space > free)
    return error_response(http::status::insufficient_storage, "disk_full",
                          "the data folder has " + std::to_string(free) + " bytes free; this upload of " +
                              std::to_string(content_length) + " bytes would leave less than the " +
                              std::to_string(config_.min_free_space) + " kept free; nothing was stored",
                          "body");
  if (++uploads_in_flight_ > config_.max_uploads) {
    --uploads_in_flight_;
    Response res = error_response(http::status::too_many_requests, "too_many_uploads",
                                  std::to_string(config_.max_uploads) + " uploads are already in progress; try again shortly");
    res.headers["Retry-After"] = "1";
    return res;
  }
  try {
    require_job_capacity();
  } catch (const ApiError& e) {
    end_upload();
    Response res = error_response(e.status(), e.code(), e.what(), e.field());
    res.headers["Retry-After"] = "5";
    return res;
  } catch (const std::exception& e) {  // the database busy or full: this runs on an I/O thread, never throw
    end_upload();
    return error_response(http::status::service_unavailable, "busy", std::string("cannot queue the upload now: ") + e.what());
  }
  return std::nullopt;
}

void App::require_job_capacity() {
  const auto counts = store_.job_counts();
  const auto queued = counts.find("queued");
  if (queued != counts.end() && queued->second >= static_cast<std::int64_t>(config_.max_queued_jobs))
    throw ApiError(http::status::too_many_requests, "too_many_jobs",
                   std::to_string(queued->second) + " jobs are waiting to run; try again when some have finished");
}

bool App::is_upload(const Request& r) const { return r.method == http::verb::post && r.path == "/v1/demos"; }

std::optional<Response> App::check_auth(const Request& r) {
  if (!auth_.enabled()) return std::nullopt;
  if (r.path == "/healthz" || r.path == "/readyz") return std::nullopt;
  // The web face's files hold no data; the page asks for a token when the API wants one.
  if (r.method == http::verb::get && (r.path == "/" || r.path.starts_with("/ui/"))) return std::nullopt;
  // The batch of trajectories is a POST only because its queries do not fit a URL: a read.
  const bool batch_read = r.method == http::verb::post && r.path.starts_with("/v1/libraries/") &&
                          r.path.ends_with("/trajectories");
  const bool write = r.method != http::verb::get && r.method != http::verb::head && !batch_read;
  const bool tokens = r.path == "/v1/tokens" || r.path.starts_with("/v1/tokens/");
  const Scope needed = tokens ? Scope::admin : write ? Scope::write : Scope::read;
  if (needed == Scope::read && !config_.token_for_reads) return std::nullopt;
  const std::string given = r.header(http::field::authorization);
  std::optional<Scope> scope;
  try {
    scope = auth_.scope_of(given);
  } catch (...) {  // the database did not answer the look-up (this may run on an I/O thread: never throw)
    return current_failure(r);
  }
  if (!scope) {
    Response res = error_response(http::status::unauthorized, "unauthorized",
                                  given.empty() ? "this request needs Authorization: Bearer <token>"
                                                : "the bearer token is not valid (unknown, revoked or malformed)",
                                  "Authorization");
    res.headers["WWW-Authenticate"] = "Bearer";
    return res;
  }
  if (*scope < needed) {
    Response res = error_response(http::status::forbidden, "insufficient_scope",
                                  std::string("this token's scope is ") + to_string(*scope) + "; this request needs " +
                                      to_string(needed),
                                  "Authorization");
    // RFC 6750, 3.1.
    res.headers["WWW-Authenticate"] = std::string("Bearer error=\"insufficient_scope\", scope=\"") + to_string(needed) + "\"";
    return res;
  }
  return std::nullopt;
}

Response App::handle(Request& request) {
  const auto started = std::chrono::steady_clock::now();
  std::string route = "unmatched";
  Response res;
  try {
    if (auto denied = check_auth(request))
      res = *denied;
    else
      res = router_.dispatch(request, route);
  } catch (...) {
    res = current_failure(request);
  }
  // A read (GET, HEAD) answers 406 when Accept excludes what it serves, unless ?format= chose it.
  // Writes are answered in JSON whatever Accept says (their work is done by now), and errors are
  // problem documents (RFC 9110 allows both).
  const int code = static_cast<int>(res.status);
  const bool read = request.method == http::verb::get || request.method == http::verb::head;
  if (read && !request.query.count("format") && code >= 200 && code < 300 && res.status != http::status::no_content &&
      !res.content_type.empty() && !acceptable(request.header(http::field::accept), res.content_type))
    res = error_response(http::status::not_acceptable, "not_acceptable",
                         "this route serves " + res.content_type + "; Accept allows nothing it serves", "Accept");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  metrics_.observe(route, std::string(http::to_string(request.method)), static_cast<int>(res.status), seconds);
  return res;
}

}  // namespace mimic::server

#include "server/app/upload_query.hpp"

#include <cctype>
#include <set>

#include "core/json/json_codec.hpp"
#include "server/app/app.hpp"
#include "server/http/query.hpp"
#include "server/jobs/jobs.hpp"

namespace mimic::server {
namespace {

const std::set<std::string> kIntegerParams = {"bases", "filter_window"};
const std::set<std::string> kTextParams = {"formulation", "regression", "integrator", "orientation",
                                           "orientation_follows", "grip_approach", "orientation_feature",
                                           "grasp_measure"};

// Learning parameters given as query parameters (?bases=20&formulation=original).
Json params_from_query(const Request& r, const std::set<std::string>& reserved) {
  Json j = Json::object();
  QueryReader q(r);
  for (const auto& [key, value] : r.query) {
    if (reserved.count(key)) continue;
    if (kTextParams.count(key) || (key == "grasp_threshold" && value == "auto"))
      j[key] = value;
    else if (kIntegerParams.count(key))
      j[key] = *q.integer(key, -1000000, 1000000);
    else if (is_learn_param(key))
      j[key] = *q.number(key, -1e12, 1e12);
    else
      throw ApiError(http::status::bad_request, "invalid_parameter", "unknown query parameter '" + key + "'", key);
  }
  return j;
}

// The media types each format may be sent as (besides application/octet-stream).
bool type_fits(const std::string& format, const std::string& type) {
  if (type == "application/octet-stream") return true;
  if (format == "csv") return type == "text/csv";
  if (format == "json") return type == "application/json";
  if (format == "bag") return type == "application/x-rosbag" || type == "application/x-bag";
  for (const char* t : {"application/zip", "application/x-tar", "application/gzip", "application/x-gzip",
                        "application/x-xz", "application/zstd", "application/x-zstd"})
    if (type == t) return format == "archive";
  return false;
}

std::string media_type(const Request& r) {
  std::string type = r.header(http::field::content_type);
  type = type.substr(0, type.find(';'));
  while (!type.empty() && type.back() == ' ') type.pop_back();
  for (char& c : type) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return type;
}

std::string format_of(const Request& r) {
  std::string type = media_type(r);
  if (auto f = QueryReader(r).text("format")) {
    // The body is declared as what it is: a page on another site may send text/plain (or no
    // type) without asking the browser first, never these (docs/reliability.md#hostile-input).
    if (is_supported_format(*f) && !type_fits(*f, type))
      throw ApiError(http::status::unsupported_media_type, "unsupported_media_type",
                     "a " + *f + " upload is sent as " + (*f == "csv" ? "text/csv" : *f == "json" ? "application/json"
                                                           : *f == "bag" ? "application/x-rosbag" : "application/zip (or x-tar, gzip, ...)") +
                         " or application/octet-stream, not " + (type.empty() ? std::string("without a Content-Type") : type),
                     "Content-Type");
    return *f;
  }
  if (type == "text/csv") return "csv";
  if (type == "application/json") return "json";
  // Archives of RGB-D frames (zip, tar, tar.gz, tar.xz, tar.zst).
  for (const char* t : {"application/zip", "application/x-tar", "application/gzip", "application/x-gzip",
                        "application/x-xz", "application/zstd", "application/x-zstd"})
    if (type == t) return "archive";
  if (type == "application/x-rosbag" || type == "application/x-bag") return "bag";
  if (type.empty() || type == "application/octet-stream")
    throw ApiError(http::status::unsupported_media_type, "unsupported_media_type",
                   "say what the recording is: ?format=csv|json|archive|bag or a Content-Type (text/csv, "
                   "application/json, application/zip, application/x-tar, application/gzip, ...)",
                   "format");
  return type;
}

}  // namespace

UploadQuery parse_upload_query(App& app, const Request& r) {
  UploadQuery out;
  out.format = format_of(r);
  if (!is_supported_format(out.format))
    throw ApiError(http::status::unsupported_media_type, "unsupported_format",
                   "recordings in '" + out.format + "' are not readable by this build (readable: csv, json, archive, bag)",
                   "format");
  QueryReader q(r);
  if (auto target = q.text("learn")) {
    const auto slash = target->find('/');
    if (slash == std::string::npos)
      throw ApiError(http::status::bad_request, "invalid_parameter", "learn must be LIBRARY/SKILL", "learn");
    const std::string lib = target->substr(0, slash), skill = target->substr(slash + 1);
    require_name(lib, "learn");
    require_name(skill, "learn");
    app.store().library(lib);  // 404 now rather than a failed job later
    // Fields named as the query names them (bases, not params.bases).
    const LearnParams params = learn_params_from_json(params_from_query(r, {"format", "name", "learn", "reuse"}), {}, "");
    out.learn = storage::LearnTarget{lib, skill, to_json(params).dump()};
  } else if (r.query.size() > (q.has("format") ? 1u : 0u) + (q.has("name") ? 1u : 0u) + (q.has("reuse") ? 1u : 0u)) {
    params_from_query(r, {"format", "name", "reuse"});  // rejects unknown parameters
    throw ApiError(http::status::bad_request, "invalid_parameter", "learning parameters need ?learn=LIBRARY/SKILL", "learn");
  }
  out.name = q.text("name").value_or("demo");
  out.reuse = q.boolean("reuse").value_or(true);
  if (out.name.size() > 200)
    throw ApiError(http::status::bad_request, "invalid_parameter", "name is longer than 200 characters", "name");
  try {
    (void)Json(out.name).dump();  // strict: the name must be valid UTF-8
  } catch (const Json::type_error&) {
    throw ApiError(http::status::bad_request, "invalid_parameter", "name must be valid UTF-8", "name");
  }
  return out;
}

}  // namespace mimic::server

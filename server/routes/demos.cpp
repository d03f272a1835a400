// Demos (uploads of recordings) and jobs.
#include <cstdio>
#include <filesystem>
#include <set>

#include "core/json/json_codec.hpp"
#include "learn/features/track/gap_filling.hpp"
#include "learn/features/track/mean_filter.hpp"
#include "learn/recording/recording_kind.hpp"
#include "learn/features/track/track_plot.hpp"
#include "server/app/upload_query.hpp"
#include "server/http/negotiation.hpp"
#include "server/http/query.hpp"
#include "server/jobs/jobs.hpp"
#include "server/routes/routes.hpp"
#include "server/routes/views.hpp"

namespace mimic::server {
namespace {

std::int64_t demo_id(const Request& r) { return path_id(r, "id", "demo"); }

// The declared format against what the bytes are (recording/recording_kind.hpp, as the client
// sniffs them): a zip sent as text/csv is refused now, not failed later by the job.
void refuse_mismatched_body(const std::string& format, recording::RecordingKind kind) {
  const std::string actual = recording::upload_format_of(kind);
  if (format == "archive" && actual != "archive")
    throw ApiError(http::status::unsupported_media_type, "unsupported_format",
                   "the body is not an archive of frames (zip, tar, tar.gz, tar.xz, tar.zst) but " +
                       recording::describe(kind), "body");
  if (format == "bag" && actual != "bag")
    throw ApiError(http::status::unsupported_media_type, "unsupported_format",
                   "the body is not a rosbag v2 (.bag) file but " + recording::describe(kind), "body");
  if ((format == "csv" || format == "json") && (actual == "archive" || actual == "bag"))
    throw ApiError(http::status::unsupported_media_type, "unsupported_format",
                   "the body is " + recording::describe(kind) + ", not " + format + ": send it as " +
                       recording::media_type_of(kind) + " (or ?format=" + actual + ")", "body");
}

Response upload(App& app, Request& r) {
  if (!r.upload_path) throw ApiError(http::status::bad_request, "bad_request", "the recording is the request body");
  struct Cleanup {  // the partial upload never outlives the request
    std::string path;
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove(path, ec);
    }
  } cleanup{*r.upload_path};
  const UploadQuery query = parse_upload_query(app, r);  // checked before the body too
  const std::string& format = query.format;
  if (r.upload_size == 0) throw ApiError(http::status::bad_request, "empty_body", "the recording is empty", "body");
  refuse_mismatched_body(format, recording::sniff_recording(*r.upload_path));
  const DataDir::Stored stored = app.data().store_upload(*r.upload_path, format);
  // Sent again (a retry after a lost reply): the demo the first one made, and no new work.
  const storage::RecordingRow recording{stored.sha256, stored.size, format, ""};
  const auto same = query.reuse ? app.store().find_upload(recording, query.name, query.learn) : std::nullopt;
  const auto created = same ? *same : app.store().create_demo(recording, query.name, query.learn);
  if (!same) app.jobs().notify();
  Json body = {{"demo", demo_view(created.demo)}, {"job", job_view(created.job)},
               {"recording", {{"sha256", stored.sha256}, {"size", stored.size}, {"already_stored", stored.already_stored}}},
               {"reused", same.has_value()}};
  Response res = json_response(same ? http::status::ok : http::status::accepted, body);
  res.headers["Location"] = "/v1/demos/" + std::to_string(created.demo.id);
  return res;
}

// The paper's Fig. 4 for a demo's hand track: yaw, pitch, roll raw against mean-filtered (with
// `filter_window`, else a third of a second as learning would), the thumb-index distance with its
// thresholds and the grasp flag. The stored track is the raw one: each version filters it.
std::string track_figure(const storage::DemoRow& d, const Json& content, const QueryReader& q) {
  if (*d.content_kind != "hand_track")
    throw ApiError(http::status::bad_request, "invalid_parameter",
                   "format=svg draws a hand track (the paper's Fig. 4); demo " + std::to_string(d.id) +
                       " is a trajectory: ask for json or csv",
                   "format");
  const HandTrack raw = hand_track_from_json(content);
  HandTrack filled = raw;
  fill_gaps(filled, LearnParams{}.max_gap);
  const auto window = q.integer("filter_window", 1, 301);
  const int k = window ? static_cast<int>(*window) : default_track_filter_window(frame_period(raw));
  return track_plot_svg(raw, smooth_track(filled, k), "demo " + std::to_string(d.id) + ": " + d.name);
}

// Frame n of a demo's recording as JPEG with the demo's track drawn on it, or (format=json) where
// the track's sample at that frame lies in the image (server/data/demo_frames.hpp).
Response frame_image(App& app, Request& r) {
  const storage::DemoRow d = app.store().demo(demo_id(r));
  const std::int64_t n = path_id(r, "n", "frame", 0);
  QueryReader q(r);
  for (const auto& [key, value] : r.query)
    if (key != "width" && key != "landmarks" && key != "format")
      throw ApiError(http::status::bad_request, "invalid_parameter", "unknown query parameter '" + key + "'", key);
  const int width = static_cast<int>(q.integer("width", 16, DemoFrames::kCachedWidth).value_or(320));
  const bool landmarks = q.boolean("landmarks").value_or(true);
  const std::string format = q.text("format").value_or("jpeg");
  if (format != "jpeg" && format != "json")
    throw ApiError(http::status::bad_request, "invalid_parameter", "format must be jpeg or json", "format");
  if (d.format != "archive" && d.format != "bag")
    throw ApiError(http::status::not_found, "no_frames",
                   "demo " + std::to_string(d.id) + " was uploaded as " + d.format + ", not a recording: it has no frames", "id");
  if (d.status != storage::Status::done || !d.content)
    throw ApiError(http::status::conflict, "not_ready",
                   "demo " + std::to_string(d.id) + " is " + storage::to_string(d.status) + "; its frames are drawn once it is done");
  const HandTrack track = hand_track_from_json(Json::parse(*d.content));
  const DemoFrames::Frame f =
      app.demo_frames().render(d.recording_sha256, d.format, static_cast<std::size_t>(n), track, format == "jpeg" ? width : 0, landmarks);
  Response res;
  if (format == "json") {
    Json body = {{"frame", n}, {"t", f.t}, {"width", f.width}, {"height", f.height}};
    body["sample"] = f.sample ? Json{{"t", f.sample->t}, {"valid", f.sample->valid}, {"interpolated", f.sample->interpolated},
                                     {"gap", to_string(f.sample->gap)}}
                              : Json(nullptr);
    Json px = nullptr;
    if (f.pixels) {
      px = Json::array();
      for (const auto& p : *f.pixels) px.push_back({p.x(), p.y()});
    }
    body["landmarks"] = px;
    res = json_response(http::status::ok, body);
  } else {
    res = Response{http::status::ok, "image/jpeg", f.jpeg, {}};
    res.headers["X-Landmarks-Drawn"] = landmarks && f.pixels ? "true" : "false";
  }
  // A demo's recording and track never change: the browser may keep the picture.
  res.headers["Cache-Control"] = "private, max-age=86400";
  return res;
}

}  // namespace

void add_demo_routes(Router& router, App& app) {
  router.add(http::verb::post, "/v1/demos", [&app](Request& r) { return upload(app, r); });
  router.add(http::verb::get, "/v1/demos", [&app](Request& r) {
    QueryReader q(r);
    const auto limit = q.integer("limit", 1, 1000).value_or(100);
    const auto after = q.integer("after", 0, INT64_MAX).value_or(0);
    Json items = Json::array();
    const auto rows = app.store().demos(limit, after);
    for (const auto& d : rows) items.push_back(demo_view(d));
    Json body = {{"demos", items}};
    body["next_after"] = static_cast<std::int64_t>(rows.size()) == limit ? Json(rows.back().id) : Json(nullptr);
    return json_response(http::status::ok, body);
  });
  router.add(http::verb::get, "/v1/demos/{id}", [&app](Request& r) {
    return json_response(http::status::ok, demo_view(app.store().demo(demo_id(r))));
  });
  router.add(http::verb::delete_, "/v1/demos/{id}", [&app](Request& r) {
    const storage::DemoRow d = app.store().demo(demo_id(r));
    app.store().delete_demo(d.id);
    if (!app.store().recording_in_use(d.recording_sha256)) {  // no other demo shares these bytes
      std::error_code ec;
      std::filesystem::remove(app.data().recording_path(d.recording_sha256, d.format), ec);
      app.demo_frames().forget(d.recording_sha256);
    }
    return Response{http::status::no_content, "application/json", "", {}};
  });
  router.add(http::verb::get, "/v1/demos/{id}/track", [&app](Request& r) {
    const storage::DemoRow d = app.store().demo(demo_id(r));
    if (d.status != storage::Status::done || !d.content)
      throw ApiError(http::status::conflict, "not_ready",
                     "demo " + std::to_string(d.id) + " is " + storage::to_string(d.status) + "; its track exists once it is done");
    QueryReader q(r);
    const std::optional<std::string> asked = q.text("format");
    const std::string format =
        asked ? *asked : negotiate_or_406(r, {{"json", "application/json"}, {"csv", "text/csv"}, {"svg", "image/svg+xml"}});
    // Chosen by Accept: a cache must key on it too.
    const std::map<std::string, std::string> vary = asked ? std::map<std::string, std::string>{} : std::map<std::string, std::string>{{"Vary", "Accept"}};
    if (format == "json") return Response{http::status::ok, "application/json", *d.content + "\n", vary};
    if (format != "csv" && format != "svg")
      throw ApiError(http::status::bad_request, "invalid_parameter", "format must be json, csv or svg", "format");
    const Json content = Json::parse(*d.content);
    if (format == "svg") return Response{http::status::ok, "image/svg+xml", track_figure(d, content, q), vary};
    if (*d.content_kind == "demonstration")
      return Response{http::status::ok, "text/csv", demonstration_to_csv(demonstration_from_json(content)), vary};
    std::string csv = "t,valid,interpolated,gap,x,y,z,qw,qx,qy,qz,yaw,pitch,roll,thumb_index,grasp,landmarks_agreed,hand_scale";
    for (int k = 0; k < 21; ++k)
      for (const char* axis : {"x", "y", "z"}) csv += ",l" + std::to_string(k) + "_" + axis;
    csv += "\n";
    for (const HandSample& s : hand_track_from_json(content).samples) {
      char buf[512];
      std::snprintf(buf, sizeof buf, "%.17g,%d,%d,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d,%.17g",
                    s.t, s.valid, s.interpolated, to_string(s.gap), s.wrist.x(), s.wrist.y(), s.wrist.z(), s.hand.w(),
                    s.hand.x(), s.hand.y(), s.hand.z(), s.euler.yaw, s.euler.pitch, s.euler.roll, s.thumb_index, s.grasp,
                    s.landmarks_agreed, s.hand_scale);
      csv += buf;
      // The 21 3D landmarks (empty cells on gaps and in tracks from before version 2).
      for (int k = 0; k < 21; ++k)
        for (int a = 0; a < 3; ++a) {
          if (s.landmarks) std::snprintf(buf, sizeof buf, ",%.17g", (*s.landmarks)[k][a]);
          else std::snprintf(buf, sizeof buf, ",");
          csv += buf;
        }
      csv += "\n";
    }
    return Response{http::status::ok, "text/csv", csv, vary};
  });
  router.add(http::verb::get, "/v1/demos/{id}/frames/{n}", [&app](Request& r) { return frame_image(app, r); });
  router.add(http::verb::get, "/v1/jobs", [&app](Request& r) {
    QueryReader q(r);
    for (const auto& [key, value] : r.query)  // a misspelt filter must not list every job
      if (key != "state" && key != "kind" && key != "demo" && key != "limit" && key != "after")
        throw ApiError(http::status::bad_request, "invalid_parameter", "unknown query parameter '" + key + "'", key);
    storage::SkillStore::JobFilter filter;
    if (auto state = q.text("state")) {
      if (*state != "queued" && *state != "running" && *state != "done" && *state != "failed")
        throw ApiError(http::status::bad_request, "invalid_parameter", "state must be queued, running, done or failed", "state");
      filter.state = storage::parse_status(*state);
    }
    if (auto kind = q.text("kind")) {
      if (*kind != "extract" && *kind != "learn")
        throw ApiError(http::status::bad_request, "invalid_parameter", "kind must be extract or learn", "kind");
      filter.kind = *kind == "extract" ? storage::JobKind::extract : storage::JobKind::learn;
    }
    filter.demo_id = q.integer("demo", 1, INT64_MAX);
    const auto limit = q.integer("limit", 1, 1000).value_or(100);
    const auto after = q.integer("after", 0, INT64_MAX).value_or(0);
    const auto rows = app.store().jobs(filter, limit, after);
    Json items = Json::array();
    for (const auto& j : rows) items.push_back(job_view(j));
    Json body = {{"jobs", items}};
    body["next_after"] = static_cast<std::int64_t>(rows.size()) == limit ? Json(rows.back().id) : Json(nullptr);
    return json_response(http::status::ok, body);
  });
  router.add(http::verb::get, "/v1/jobs/{id}", [&app](Request& r) {
    return json_response(http::status::ok, job_view(app.store().job(path_id(r, "id", "job"))));
  });
  // Cancelling: only a queued job (a running one finishes); it ends failed, code "cancelled".
  router.add(http::verb::delete_, "/v1/jobs/{id}", [&app](Request& r) {
    const Json error = {{"code", "cancelled"}, {"message", "cancelled by a client before it ran"}};
    return json_response(http::status::ok, job_view(app.store().cancel_job(path_id(r, "id", "job"), error.dump())));
  });
}

}  // namespace mimic::server

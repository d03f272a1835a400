// mimic upload: a recording of any kind to mimicd, sent as what its bytes are (the sniffing the
// server does, learn/recording/recording_kind), a folder packed as a tar, the library of
// --learn created when it does not exist yet; progress of the bytes and, with --wait, of the
// job's frames.
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "client/commands/commands.hpp"
#include "client/commands/server/learn_params_arg.hpp"
#include "client/commands/server/server_calls.hpp"
#include "client/commands/server/server_options.hpp"
#include "client/output.hpp"
#include "client/pack_folder.hpp"
#include "core/error.hpp"
#include "learn/recording/recording_kind.hpp"

namespace mimic::cli {
namespace {

using Json = nlohmann::json;
using recording::RecordingKind;

struct UploadOptions {
  std::vector<std::string> files;
  std::string file, learn, name, format;
  std::vector<std::string> params;
  bool wait = false, again = false;
  int timeout = 600;
};

// The packed copy of a folder, removed when the upload is over.
struct TemporaryFile {
  std::string path;
  ~TemporaryFile() {
    std::error_code ec;
    if (!path.empty()) std::filesystem::remove(path, ec);
  }
};

// The query that says what the body is: its media type, or ?format= when --format names a
// kind the bytes do not show.
struct Body {
  std::string path, media_type, format_query;
};

Body body_of(const UploadOptions& o, TemporaryFile& packed) {
  const RecordingKind kind = recording::sniff_recording(o.file);
  Body b{o.file, recording::media_type_of(kind), ""};
  if (kind == RecordingKind::folder) {
    std::string name = (std::filesystem::temp_directory_path() / "mimic-upload-XXXXXX").string();
    const int fd = ::mkstemp(name.data());
    if (fd < 0) throw InputError("file", "cannot make a temporary file to pack " + o.file);
    ::close(fd);
    packed.path = name;
    pack_folder_as_tar(o.file, packed.path);
    b = {packed.path, "application/x-tar", ""};
  }
  if (!o.format.empty()) {
    if (o.format != "csv" && o.format != "json" && o.format != "archive" && o.format != "bag")
      throw InputError("--format", "must be csv, json, archive or bag, got '" + o.format + "'");
    // What the bytes sent are: the packed tar for a folder, else the file as sniffed above.
    const RecordingKind sent = kind == RecordingKind::folder ? RecordingKind::tar : kind;
    if (recording::upload_format_of(sent) != o.format) {
      b.media_type = "application/octet-stream";
      b.format_query = "format=" + o.format + "&";
    }
  } else if (b.media_type.empty()) {
    throw InputError("file", o.file + " is " + recording::describe(kind) +
                                 ": not a CSV, JSON, zip, tar (.gz, .xz, .zst) or .bag; say what it is with --format");
  }
  return b;
}

// The library of --learn, created when missing (as a registry creates a model on its first
// version); true when it was.
bool ensure_library(HttpClient& c, const std::string& library) {
  const HttpReply reply = c.request("GET", "/v1/libraries/" + url_encode(library));
  if (reply.status != 404) {
    HttpClient::expect_ok(reply);
    return false;
  }
  const HttpReply created = c.request("POST", "/v1/libraries", Json{{"name", library}}.dump());
  if (created.status == 409) return false;  // another client made it meanwhile
  HttpClient::expect_ok(created);
  return true;
}

// One file: its demo (and job), and what --wait waited for; printed by the caller with --json.
Json upload_one(const UploadOptions& o, const ServerOptions& server) {
  HttpClient c = server.client();
  TemporaryFile packed;
  const Body body = body_of(o, packed);
  std::string target = "/v1/demos?" + body.format_query + (o.again ? "reuse=false&" : "");
  if (!o.name.empty()) target += "name=" + url_encode(o.name) + "&";
  const Json params = key_values(o.params, "--param");  // kept: items() refers into it
  for (const auto& [key, value] : params.items()) target += url_encode(key) + "=" + url_encode(value.get<std::string>()) + "&";
  Json out;
  if (!o.learn.empty()) {  // last: a malformed argument above must not leave a library behind
    const SkillRef ref = parse_skill_ref(o.learn, false);
    target += "learn=" + url_encode(ref.library) + "/" + url_encode(ref.skill) + "&";
    out["created_library"] = ensure_library(c, ref.library);
    if (out["created_library"].get<bool>() && !json_output()) std::printf("created library %s\n", ref.library.c_str());
  }
  target.pop_back();  // the last '&' (or the '?' of a bare upload)
  Progress progress("upload");
  const Json created = HttpClient::expect_ok(c.upload(target, body.path, body.media_type, [&](std::uint64_t sent, std::uint64_t total) {
                         progress.update(sent, total, "bytes");
                       })).json();
  progress.finish();
  out["upload"] = created;
  const long long demo = created["demo"]["id"], job = created["job"]["id"];
  if (!json_output())
    std::printf("demo %lld (job %lld)%s\n", demo, job,
                created["reused"].get<bool>() ? ": the same upload as before, reused"
                : created["recording"]["already_stored"].get<bool>() ? ", recording already stored" : "");
  if (o.wait) {
    try {
      const Json extract = wait_for_job(c, job, o.timeout);
      out["demo"] = call(c, "GET", "/v1/demos/" + std::to_string(demo));
      if (!json_output()) std::printf("demo %lld done: %s\n", demo, out["demo"]["report"].dump().c_str());
      if (!extract["next_job"].is_null()) {
        const Json learned = wait_for_job(c, extract["next_job"].get<long long>(), o.timeout);
        out["learned"] = {{"skill", o.learn}, {"version", learned["result_version"]}};
        if (!json_output()) std::printf("learned %s v%lld\n", o.learn.c_str(), learned["result_version"].get<long long>());
      }
    } catch (const ExitStatus& failed) {
      // The upload is stored whatever its job did: a script still gets its demo and job.
      out["failed"] = failed.message;
      if (json_output()) print_json(out);
      throw;
    }
  }
  return out;
}

// Several files: each uploaded and extracted in turn; with --learn, one version from all of them
// (docs/promp.md), learned once every extraction is done.
void run_upload(const UploadOptions& o, const ServerOptions& server) {
  if (o.files.size() == 1) {
    UploadOptions one = o;
    one.file = o.files.front();
    const Json out = upload_one(one, server);
    if (json_output()) print_json(out);
    return;
  }
  if (!o.name.empty()) throw InputError("--name", "names one demo: with several files each is named by its file");
  Json uploads = Json::array(), ids = Json::array();
  for (const std::string& file : o.files) {
    UploadOptions one = o;
    one.file = file;
    one.learn.clear();
    one.name = std::filesystem::path(file).filename().string();
    one.wait = o.wait || !o.learn.empty();
    uploads.push_back(upload_one(one, server));
    ids.push_back(uploads.back()["upload"]["demo"]["id"]);
  }
  Json out = {{"uploads", uploads}};
  if (!o.learn.empty()) {
    HttpClient c = server.client();
    const SkillRef ref = parse_skill_ref(o.learn, false);
    out["created_library"] = ensure_library(c, ref.library);
    Json body = {{"demos", ids}};
    if (!o.params.empty()) body["params"] = learn_params(o.params);
    const Json v = learned_version(c, ref.path(), call(c, "POST", ref.path() + "/versions", body), o.timeout);
    out["learned"] = {{"skill", o.learn}, {"version", v["number"]}, {"quality", v["quality"]["distribution"]}};
    if (!json_output())
      std::printf("learned %s v%lld from %zu demos\n", o.learn.c_str(), v["number"].get<long long>(), o.files.size());
  }
  if (json_output()) print_json(out);
}

}  // namespace

void add_upload(CLI::App& app) {
  auto o = std::make_shared<UploadOptions>();
  CLI::App* cmd = app.add_subcommand("upload", "Upload a recording to mimicd (optionally learning a skill)");
  auto server = add_server_options(cmd);
  cmd->add_option("file", o->files,
                  "Recording: trajectory CSV, hand_track/demonstration JSON, an archive of frames (zip, tar, "
                  ".tar.gz/.xz/.zst), a folder of frames or a RealSense .bag; several: each a demo, and with "
                  "--learn one version from all (docs/promp.md)")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--learn", o->learn, "Learn LIB/SKILL when extraction succeeds (LIB is created if missing; several files: one version from all)");
  cmd->add_option("--name", o->name, "Name of the demo");
  cmd->add_option("--format", o->format, "csv, json, archive or bag (default: what the bytes are)");
  cmd->add_option("--param", o->params, "Learning parameter KEY=VALUE (repeatable), e.g. bases=40");
  cmd->add_flag("--wait", o->wait, "Wait for extraction (and learning), showing progress");
  cmd->add_flag("--again", o->again, "A new demo even when the same upload made one before");
  cmd->add_option("--timeout", o->timeout, "Seconds to wait at most")->capture_default_str();
  cmd->callback([o, server] { run_upload(*o, *server); });
}

}  // namespace mimic::cli

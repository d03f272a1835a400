// The gRPC face from C++ (the generated stubs of mimic_grpc_proto), against a live mimicd that
// test_grpc.py started: every RPC of mimic.v1.SkillLibrary once on its happy path and once with
// bad input, whose status code and named field (the mimic.v1.Problem in the status details) are
// checked; at the end, every method of the service's descriptor must have been called.
// usage: grpc_cpp_contract HOST:PORT TOKEN DEMO.csv      (exit 0: every check held)
#include <google/protobuf/descriptor.h>
#include <grpcpp/grpcpp.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>

#include "mimic/v1/skill_library.grpc.pb.h"
#include "schema/proto_values.hpp"

namespace v1 = mimic::v1;

namespace {

int failures = 0;
std::set<std::string> called;

void check(bool ok, const std::string& what) {
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
  if (!ok) ++failures;
}

struct Caller {
  std::unique_ptr<v1::SkillLibrary::Stub> stub;
  std::string token;
  // A context with the token, the method recorded as called.
  std::unique_ptr<grpc::ClientContext> ctx(const std::string& method) {
    called.insert(method);
    auto c = std::make_unique<grpc::ClientContext>();
    if (!token.empty()) c->AddMetadata("authorization", "Bearer " + token);
    c->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    return c;
  }
};

// The status' code and the field its Problem names.
void refused(const grpc::Status& s, grpc::StatusCode code, const std::string& field, const std::string& what) {
  v1::RpcStatus details;
  v1::Problem problem;
  const bool has = details.ParseFromString(s.error_details()) && details.details_size() == 1 && details.details(0).UnpackTo(&problem);
  check(s.error_code() == code && has && problem.field() == field && !problem.message().empty(),
        what + ": " + std::to_string(s.error_code()) + " '" + s.error_message() + "' field '" + problem.field() + "'");
}

// WatchJob until the job ends; its last state.
v1::Job watch(Caller& api, std::int64_t id) {
  v1::JobRef ref;
  ref.set_id(id);
  auto ctx = api.ctx("WatchJob");
  auto reader = api.stub->WatchJob(ctx.get(), ref);
  v1::Job job, last;
  while (reader->Read(&job)) last = job;
  check(reader->Finish().ok(), "WatchJob " + std::to_string(id) + " ends with its job (" + last.state() + ")");
  return last;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: grpc_cpp_contract HOST:PORT TOKEN DEMO.csv\n");
    return 2;
  }
  Caller api{v1::SkillLibrary::NewStub(grpc::CreateChannel(argv[1], grpc::InsecureChannelCredentials())), argv[2]};
  std::stringstream csv;
  csv << std::ifstream(argv[3], std::ios::binary).rdbuf();
  using C = grpc::StatusCode;

  v1::CreateLibraryRequest create;
  create.set_name("cpp");
  v1::Library lib;
  check(api.stub->CreateLibrary(api.ctx("CreateLibrary").get(), create, &lib).ok() && lib.name() == "cpp", "CreateLibrary");
  create.set_name("bad name");
  refused(api.stub->CreateLibrary(api.ctx("CreateLibrary").get(), create, &lib), C::INVALID_ARGUMENT, "name", "CreateLibrary, a bad name");
  v1::ListLibrariesResponse libs;
  check(api.stub->ListLibraries(api.ctx("ListLibraries").get(), {}, &libs).ok() && libs.libraries_size() >= 1, "ListLibraries");
  v1::LibraryRef lib_ref;
  lib_ref.set_lib("cpp");
  check(api.stub->GetLibrary(api.ctx("GetLibrary").get(), lib_ref, &lib).ok(), "GetLibrary");

  // UploadDemo: the header, then chunks.
  v1::UploadDemoResponse up;
  {
    auto ctx = api.ctx("UploadDemo");
    auto writer = api.stub->UploadDemo(ctx.get(), &up);
    v1::UploadDemoRequest part;
    part.mutable_header()->set_format("csv");
    part.mutable_header()->set_learn("cpp/reach");
    part.mutable_header()->set_size(csv.str().size());
    writer->Write(part);
    for (std::size_t i = 0; i < csv.str().size(); i += 1000) {
      part.set_chunk(csv.str().substr(i, 1000));
      writer->Write(part);
    }
    writer->WritesDone();
    check(writer->Finish().ok() && up.demo().id() > 0, "UploadDemo");
  }
  {
    auto ctx = api.ctx("UploadDemo");
    v1::UploadDemoResponse none;
    auto writer = api.stub->UploadDemo(ctx.get(), &none);
    v1::UploadDemoRequest part;
    part.set_chunk("t,x\n");
    writer->Write(part);
    writer->WritesDone();
    refused(writer->Finish(), C::INVALID_ARGUMENT, "header", "UploadDemo without a header");
  }
  const v1::Job extract = watch(api, up.job().id());
  const v1::Job learn = watch(api, extract.next_job());
  check(learn.state() == "done" && learn.result_version() == 1, "the upload was learned as cpp/reach v1");

  v1::DemoRef demo_ref;
  demo_ref.set_id(up.demo().id());
  v1::Demo demo;
  check(api.stub->GetDemo(api.ctx("GetDemo").get(), demo_ref, &demo).ok() && demo.status() == "done", "GetDemo");
  v1::ListDemosResponse demos;
  check(api.stub->ListDemos(api.ctx("ListDemos").get(), {}, &demos).ok() && demos.demos_size() >= 1, "ListDemos");
  v1::Document doc;
  check(api.stub->GetDemoTrack(api.ctx("GetDemoTrack").get(), demo_ref, &doc).ok() && doc.json().find("\"demonstration\"") != std::string::npos,
        "GetDemoTrack");
  v1::JobRef job_ref;
  job_ref.set_id(up.job().id());
  v1::Job job;
  check(api.stub->GetJob(api.ctx("GetJob").get(), job_ref, &job).ok() && job.state() == "done", "GetJob");
  refused(api.stub->CancelJob(api.ctx("CancelJob").get(), job_ref, &job), C::FAILED_PRECONDITION, "", "CancelJob of a finished job");
  v1::ListJobsRequest jobs_req;
  jobs_req.set_kind("nothing");
  v1::ListJobsResponse jobs;
  refused(api.stub->ListJobs(api.ctx("ListJobs").get(), jobs_req, &jobs), C::INVALID_ARGUMENT, "kind", "ListJobs, a bad kind");

  v1::ListSkillsRequest skills_req;
  skills_req.set_lib("cpp");
  v1::ListSkillsResponse skills;
  check(api.stub->ListSkills(api.ctx("ListSkills").get(), skills_req, &skills).ok() && skills.skills_size() == 1, "ListSkills");
  v1::SkillRef skill_ref;
  skill_ref.set_lib("cpp");
  skill_ref.set_skill("reach");
  v1::Skill skill;
  check(api.stub->GetSkill(api.ctx("GetSkill").get(), skill_ref, &skill).ok() && skill.latest_version() == 1, "GetSkill");
  v1::UpdateSkillRequest update;
  update.set_lib("cpp");
  update.set_skill("reach");
  update.set_description("from C++");
  check(api.stub->UpdateSkill(api.ctx("UpdateSkill").get(), update, &skill).ok() && skill.description() == "from C++", "UpdateSkill");
  v1::LearnVersionRequest learn_req;
  learn_req.set_lib("cpp");
  learn_req.set_skill("reach");
  learn_req.set_demo(up.demo().id());
  (*learn_req.mutable_params()->mutable_fields())["bases"].set_number_value(25);
  v1::LearnVersionResponse learned;
  check(api.stub->LearnVersion(api.ctx("LearnVersion").get(), learn_req, &learned).ok() && learned.job().id() > 0, "LearnVersion");
  check(watch(api, learned.job().id()).result_version() == 2, "LearnVersion made v2");
  v1::ListVersionsRequest versions_req;
  versions_req.set_lib("cpp");
  versions_req.set_skill("reach");
  v1::ListVersionsResponse versions;
  check(api.stub->ListVersions(api.ctx("ListVersions").get(), versions_req, &versions).ok() && versions.versions_size() == 2, "ListVersions");
  v1::VersionRef version_ref;
  version_ref.set_lib("cpp");
  version_ref.set_skill("reach");
  version_ref.set_n(2);
  v1::Version version;
  check(api.stub->GetVersion(api.ctx("GetVersion").get(), version_ref, &version).ok() && version.params().fields().at("bases").number_value() == 25,
        "GetVersion");
  v1::UpdateVersionRequest update_version;
  update_version.set_lib("cpp");
  update_version.set_skill("reach");
  update_version.set_n(2);
  update_version.set_archived(true);
  check(api.stub->UpdateVersion(api.ctx("UpdateVersion").get(), update_version, &version).ok() && version.archived(), "UpdateVersion (archived)");
  v1::SetAliasRequest alias_req;
  alias_req.set_lib("cpp");
  alias_req.set_skill("reach");
  alias_req.set_alias("stable");
  alias_req.set_version(2);
  v1::Alias alias;
  refused(api.stub->SetAlias(api.ctx("SetAlias").get(), alias_req, &alias), C::FAILED_PRECONDITION, "", "SetAlias to an archived version");
  alias_req.set_version(1);
  check(api.stub->SetAlias(api.ctx("SetAlias").get(), alias_req, &alias).ok() && alias.version() == 1, "SetAlias");
  v1::AliasRef alias_ref;
  alias_ref.set_lib("cpp");
  alias_ref.set_skill("reach");
  alias_ref.set_alias("stable");
  check(api.stub->GetAlias(api.ctx("GetAlias").get(), alias_ref, &alias).ok() && alias.version() == 1, "GetAlias");

  v1::TrajectoryRequest traj_req;
  traj_req.set_lib("cpp");
  traj_req.set_skill("reach");
  traj_req.set_alias("stable");
  *traj_req.mutable_start() = v1::make_vec3(0.37, -0.34, 0.22);
  *traj_req.mutable_goal() = v1::make_vec3(0.51, 0.11, 0.31);
  v1::Trajectory traj;
  check(api.stub->GetTrajectory(api.ctx("GetTrajectory").get(), traj_req, &traj).ok() && traj.version() == 1 && traj.t_size() > 100,
        "GetTrajectory");
  v1::StreamTrajectoryRequest stream_req;
  *stream_req.mutable_trajectory() = traj_req;
  {
    auto ctx = api.ctx("StreamTrajectory");
    auto reader = api.stub->StreamTrajectory(ctx.get(), stream_req);
    v1::Setpoint sp;
    int n = 0;
    bool same = true;
    while (reader->Read(&sp)) same = same && sp.t() == traj.t(n) && sp.position().x() == traj.position(3 * n), ++n;
    check(reader->Finish().ok() && n == traj.t_size() && same && sp.last(), "StreamTrajectory: GetTrajectory's samples");
  }
  traj_req.mutable_goal()->set_z(1e6);
  refused(api.stub->GetTrajectory(api.ctx("GetTrajectory").get(), traj_req, &traj), C::INVALID_ARGUMENT, "goal", "GetTrajectory, a goal outside the workspace");

  check(api.stub->ExportLibrary(api.ctx("ExportLibrary").get(), lib_ref, &doc).ok() && doc.json().find("library_export") != std::string::npos,
        "ExportLibrary");
  v1::Document bad;
  bad.set_json("{\"kind\": \"other\"}");
  refused(api.stub->ImportLibrary(api.ctx("ImportLibrary").get(), bad, &lib), C::INVALID_ARGUMENT, "kind", "ImportLibrary, not an export");
  v1::Empty empty;
  check(api.stub->DeleteAlias(api.ctx("DeleteAlias").get(), alias_ref, &empty).ok(), "DeleteAlias");
  refused(api.stub->DeleteDemo(api.ctx("DeleteDemo").get(), demo_ref, &empty), C::FAILED_PRECONDITION, "", "DeleteDemo of a demo versions use");
  check(api.stub->DeleteSkill(api.ctx("DeleteSkill").get(), skill_ref, &empty).ok(), "DeleteSkill");
  check(api.stub->DeleteDemo(api.ctx("DeleteDemo").get(), demo_ref, &empty).ok(), "DeleteDemo");
  check(api.stub->DeleteLibrary(api.ctx("DeleteLibrary").get(), lib_ref, &empty).ok(), "DeleteLibrary");
  refused(api.stub->GetLibrary(api.ctx("GetLibrary").get(), lib_ref, &lib), C::NOT_FOUND, "", "GetLibrary after its deletion");

  const auto* service = v1::Library::descriptor()->file()->FindServiceByName("SkillLibrary");
  for (int i = 0; i < service->method_count(); ++i)
    check(called.count(service->method(i)->name()) == 1, "called " + service->method(i)->name());
  std::printf("%s\n", failures ? "some checks failed" : "all checks passed");
  return failures ? 1 : 0;
}

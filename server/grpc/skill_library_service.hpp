#pragma once
// mimic.v1.SkillLibrary on the App core: every unary call through the REST bridge (the same
// route the HTTP API runs), the trajectory calls through prepare_trajectory / roll_out (no JSON
// on the hot path), and the three streams (docs/grpc.md).
#include <atomic>
#include <map>
#include <string>

#include "mimic/v1/skill_library.grpc.pb.h"
#include "server/app/app.hpp"

namespace mimic::server {

class SkillLibraryService final : public v1::SkillLibrary::Service {
 public:
  explicit SkillLibraryService(App& app) : app_(app) {}
  // Ends the streams (WatchJob, paced StreamTrajectory) at their next step: the server stops.
  void stop() { stopping_ = true; }

  using Ctx = grpc::ServerContext;
  grpc::Status CreateLibrary(Ctx*, const v1::CreateLibraryRequest*, v1::Library*) override;
  grpc::Status ListLibraries(Ctx*, const v1::ListLibrariesRequest*, v1::ListLibrariesResponse*) override;
  grpc::Status GetLibrary(Ctx*, const v1::LibraryRef*, v1::Library*) override;
  grpc::Status DeleteLibrary(Ctx*, const v1::LibraryRef*, v1::Empty*) override;
  grpc::Status ExportLibrary(Ctx*, const v1::LibraryRef*, v1::Document*) override;
  grpc::Status ImportLibrary(Ctx*, const v1::Document*, v1::Library*) override;
  grpc::Status UploadDemo(Ctx*, grpc::ServerReader<v1::UploadDemoRequest>*, v1::UploadDemoResponse*) override;
  grpc::Status ListDemos(Ctx*, const v1::ListDemosRequest*, v1::ListDemosResponse*) override;
  grpc::Status GetDemo(Ctx*, const v1::DemoRef*, v1::Demo*) override;
  grpc::Status DeleteDemo(Ctx*, const v1::DemoRef*, v1::Empty*) override;
  grpc::Status GetDemoTrack(Ctx*, const v1::DemoRef*, v1::Document*) override;
  grpc::Status ListJobs(Ctx*, const v1::ListJobsRequest*, v1::ListJobsResponse*) override;
  grpc::Status GetJob(Ctx*, const v1::JobRef*, v1::Job*) override;
  grpc::Status CancelJob(Ctx*, const v1::JobRef*, v1::Job*) override;
  grpc::Status WatchJob(Ctx*, const v1::JobRef*, grpc::ServerWriter<v1::Job>*) override;
  grpc::Status ListSkills(Ctx*, const v1::ListSkillsRequest*, v1::ListSkillsResponse*) override;
  grpc::Status GetSkill(Ctx*, const v1::SkillRef*, v1::Skill*) override;
  grpc::Status UpdateSkill(Ctx*, const v1::UpdateSkillRequest*, v1::Skill*) override;
  grpc::Status DeleteSkill(Ctx*, const v1::SkillRef*, v1::Empty*) override;
  grpc::Status LearnVersion(Ctx*, const v1::LearnVersionRequest*, v1::LearnVersionResponse*) override;
  grpc::Status ListVersions(Ctx*, const v1::ListVersionsRequest*, v1::ListVersionsResponse*) override;
  grpc::Status GetVersion(Ctx*, const v1::VersionRef*, v1::Version*) override;
  grpc::Status UpdateVersion(Ctx*, const v1::UpdateVersionRequest*, v1::Version*) override;
  grpc::Status SetAlias(Ctx*, const v1::SetAliasRequest*, v1::Alias*) override;
  grpc::Status GetAlias(Ctx*, const v1::AliasRef*, v1::Alias*) override;
  grpc::Status DeleteAlias(Ctx*, const v1::AliasRef*, v1::Empty*) override;
  grpc::Status GetTrajectory(Ctx*, const v1::TrajectoryRequest*, v1::Trajectory*) override;
  grpc::Status StreamTrajectory(Ctx*, const v1::StreamTrajectoryRequest*, grpc::ServerWriter<v1::Setpoint>*) override;

 private:
  // A unary call as the HTTP route at `path` (a template) answers it.
  grpc::Status call(const Ctx* ctx, http::verb method, const char* path, const google::protobuf::Message& in,
                    google::protobuf::Message* out, const std::optional<Json>& body = std::nullopt);
  // A GET whose JSON reply is carried whole, as a Document (an export, a track).
  grpc::Status document(const Ctx* ctx, const char* path, const google::protobuf::Message& in, v1::Document* out,
                        const std::map<std::string, std::string>& query);
  App& app_;
  std::atomic<bool> stopping_{false};
};

}  // namespace mimic::server

// grpc_load: the gRPC face's two targets (bench/grpc_bench.sh), from a C++ client.
//   unary:  GetTrajectory (4 s at 100 Hz, random start/goal pairs) from `--threads` threads, one
//           channel each, as fast as they are answered: calls/s and latency percentiles.
//   paced:  one StreamTrajectory paced at the trajectory's dt (1 kHz for --seconds): each
//           setpoint's send time (the server's stamp) against its due time (first send + t),
//           and its arrival here against the same, as percentiles.
#include <grpcpp/grpcpp.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <random>
#include <thread>
#include <vector>

#include "mimic/v1/skill_library.grpc.pb.h"
#include "schema/proto_values.hpp"

namespace v1 = mimic::v1;
using Clock = std::chrono::steady_clock;

namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

std::int64_t unix_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"grpc_load"};
  std::string target = "127.0.0.1:9090", lib = "bench", skill = "pick", mode = "unary";
  int threads = 2;
  double seconds = 10;
  app.add_option("mode", mode, "unary or paced")->check(CLI::IsMember({"unary", "paced"}));
  app.add_option("--target", target);
  app.add_option("--lib", lib);
  app.add_option("--skill", skill);
  app.add_option("--threads", threads)->check(CLI::Range(1, 256));
  app.add_option("--seconds", seconds)->check(CLI::Range(1.0, 3600.0));
  CLI11_PARSE(app, argc, argv);

  if (mode == "unary") {
    std::atomic<long> calls{0}, failures{0};
    std::vector<std::vector<double>> latencies(static_cast<std::size_t>(threads));
    const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    std::vector<std::thread> pool;
    for (int k = 0; k < threads; ++k)
      pool.emplace_back([&, k] {
        grpc::ChannelArguments args;
        args.SetInt("grpc.use_local_subchannel_pool", 1);  // a connection per thread, not one shared
        auto stub = v1::SkillLibrary::NewStub(grpc::CreateCustomChannel(target, grpc::InsecureChannelCredentials(), args));
        std::mt19937 rng(static_cast<unsigned>(k) + 1);
        std::uniform_real_distribution<double> u(-0.05, 0.05);
        v1::TrajectoryRequest req;
        req.set_lib(lib);
        req.set_skill(skill);
        req.set_duration(4.0);
        req.set_dt(0.01);
        v1::Trajectory traj;
        while (Clock::now() < end) {
          *req.mutable_start() = v1::make_vec3(0.37 + u(rng), -0.34 + u(rng), 0.22 + u(rng));
          *req.mutable_goal() = v1::make_vec3(0.51 + u(rng), 0.11 + u(rng), 0.31 + u(rng));
          grpc::ClientContext ctx;
          const auto t0 = Clock::now();
          const grpc::Status s = stub->GetTrajectory(&ctx, req, &traj);
          latencies[static_cast<std::size_t>(k)].push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
          (s.ok() && traj.t_size() == 401 ? calls : failures)++;
        }
      });
    for (auto& t : pool) t.join();
    std::vector<double> all;
    for (const auto& l : latencies) all.insert(all.end(), l.begin(), l.end());
    std::printf("GetTrajectory (401 samples): %.0f calls/s from %d threads over %.0f s; %ld failed; latency p50 %.2f ms, p99 %.2f ms\n",
                static_cast<double>(calls) / seconds, threads, seconds, failures.load(), percentile(all, 0.5), percentile(all, 0.99));
    return failures > 0 ? 1 : 0;
  }

  auto stub = v1::SkillLibrary::NewStub(grpc::CreateChannel(target, grpc::InsecureChannelCredentials()));
  v1::StreamTrajectoryRequest req;
  req.set_paced(true);
  auto* t = req.mutable_trajectory();
  t->set_lib(lib);
  t->set_skill(skill);
  *t->mutable_start() = v1::make_vec3(0.37, -0.34, 0.22);
  *t->mutable_goal() = v1::make_vec3(0.51, 0.11, 0.31);
  t->set_duration(seconds);
  t->set_dt(0.001);
  t->set_continue_past_tau(false);
  grpc::ClientContext ctx;
  auto reader = stub->StreamTrajectory(&ctx, req);
  v1::Setpoint sp;
  std::vector<double> send_late, arrive_late;
  std::int64_t first_sent = 0;
  double first_t = 0;
  while (reader->Read(&sp)) {
    const std::int64_t now = unix_ns();
    if (send_late.empty()) first_sent = sp.sent_unix_ns(), first_t = sp.t();
    const double due = static_cast<double>(first_sent) + (sp.t() - first_t) * 1e9;
    send_late.push_back((static_cast<double>(sp.sent_unix_ns()) - due) / 1e6);
    arrive_late.push_back((static_cast<double>(now) - due) / 1e6);
  }
  const grpc::Status s = reader->Finish();
  if (!s.ok()) {
    std::fprintf(stderr, "grpc_load: %s\n", s.error_message().c_str());
    return 1;
  }
  std::printf("StreamTrajectory paced at 1 kHz for %.0f s: %zu setpoints; send time after due p50 %.3f ms, p99 %.3f ms, max %.3f ms; "
              "arrival after due p50 %.3f ms, p99 %.3f ms, max %.3f ms\n",
              seconds, send_late.size(), percentile(send_late, 0.5), percentile(send_late, 0.99), percentile(send_late, 1.0),
              percentile(arrive_late, 0.5), percentile(arrive_late, 0.99), percentile(arrive_late, 1.0));
  return 0;
}

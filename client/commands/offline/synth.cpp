// mimic synth paper|power|random OUT [--layout open3d|tum] [--fps F] [--duration S] [--seed N]
//   [--depth-noise MM] [--holes SHARE] [--tremor MM]
// Renders a synthesized RGB-D demonstration (an articulated hand the real MediaPipe detects)
// with its ground truth; OUT is a folder, or a .zip / .tar.gz.
#include <cstdio>

#include "client/commands/commands.hpp"
#include "client/output.hpp"
#include "core/error.hpp"
#include "learn/synth/synth_writer.hpp"

namespace mimic::cli {
namespace {

struct SynthCli {
  std::string script, out;
  synth::SynthOptions options;
  double duration = 8;
};

void run(const SynthCli& c) {
  if (!(c.options.fps > 0 && c.options.fps <= 120)) throw InputError("--fps", "must be in (0, 120]");
  if (c.options.depth_noise_mm < 0 || c.options.tremor_mm < 0) throw InputError("--depth-noise", "noise must not be negative");
  if (!(c.options.hole_share >= 0 && c.options.hole_share < 1)) throw InputError("--holes", "must be in [0, 1)");
  if (!(c.duration > 0 && c.duration <= 600)) throw InputError("--duration", "must be in (0, 600] seconds");
  std::vector<synth::Keyframe> keys;
  if (c.script == "paper") keys = synth::paper_keyframes();
  else if (c.script == "power") keys = synth::power_keyframes();
  else if (c.script == "random") keys = synth::random_keyframes(c.options.seed, c.duration);
  else throw InputError("script", "must be paper, power or random, not '" + c.script + "'");
  const auto grip = c.script == "power" ? synth::Grip::power : synth::Grip::pinch;
  const auto frames = synth::sample_script(keys, c.options.fps, grip);
  const auto scene = c.script == "paper" ? synth::paper_scene(frames)
                     : c.script == "power" ? synth::power_scene(frames)
                                           : std::vector<std::vector<synth::SceneBox>>{};
  const auto n = synth::write_synth_recording(frames, c.options, c.out, scene);
  if (json_output())
    return print_json({{"recording", c.out}, {"frames", n}, {"duration", frames.back().t}, {"fps", c.options.fps}});
  std::fprintf(stderr, "synthesized %zu frames (%.1f s at %g fps) into %s\n", n, frames.back().t, c.options.fps, c.out.c_str());
}

}  // namespace

void add_synth(CLI::App& app) {
  auto c = std::make_shared<SynthCli>();
  CLI::App* cmd = app.add_subcommand("synth", "Synthesize an RGB-D hand demonstration with ground truth");
  cmd->add_option("script", c->script,
                  "paper (the paper's pick-and-place, a pinch), power (a whole-hand grasp of a large box) or random")->required();
  cmd->add_option("out", c->out, "Output folder, or a .zip / .tar.gz")->required();
  cmd->add_option("--layout", c->options.layout, "open3d, tum, or raw (plain pixel files, for other writers)")->capture_default_str();
  cmd->add_option("--fps", c->options.fps, "Frames per second")->capture_default_str();
  cmd->add_option("--duration", c->duration, "Seconds (random script)")->capture_default_str();
  cmd->add_option("--seed", c->options.seed, "Random seed (random script, noise)")->capture_default_str();
  cmd->add_option("--depth-noise", c->options.depth_noise_mm, "Depth noise sigma at 1 m, mm")->capture_default_str();
  cmd->add_option("--holes", c->options.hole_share, "Share of depth pixels with no data")->capture_default_str();
  cmd->add_option("--tremor", c->options.tremor_mm, "Wrist tremor sigma, mm")->capture_default_str();
  cmd->add_option("--threads", c->options.threads, "Render threads")->capture_default_str();
  cmd->callback([c] { run(*c); });
}

}  // namespace mimic::cli

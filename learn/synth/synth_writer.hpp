#pragma once
// Writes a synthesized demonstration as a recording in the layouts Mimic reads (Open3D or TUM
// folder, optionally packed as zip or tar.gz) with its ground truth beside it:
//   ground_truth.json: per frame t, wrist joint, hand quaternion (w, x, y, z), the 21 joint
//     centres, the camera-visible wrist point (the wrist pixel back-projected with the rendered
//     depth), the thumb-index distance, the script's closure and the true grasp flag
//     (ScriptFrame::grasp: from the end of the closing motion to halfway through the opening);
//   trajectory.csv: t,x,y,z,qw,qx,qy,qz,grip of the wrist joint (a trajectory demo).
#include <string>

#include "learn/synth/scripts.hpp"

namespace mimic::synth {

struct SynthOptions {
  std::string layout = "open3d";  // or "tum"
  double fps = 15;
  double depth_noise_mm = 0;      // Gaussian sigma at 1 m, growing with z^2 (a D435's shape)
  double hole_share = 0;          // share of depth pixels set to 0 (no data)
  double tremor_mm = 0;           // Gaussian wrist jitter per frame
  unsigned seed = 1;
  int threads = 2;
};


// Renders `frames` into `out`: a folder, or a .zip / .tar.gz file (packed from a scratch folder).
// Returns the number of frames.
// `objects`: the scene per frame (empty: the bare table).
std::size_t write_synth_recording(const std::vector<ScriptFrame>& frames, const SynthOptions& options,
                                  const std::string& out, const std::vector<std::vector<SceneBox>>& objects = {});

}  // namespace mimic::synth

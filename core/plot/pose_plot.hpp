#pragma once
// The paper's Fig. 5 as SVG: X, Y, Z, the hand's yaw, pitch and roll, and the gripper over time,
// for one or more pose series (a generated trajectory; the robot's executed path), beside the
// demonstration they came from and its thumb-index distance. `mimic execute --plot` draws the
// desired and the executed path; mimicd's trajectory with format=svg the generated one.
// A string out: no I/O.
#include <string>
#include <vector>

#include "core/demonstration.hpp"
#include "core/hand_track.hpp"
#include "core/trajectory.hpp"

namespace mimic {

struct PoseSeries {
  std::string name, color;  // legend, SVG colour
  bool dashed = false;
  std::vector<double> t;
  std::vector<Vec3> position;
  std::vector<Quat> orientation;  // gripper frame
  std::vector<double> gripper;    // 1 closed
};

PoseSeries pose_series(const Trajectory& trajectory, std::string name, std::string color, bool dashed);

// The demonstration beside the series.
struct DemoOverlay {
  std::vector<double> t;
  std::vector<Vec3> position;
  std::vector<Quat> orientation;   // gripper frame
  std::vector<double> grip;        // 1 closed
  std::vector<double> thumb_index;  // metres, per sample; empty for a trajectory demo
};

// A hand track's samples (its gaps as breaks in the lines) or a trajectory demonstration's.
DemoOverlay demo_overlay(const HandTrack& track);
DemoOverlay demo_overlay(const Demonstration& demo);
// Its time from first to last sample onto [0, duration]: a skill keeps its demo's timing by
// phase, so the two line up for any duration. Throws InputError(field) below two samples.
void fit_to_duration(DemoOverlay& demo, double duration, const std::string& field);

// Seven panels (X, Y, Z [m]; yaw, pitch, roll [deg] of the hand frame; the gripper, labelled
// `gripper_label`), each with every series and the demonstration; an eighth with the
// demonstration's thumb-index distance when it has one.
std::string pose_plot_svg(const std::string& title, const std::vector<PoseSeries>& series, const std::string& gripper_label,
                          const DemoOverlay* demo = nullptr);

}  // namespace mimic

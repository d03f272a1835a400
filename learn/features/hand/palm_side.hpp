#pragma once
// Which side of the palm plane is the back of the hand, from where the fingers bend.
//
// The palm frame (hand_features.hpp: x forward, z = forward x (index - pinky)) has its z out of
// the back of a right hand. A left hand, or a hand MediaPipe labelled as its mirror image (its
// index knuckle where the little finger's is: a right hand seen from above read as a left one
// seen from below), puts z out of the palm: a grasp from above would be served from below. The
// fingers bend towards the palm, whatever the labels, so the side the four fingers' middle joints
// and tips lie on, summed over the whole track (a hand does not change sides within a demo; flexed
// frames weigh most, an open one's few millimetres little), is the palm's (docs/hand-3d.md).
#include "core/hand_track.hpp"

namespace mimic {

// The four fingers' middle joints and tips along the sample's hand z, relative to the palm's
// centre (wrist, index and little-finger knuckles), summed over the samples with landmarks [m].
// Negative: they lie on the palm's side, as the palm frame has it.
double finger_side_along_hand_z(const HandTrack& track);

// Turns every sample's hand by pi about its forward (x) axis where the fingers lie on the side the
// frame calls the back of the hand: z then points out of the back, the fingers' direction kept.
// True if it turned them.
bool face_back_of_hand_away_from_fingers(HandTrack& track);

}  // namespace mimic

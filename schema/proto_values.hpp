#pragma once
// Building the gRPC messages' small values (mimic.v1.Vec3, mimic.v1.Quaternion) in one line.
#include "mimic/v1/skill_library.pb.h"

namespace mimic::v1 {

inline Vec3 make_vec3(double x, double y, double z) {
  Vec3 v;
  v.set_x(x);
  v.set_y(y);
  v.set_z(z);
  return v;
}

inline Quaternion make_quaternion(double w, double x, double y, double z) {
  Quaternion q;
  q.set_w(w);
  q.set_x(x);
  q.set_y(y);
  q.set_z(z);
  return q;
}

}  // namespace mimic::v1

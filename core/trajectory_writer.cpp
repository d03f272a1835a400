#include "core/trajectory_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>

namespace mimic {
namespace {

constexpr double kPow10[16] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// Writes n's decimal digits ending at `end`, two at a time; returns the first.
char* digits_backwards(std::uint64_t n, char* end) {
  while (n >= 100) {
    const auto r = static_cast<unsigned>(n % 100);
    n /= 100;
    end -= 2;
    end[0] = kDigitPairs[2 * r];
    end[1] = kDigitPairs[2 * r + 1];
  }
  if (n >= 10) {
    end -= 2;
    end[0] = kDigitPairs[2 * n];
    end[1] = kDigitPairs[2 * n + 1];
  } else {
    *--end = static_cast<char>('0' + n);
  }
  return end;
}

// Fixed decimals by integer arithmetic: round(|v| 10^d), split into whole and fraction digits,
// trailing zeros dropped. Falls back to the full form when the scaled value exceeds 2^63.
bool put_fixed(std::string& out, double v, int d) {
  const double scaled = std::abs(v) * kPow10[d] + 0.5;
  if (!(scaled < 9.0e18)) return false;
  auto n = static_cast<std::uint64_t>(scaled);
  if (n == 0) {
    out += '0';
    return true;
  }
  const auto unit = static_cast<std::uint64_t>(kPow10[d]);
  const std::uint64_t whole = n / unit;
  std::uint64_t frac = n - whole * unit;
  char buf[48];
  char* end = buf + sizeof buf;
  char* p = end;
  if (frac != 0) {
    int width = d;
    while (frac % 10 == 0) {
      frac /= 10;
      --width;
    }
    char* start = digits_backwards(frac, p);
    while (p - start < width) *--start = '0';  // leading zeros of the fraction
    p = start;
    *--p = '.';
  }
  p = digits_backwards(whole, p);
  if (v < 0) *--p = '-';
  out.append(p, end);
  return true;
}

}  // namespace

void append_number(std::string& out, double v, NumberFormat f) {
  if (f.decimals >= 0 && f.decimals < 16 && put_fixed(out, v, f.decimals)) return;
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

namespace {

template <class Get>
void column(std::string& out, const char* name, const Trajectory& t, int width, NumberFormat f, Get get) {
  out += ",\"";
  out += name;
  out += "\":[";
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    if (i) out += ',';
    if (width > 1) out += '[';
    for (int c = 0; c < width; ++c) {
      if (c) out += ',';
      append_number(out, get(t.samples[i], c), f);
    }
    if (width > 1) out += ']';
  }
  out += ']';
}

}  // namespace

void write_trajectory_json(const Trajectory& t, std::string& out, NumberFormat f) {
  out.clear();
  out.reserve(64 + t.samples.size() * 420);
  out += "{\"kind\":\"trajectory\",\"schema_version\":1,\"reached_goal\":";
  out += t.reached_goal ? "true" : "false";
  column(out, "t", t, 1, f, [](const TrajectorySample& s, int) { return s.t; });
  column(out, "position", t, 3, f, [](const TrajectorySample& s, int c) { return s.position[c]; });
  column(out, "velocity", t, 3, f, [](const TrajectorySample& s, int c) { return s.velocity[c]; });
  column(out, "acceleration", t, 3, f, [](const TrajectorySample& s, int c) { return s.acceleration[c]; });
  column(out, "orientation", t, 4, f, [](const TrajectorySample& s, int c) {
    return c == 0 ? s.orientation.w() : s.orientation.vec()[c - 1];
  });
  column(out, "angular_velocity", t, 3, f, [](const TrajectorySample& s, int c) { return s.angular_velocity[c]; });
  column(out, "gripper", t, 1, f, [](const TrajectorySample& s, int) { return s.gripper; });
  out += "}\n";
}

void write_trajectory_csv(const Trajectory& t, std::string& out, NumberFormat f) {
  out.clear();
  out.reserve(64 + t.samples.size() * 360);
  out += "t,x,y,z,vx,vy,vz,ax,ay,az,qw,qx,qy,qz,wx,wy,wz,gripper\n";
  for (const TrajectorySample& s : t.samples) {
    const double v[18] = {s.t, s.position.x(), s.position.y(), s.position.z(), s.velocity.x(),
                          s.velocity.y(), s.velocity.z(), s.acceleration.x(), s.acceleration.y(),
                          s.acceleration.z(), s.orientation.w(), s.orientation.x(), s.orientation.y(),
                          s.orientation.z(), s.angular_velocity.x(), s.angular_velocity.y(),
                          s.angular_velocity.z(), s.gripper};
    for (int c = 0; c < 18; ++c) {
      if (c) out += ',';
      append_number(out, v[c], f);
    }
    out += '\n';
  }
}

}  // namespace mimic

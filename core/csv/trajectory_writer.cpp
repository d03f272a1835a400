#include "core/csv/trajectory_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>

namespace mimic {
namespace {

constexpr double kPow10[16] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
constexpr std::uint64_t kUnit[16] = {1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull, 1000000ull,
                                     10000000ull, 100000000ull, 1000000000ull, 10000000000ull,
                                     100000000000ull, 1000000000000ull, 10000000000000ull,
                                     100000000000000ull, 1000000000000000ull};
constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";
constexpr std::size_t kMaxNumberChars = 32;  // "-" + 17 digits + "." + ... or the full form

void pair(char* p, unsigned v) { std::memcpy(p, kDigitPairs + 2 * v, 2); }

// Writes n's decimal digits ending at `end`, two at a time; returns the first.
char* digits_backwards(std::uint64_t n, char* end) {
  while (n >= 100) {
    end -= 2;
    pair(end, static_cast<unsigned>(n % 100));
    n /= 100;
  }
  if (n >= 10) {
    end -= 2;
    pair(end, static_cast<unsigned>(n));
  } else {
    *--end = static_cast<char>('0' + n);
  }
  return end;
}

// Exactly `width` digits of f (< 10^width), leading zeros kept. The common width 9 splits f into
// independent parts so the divisions (by constants: multiplications) do not form one long chain.
void fixed_width(std::uint64_t f, int width, char* out) {
  if (width == 9) {
    const auto v = static_cast<std::uint32_t>(f);
    const std::uint32_t top = v / 100000, low = v % 100000;  // 4 and 5 digits
    pair(out, top / 100);
    pair(out + 2, top % 100);
    out[4] = static_cast<char>('0' + low / 10000);
    const std::uint32_t low4 = low % 10000;
    pair(out + 5, low4 / 100);
    pair(out + 7, low4 % 100);
    return;
  }
  for (int i = width - 1; i >= 0; --i) {
    out[i] = static_cast<char>('0' + f % 10);
    f /= 10;
  }
}

// Fixed decimals without a runtime division: the whole part by truncation, the fraction as
// round((|v| - whole) 10^d) (|v| - whole is exact), trailing zeros dropped. Returns nullptr for
// |v| of 2^53 or more (the caller writes the full form).
char* put_fixed(char* p, double v, int d) {
  const double a = std::abs(v);
  if (!(a < 9007199254740992.0)) return nullptr;
  auto whole = static_cast<std::uint64_t>(a);
  auto frac = static_cast<std::uint64_t>((a - static_cast<double>(whole)) * kPow10[d] + 0.5);
  if (frac >= kUnit[d]) {  // rounded up to the next whole number
    ++whole;
    frac -= kUnit[d];
  }
  if (whole == 0 && frac == 0) {
    *p++ = '0';
    return p;
  }
  if (v < 0) *p++ = '-';
  if (whole < 10) {  // by far the most common: positions, quaternions, velocities, gripper
    *p++ = static_cast<char>('0' + whole);
  } else {
    char buf[24];
    char* first = digits_backwards(whole, buf + sizeof buf);
    const auto n = static_cast<std::size_t>(buf + sizeof buf - first);
    std::memcpy(p, first, n);
    p += n;
  }
  if (frac != 0) {
    *p++ = '.';
    fixed_width(frac, d, p);
    // Trailing zeros dropped. For up to 9 decimals (at most 8 zeros) they are counted from the
    // value without a data-dependent loop, whose mispredictions cost more than the digits.
    int zeros = 0;
    if (d <= 9) {
      if (frac % 100000 == 0) zeros += 5, frac /= 100000;
      if (frac % 100 == 0) zeros += 2, frac /= 100;
      if (frac % 100 == 0) zeros += 2, frac /= 100;
      if (frac % 10 == 0) zeros += 1;
    } else {
      while (frac % 10 == 0) ++zeros, frac /= 10;
    }
    p += d - zeros;
  }
  return p;
}

char* put_number(char* p, double v, NumberFormat f) {
  if (f.decimals >= 0 && f.decimals < 16)
    if (char* e = put_fixed(p, v, f.decimals)) return e;
  return std::to_chars(p, p + kMaxNumberChars, v).ptr;
}

// The document is written through a pointer into a per-thread scratch buffer sized for the worst
// case (kept between calls, so no zero-filling or growth per document), then copied out once:
// no per-number bounds checks or appends.
class Writer {
 public:
  Writer(std::string& out, std::size_t max_chars) : out_(out) {
    thread_local std::unique_ptr<char[]> scratch;
    thread_local std::size_t capacity = 0;
    if (capacity < max_chars) {
      capacity = max_chars + max_chars / 2;
      scratch = std::make_unique<char[]>(capacity);
    }
    begin_ = p_ = scratch.get();
  }
  ~Writer() { out_.assign(begin_, static_cast<std::size_t>(p_ - begin_)); }
  void text(const char* s) { text(std::string_view(s)); }
  void text(std::string_view s) {
    if (s.empty()) return;  // (an empty view's data() may be null, which memcpy must not get)
    std::memcpy(p_, s.data(), s.size());
    p_ += s.size();
  }
  void ch(char c) { *p_++ = c; }
  void number(double v, NumberFormat f) { p_ = put_number(p_, v, f); }

 private:
  std::string& out_;
  char* begin_;
  char* p_;
};

template <class Get>
void column(Writer& w, const char* name, const Trajectory& t, int width, NumberFormat f, Get get) {
  w.text(",\"");
  w.text(name);
  w.text("\":[");
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    if (i) w.ch(',');
    if (width > 1) w.ch('[');
    for (int c = 0; c < width; ++c) {
      if (c) w.ch(',');
      w.number(get(t.samples[i], c), f);
    }
    if (width > 1) w.ch(']');
  }
  w.ch(']');
}

}  // namespace

void append_number(std::string& out, double v, NumberFormat f) {
  char buf[kMaxNumberChars];
  out.append(buf, put_number(buf, v, f));
}

void write_trajectory_json(const Trajectory& t, std::string& out, NumberFormat f, std::string_view members) {
  constexpr std::size_t kPerSample = 18 * (kMaxNumberChars + 1) + 16;
  Writer w(out, 512 + members.size() + t.samples.size() * kPerSample);
  w.text("{\"kind\":\"trajectory\",\"schema_version\":1,\"reached_goal\":");
  w.text(t.reached_goal ? "true" : "false");
  w.text(",\"goal_distance\":");
  w.number(t.goal_distance, NumberFormat::full());
  w.text(members);
  column(w, "t", t, 1, f, [](const TrajectorySample& s, int) { return s.t; });
  column(w, "position", t, 3, f, [](const TrajectorySample& s, int c) { return s.position[c]; });
  column(w, "velocity", t, 3, f, [](const TrajectorySample& s, int c) { return s.velocity[c]; });
  column(w, "acceleration", t, 3, f, [](const TrajectorySample& s, int c) { return s.acceleration[c]; });
  column(w, "orientation", t, 4, f, [](const TrajectorySample& s, int c) {
    return c == 0 ? s.orientation.w() : s.orientation.vec()[c - 1];
  });
  column(w, "angular_velocity", t, 3, f, [](const TrajectorySample& s, int c) { return s.angular_velocity[c]; });
  column(w, "gripper", t, 1, f, [](const TrajectorySample& s, int) { return s.gripper; });
  w.text("}\n");
}

void write_trajectory_csv(const Trajectory& t, std::string& out, NumberFormat f) {
  Writer w(out, 128 + t.samples.size() * 18 * (kMaxNumberChars + 1));
  w.text("t,x,y,z,vx,vy,vz,ax,ay,az,qw,qx,qy,qz,wx,wy,wz,gripper\n");
  for (const TrajectorySample& s : t.samples) {
    const double v[18] = {s.t, s.position.x(), s.position.y(), s.position.z(), s.velocity.x(),
                          s.velocity.y(), s.velocity.z(), s.acceleration.x(), s.acceleration.y(),
                          s.acceleration.z(), s.orientation.w(), s.orientation.x(), s.orientation.y(),
                          s.orientation.z(), s.angular_velocity.x(), s.angular_velocity.y(),
                          s.angular_velocity.z(), s.gripper};
    for (int c = 0; c < 18; ++c) {
      if (c) w.ch(',');
      w.number(v[c], f);
    }
    w.ch('\n');
  }
}

}  // namespace mimic

#include "server/http/negotiation.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <string_view>

namespace mimic::server {
namespace {

struct Range {
  std::string type, subtype;  // lower case; "*" for a wildcard
  double q = 1;
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::vector<Range> parse_accept(const std::string& accept) {
  std::vector<Range> out;
  std::string_view rest(accept);
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    std::string_view item = trim(rest.substr(0, comma));
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
    if (item.empty()) continue;
    Range r;
    const std::size_t semi = item.find(';');
    const std::string_view type = trim(item.substr(0, semi));
    const std::size_t slash = type.find('/');
    if (slash == std::string_view::npos) continue;  // not a media range: ignored
    r.type = lower(trim(type.substr(0, slash)));
    r.subtype = lower(trim(type.substr(slash + 1)));
    for (std::string_view params = semi == std::string_view::npos ? "" : item.substr(semi + 1); !params.empty();) {
      const std::size_t next = params.find(';');
      const std::string_view p = trim(params.substr(0, next));
      params = next == std::string_view::npos ? std::string_view() : params.substr(next + 1);
      if (p.size() > 2 && (p[0] == 'q' || p[0] == 'Q') && p[1] == '=') r.q = std::strtod(std::string(p.substr(2)).c_str(), nullptr);
    }
    out.push_back(r);
  }
  return out;
}

// The q of the most specific range matching `media_type` (a more specific range decides, as RFC
// 9110 asks: "text/csv;q=0, */*" refuses CSV), or -1 when none matches.
double quality(const std::vector<Range>& ranges, const std::string& media_type) {
  const std::string m = lower(media_type.substr(0, media_type.find(';')));
  const std::size_t slash = m.find('/');
  const std::string type = m.substr(0, slash), subtype = slash == std::string::npos ? "" : m.substr(slash + 1);
  int best_specificity = -1;
  double q = -1;
  for (const Range& r : ranges) {
    int specificity = -1;
    if (r.type == type && r.subtype == subtype) specificity = 2;
    else if (r.type == type && r.subtype == "*") specificity = 1;
    else if (r.type == "*" && r.subtype == "*") specificity = 0;
    if (specificity > best_specificity) {
      best_specificity = specificity;
      q = r.q;
    }
  }
  return q;
}

}  // namespace

std::string negotiate(const std::string& accept, const std::vector<Offer>& offers) {
  const std::vector<Range> ranges = parse_accept(accept);
  if (ranges.empty()) return offers.empty() ? "" : offers.front().format;
  std::string best;
  double best_q = 0;
  for (const Offer& o : offers) {
    const double q = quality(ranges, o.media_type);
    if (q > best_q) {
      best_q = q;
      best = o.format;
    }
  }
  return best;
}

std::string negotiate_or_406(const Request& r, const std::vector<Offer>& offers) {
  std::string format = negotiate(r.header(http::field::accept), offers);
  if (format.empty()) {
    std::string served;
    for (const Offer& o : offers) served += (served.empty() ? "" : ", ") + o.media_type;
    throw ApiError(http::status::not_acceptable, "not_acceptable", "this route serves " + served + "; Accept allows none of them",
                   "Accept");
  }
  return format;
}

bool acceptable(const std::string& accept, const std::string& media_type) {
  const std::vector<Range> ranges = parse_accept(accept);
  return ranges.empty() || quality(ranges, media_type) > 0;
}

}  // namespace mimic::server

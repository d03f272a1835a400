#pragma once
// The web face's files (server/web/), compiled in by scripts/embed_web.py: the page needs no CDN
// and nothing installed beside mimicd.
#include <cstddef>
#include <string_view>

namespace mimic::server {

struct WebAsset {
  std::string_view name;          // the file name, served at /ui/<name> (index.html also at /)
  std::string_view content_type;
  std::string_view body;
  std::string_view etag;          // a strong tag: the first 80 bits of the bytes' sha256
};

extern const WebAsset kWebAssets[];
extern const std::size_t kWebAssetCount;

// The asset named `name`, or null.
inline const WebAsset* find_web_asset(std::string_view name) {
  for (std::size_t i = 0; i < kWebAssetCount; ++i)
    if (kWebAssets[i].name == name) return &kWebAssets[i];
  return nullptr;
}

}  // namespace mimic::server

#pragma once
// What a recording file is, from its bytes rather than its name: the one test the server
// (a declared media type checked against the body) and the client (the media type an upload
// is sent as) share, so the two never disagree.
#include <string>

namespace mimic::recording {

enum class RecordingKind { csv, json, zip, tar, gzip, xz, zstd, bag, folder, unknown };

// A folder for a directory; otherwise the first bytes decide: the archive magics (zip, gzip,
// xz, zstd, "ustar" at 257), a rosbag v2 header, JSON (a '{' or '[' first), text (no NUL or other
// control bytes: a CSV); unknown for anything else, an empty or unreadable file included.
RecordingKind sniff_recording(const std::string& path);

// The media type an upload of this kind is sent as ("" for folder and unknown).
std::string media_type_of(RecordingKind kind);
// The upload's format: csv, json, archive or bag ("" for folder and unknown).
std::string upload_format_of(RecordingKind kind);
// For messages: "a zip archive", "a rosbag (.bag)", ...
std::string describe(RecordingKind kind);

}  // namespace mimic::recording

#pragma once
// The data folder: the SQLite database, recordings stored by content (sha256; or in a folder of
// their own), uploads in progress, scratch space, and a lock file so that two servers cannot
// share (and corrupt) one folder.
#include <cstdint>
#include <string>

namespace mimic::server {

class DataDir {
 public:
  // Creates the layout, takes the lock (throws a clear error when another mimicd holds it) and
  // removes partial uploads a crash left behind. Recordings go to `recordings` when given (a
  // folder instances on one database share; docs/postgresql.md), else to root/recordings.
  explicit DataDir(std::string root, std::string recordings = "");
  ~DataDir();
  DataDir(const DataDir&) = delete;
  DataDir& operator=(const DataDir&) = delete;

  const std::string& root() const { return root_; }
  std::string database_path() const { return root_ + "/mimic.db"; }
  // A fresh path for an upload in progress.
  std::string new_upload_path();
  // Moves a finished upload to <recordings>/<sha256>.<format> (or drops it when that recording is
  // already stored: re-uploading is free), by an atomic rename: a recording is never seen half
  // written, and two instances storing the same bytes at once leave one whole file. Across file
  // systems it is copied beside its final name first. Returns the sha256 and size.
  struct Stored {
    std::string sha256;
    std::int64_t size = 0;
    bool already_stored = false;
  };
  Stored store_upload(const std::string& upload_path, const std::string& format);
  std::string recording_path(const std::string& sha256, const std::string& format) const;
  // Where extraction unpacks archives (emptied at start: a crash may leave files behind).
  std::string scratch_dir() const { return root_ + "/scratch"; }
  // Colour frames of recordings cached as small JPEGs for the web face (server/data/demo_frames.hpp):
  // derived data, rebuilt when missing, so it stays with this instance.
  std::string frames_cache_dir() const { return root_ + "/cache/frames"; }
  // ROS_HOME for the .bag reader (rosbag_storage's plugin cache), created: derived data too.
  std::string ros_home() const { return root_ + "/cache/ros"; }
  std::size_t partial_uploads_removed() const { return partial_removed_; }
  // Bytes an unprivileged writer may still put in the data folder's file system.
  std::uint64_t free_space() const;

 private:
  std::string root_, recordings_;
  int lock_fd_ = -1;
  std::size_t partial_removed_ = 0;
};

// The whole of a file the data folder holds (a recording, a cached frame); throws naming it.
std::string read_stored_file(const std::string& path);

// Hex SHA-256 of a file, read in chunks (never whole in memory).
std::string sha256_file(const std::string& path);
std::string sha256_hex(std::string_view data);

}  // namespace mimic::server

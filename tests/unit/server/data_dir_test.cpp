// The data folder's recordings: stored by content in a folder of their own when given (the folder
// instances on one database share), by an atomic rename, across file systems too, and whole when
// two instances store the same bytes at once.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "server/data/data_dir.hpp"

namespace mimic::server {
namespace {
namespace fs = std::filesystem;

struct Folder {
  fs::path path;
  explicit Folder(const fs::path& parent) {
    path = parent / ("mimic-datadir-" + std::to_string(::getpid()) + "-" + std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    fs::create_directories(path);
  }
  ~Folder() { fs::remove_all(path); }
};

std::string upload(DataDir& d, const std::string& bytes) {
  const std::string path = d.new_upload_path();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t files_in(const fs::path& p) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(p)) ++n;
  return n;
}

TEST(DataDir, RecordingsGoToTheirOwnFolderWhenGiven) {
  Folder root(fs::temp_directory_path()), shared(fs::temp_directory_path());
  DataDir d((root.path / "data").string(), shared.path.string());
  const std::string first = upload(d, "t,x,y,z\n0,1,2,3\n");
  const DataDir::Stored s = d.store_upload(first, "csv");
  EXPECT_EQ(d.recording_path(s.sha256, "csv"), (shared.path / (s.sha256 + ".csv")).string());
  EXPECT_EQ(contents(d.recording_path(s.sha256, "csv")), "t,x,y,z\n0,1,2,3\n");
  EXPECT_FALSE(fs::exists(first));
  EXPECT_FALSE(fs::exists(root.path / "data" / "recordings" / (s.sha256 + ".csv")));
  EXPECT_TRUE(d.store_upload(upload(d, "t,x,y,z\n0,1,2,3\n"), "csv").already_stored);
  EXPECT_EQ(files_in(shared.path), 1u);
}

TEST(DataDir, ARecordingIsCopiedAcrossFileSystemsAndRenamedWhole) {
  struct stat tmp {}, shm {};
  ASSERT_EQ(::stat(fs::temp_directory_path().c_str(), &tmp), 0);
  ASSERT_EQ(::stat("/dev/shm", &shm), 0) << "the test needs /dev/shm (a tmpfs) as a second file system";
  ASSERT_NE(tmp.st_dev, shm.st_dev) << "the temporary folder and /dev/shm are one file system here";
  Folder root(fs::temp_directory_path()), shared("/dev/shm");
  DataDir d((root.path / "data").string(), shared.path.string());
  const std::string bytes(3 << 20, 'r');  // 3 MiB
  const std::string path = upload(d, bytes);
  const DataDir::Stored s = d.store_upload(path, "archive");
  EXPECT_EQ(contents(d.recording_path(s.sha256, "archive")), bytes);
  EXPECT_EQ(s.sha256, sha256_hex(bytes));
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(files_in(shared.path), 1u);  // no copy left beside it
}

TEST(DataDir, TwoInstancesStoringTheSameBytesAtOnceLeaveOneWholeFile) {
  Folder a_root(fs::temp_directory_path()), b_root(fs::temp_directory_path()), shared(fs::temp_directory_path());
  DataDir a((a_root.path / "data").string(), shared.path.string()), b((b_root.path / "data").string(), shared.path.string());
  const std::string bytes(1 << 20, 'x');
  for (int round = 0; round < 20; ++round) {
    fs::remove_all(shared.path);
    fs::create_directories(shared.path);
    const std::string pa = upload(a, bytes), pb = upload(b, bytes);
    std::thread ta([&] { a.store_upload(pa, "bag"); }), tb([&] { b.store_upload(pb, "bag"); });
    ta.join();
    tb.join();
    EXPECT_EQ(files_in(shared.path), 1u) << round;
    EXPECT_EQ(contents(a.recording_path(sha256_hex(bytes), "bag")), bytes) << round;
  }
}

}  // namespace
}  // namespace mimic::server

#include "server/data/data_dir.hpp"

#include <fcntl.h>
#include <openssl/evp.h>
#include <sys/file.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace mimic::server {
namespace fs = std::filesystem;
namespace {

std::string to_hex(const unsigned char* d, unsigned n) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (unsigned i = 0; i < n; ++i) {
    out += digits[d[i] >> 4];
    out += digits[d[i] & 15];
  }
  return out;
}

struct Digest {
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx{EVP_MD_CTX_new(), EVP_MD_CTX_free};
  Digest() { EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr); }
  void update(const void* p, std::size_t n) { EVP_DigestUpdate(ctx.get(), p, n); }
  std::string hex() {
    unsigned char out[EVP_MAX_MD_SIZE];
    unsigned n = 0;
    EVP_DigestFinal_ex(ctx.get(), out, &n);
    return to_hex(out, n);
  }
};

}  // namespace

std::string sha256_hex(std::string_view data) {
  Digest d;
  d.update(data.data(), data.size());
  return d.hex();
}

std::string sha256_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  Digest d;
  std::vector<char> buf(1 << 20);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    d.update(buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  return d.hex();
}

DataDir::DataDir(std::string root, std::string recordings)
    : root_(std::move(root)), recordings_(recordings.empty() ? root_ + "/recordings" : std::move(recordings)) {
  fs::create_directories(root_ + "/uploads");
  fs::create_directories(ros_home());
  fs::create_directories(recordings_);
  const std::string lock = root_ + "/mimicd.lock";
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw std::runtime_error("cannot open " + lock + ": " + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw std::runtime_error("the data folder " + root_ + " is in use by another mimicd (" + lock + " is locked)");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(lock_fd_, 0) == 0 && ::write(lock_fd_, pid.data(), pid.size()) < 0) {
    // the pid is informational only
  }
  for (const auto& e : fs::directory_iterator(root_ + "/uploads")) {
    std::error_code ec;
    fs::remove(e.path(), ec);
    if (!ec) ++partial_removed_;
  }
  std::error_code ec;
  fs::remove_all(scratch_dir(), ec);
  fs::create_directories(scratch_dir());
}

DataDir::~DataDir() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the flock
}

std::string read_stored_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("the stored file " + path + " cannot be read");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::uint64_t DataDir::free_space() const {
  struct statvfs fs_info {};
  if (::statvfs(root_.c_str(), &fs_info) != 0) return std::numeric_limits<std::uint64_t>::max();  // unknown: let the write tell
  return static_cast<std::uint64_t>(fs_info.f_bavail) * fs_info.f_frsize;
}

std::string DataDir::new_upload_path() {
  static std::atomic<unsigned long> counter{0};
  thread_local std::mt19937_64 rng{std::random_device{}()};
  return root_ + "/uploads/" + std::to_string(::getpid()) + "-" + std::to_string(++counter) + "-" +
         std::to_string(rng()) + ".part";
}

std::string DataDir::recording_path(const std::string& sha256, const std::string& format) const {
  return recordings_ + "/" + sha256 + "." + format;
}

DataDir::Stored DataDir::store_upload(const std::string& upload, const std::string& format) {
  Stored s;
  s.sha256 = sha256_file(upload);
  s.size = static_cast<std::int64_t>(fs::file_size(upload));
  const std::string dest = recording_path(s.sha256, format);
  if (fs::exists(dest)) {
    fs::remove(upload);
    s.already_stored = true;
  } else {
    // fsync the data before it becomes visible under its final name.
    auto sync = [](const std::string& path) {
      const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
      if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
      }
    };
    sync(upload);
    std::error_code ec;
    fs::rename(upload, dest, ec);
    if (ec == std::errc::cross_device_link) {
      // Another file system (a shared recordings folder): a copy beside the final name, named
      // for this upload alone, then the same atomic rename.
      const std::string beside = dest + "." + fs::path(upload).filename().string() + ".tmp";
      fs::copy_file(upload, beside, fs::copy_options::overwrite_existing);
      sync(beside);
      fs::rename(beside, dest);
      fs::remove(upload);
    } else if (ec) {
      throw fs::filesystem_error("cannot store the recording", upload, dest, ec);
    }
  }
  return s;
}

}  // namespace mimic::server

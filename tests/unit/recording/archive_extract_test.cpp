// The archive unpacker's limits, on archives written with libarchive's own writer.
#include <archive.h>
#include <archive_entry.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "learn/recording/archive_extract.hpp"

namespace mimic::recording {
namespace {

namespace fs = std::filesystem;

std::string write_tar(const std::string& name, const std::vector<std::pair<std::string, std::string>>& files) {
  const std::string path = ::testing::TempDir() + "/" + name;
  archive* a = archive_write_new();
  archive_write_set_format_pax_restricted(a);
  archive_write_add_filter_gzip(a);
  archive_write_open_filename(a, path.c_str());
  for (const auto& [file, data] : files) {
    archive_entry* e = archive_entry_new();
    archive_entry_set_pathname(e, file.c_str());
    archive_entry_set_size(e, static_cast<la_int64_t>(data.size()));
    archive_entry_set_filetype(e, AE_IFREG);
    archive_entry_set_perm(e, 0644);
    archive_write_header(a, e);
    archive_write_data(a, data.data(), data.size());
    archive_entry_free(e);
  }
  archive_write_close(a);
  archive_write_free(a);
  return path;
}

std::string refusal(const std::string& archive, const ArchiveLimits& limits) {
  const std::string dest = ::testing::TempDir() + "/unpacked-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                           fs::path(archive).stem().string();
  fs::remove_all(dest);
  try {
    extract_archive(archive, dest, limits);
  } catch (const InputError& e) {
    EXPECT_FALSE(fs::exists(dest)) << "a refused archive leaves nothing behind";
    return e.what();
  }
  fs::remove_all(dest);
  return "";
}

TEST(ArchiveExtract, UnpacksFilesAndFolders) {
  const auto tar = write_tar("ok.tar.gz", {{"rec/color/000000.jpg", "abc"}, {"rec/intrinsic.json", "{}"}});
  EXPECT_TRUE(looks_like_archive(tar));
  const std::string dest = ::testing::TempDir() + "/unpacked-ok";
  fs::remove_all(dest);
  EXPECT_EQ(extract_archive(tar, dest), 2u);
  EXPECT_EQ(fs::file_size(dest + "/rec/color/000000.jpg"), 3u);
  fs::remove_all(dest);
}

TEST(ArchiveExtract, CapsEntriesEntrySizeAndTotalSize) {
  const std::string kb(600, 'x');
  const auto tar = write_tar("three.tar.gz", {{"a", kb}, {"b", kb}, {"c", kb}});
  ArchiveLimits entries;
  entries.max_entries = 2;
  EXPECT_NE(refusal(tar, entries).find("more than 2 entries"), std::string::npos);
  ArchiveLimits entry;
  entry.max_entry_bytes = 500;
  EXPECT_NE(refusal(tar, entry).find("larger than"), std::string::npos);
  ArchiveLimits total;
  total.max_total_bytes = 1000;  // the bytes are counted as they are decompressed
  EXPECT_NE(refusal(tar, total).find("in all"), std::string::npos);
  EXPECT_EQ(refusal(tar, {}), "");
}

TEST(ArchiveExtract, RefusesPathsOutsideTheFolder) {
  EXPECT_NE(refusal(write_tar("up.tar.gz", {{"a/../../x", "1"}}), {}).find("leaves the archive"), std::string::npos);
  EXPECT_NE(refusal(write_tar("abs.tar.gz", {{"/tmp/x", "1"}}), {}).find("absolute"), std::string::npos);
}

TEST(ArchiveExtract, StopsBeforeEatingIntoTheFreeSpaceKept) {
  // Issue 35, finding 5: unpacking ignored --min-free-space and filled the data folder's disk.
  const auto tar = write_tar("big.tar.gz", {{"a", std::string(3 << 20, '\0')}});
  ArchiveLimits keep;
  keep.keep_free_bytes = UINT64_MAX / 2;  // more than any disk has: the first check refuses
  EXPECT_NE(refusal(tar, keep).find("MiB free (--min-free-space)"), std::string::npos);
  keep.keep_free_bytes = 1;  // any disk with a byte left
  EXPECT_EQ(refusal(tar, keep), "");
}

TEST(ArchiveExtract, ANameClashIsNamedAsSuchNotAsAFullDisk) {
  const std::string why = refusal(write_tar("clash.tar.gz", {{"rec/color", "a file"}, {"rec/color/000000.png", "x"}}), {});
  EXPECT_NE(why.find("'rec/color/000000.png' clashes with another entry"), std::string::npos) << why;
  const std::string other_way = refusal(write_tar("clash2.tar.gz", {{"rec/color/000000.png", "x"}, {"rec/color", "a file"}}), {});
  EXPECT_NE(other_way.find("'rec/color' clashes with another entry"), std::string::npos) << other_way;
}

}  // namespace
}  // namespace mimic::recording

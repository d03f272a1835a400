// What a recording is, from its bytes: archives written by libarchive with each filter, a rosbag
// header, JSON, CSV text, binary junk and empty files; the media type and format of each.
#include <archive.h>
#include <archive_entry.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "learn/recording/recording_kind.hpp"

namespace mimic::recording {
namespace {

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "/kind-" + name; }

std::string write_file(const std::string& name, const std::string& bytes) {
  const std::string path = temp_path(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// One small file in an archive of `format` through `filter` (libarchive's writer).
std::string write_archive(const std::string& name, int (*format)(archive*), int (*filter)(archive*)) {
  const std::string path = temp_path(name);
  archive* a = archive_write_new();
  format(a);
  if (filter) filter(a);
  archive_write_open_filename(a, path.c_str());
  archive_entry* e = archive_entry_new();
  archive_entry_set_pathname(e, "color/000000.png");
  archive_entry_set_size(e, 3);
  archive_entry_set_filetype(e, AE_IFREG);
  archive_entry_set_perm(e, 0644);
  archive_write_header(a, e);
  archive_write_data(a, "abc", 3);
  archive_entry_free(e);
  archive_write_close(a);
  archive_write_free(a);
  return path;
}

TEST(RecordingKind, ArchivesByTheirBytesWhateverTheirName) {
  EXPECT_EQ(sniff_recording(write_archive("a.csv", archive_write_set_format_zip, nullptr)), RecordingKind::zip);
  EXPECT_EQ(sniff_recording(write_archive("b.json", archive_write_set_format_pax_restricted, nullptr)), RecordingKind::tar);
  EXPECT_EQ(sniff_recording(write_archive("c", archive_write_set_format_pax_restricted, archive_write_add_filter_gzip)),
            RecordingKind::gzip);
  EXPECT_EQ(sniff_recording(write_archive("d", archive_write_set_format_pax_restricted, archive_write_add_filter_xz)),
            RecordingKind::xz);
  EXPECT_EQ(sniff_recording(write_archive("e", archive_write_set_format_pax_restricted, archive_write_add_filter_zstd)),
            RecordingKind::zstd);
  for (RecordingKind k : {RecordingKind::zip, RecordingKind::tar, RecordingKind::gzip, RecordingKind::xz, RecordingKind::zstd})
    EXPECT_EQ(upload_format_of(k), "archive");
  EXPECT_EQ(media_type_of(RecordingKind::zip), "application/zip");
  EXPECT_EQ(media_type_of(RecordingKind::zstd), "application/zstd");
}

TEST(RecordingKind, BagsJsonAndCsv) {
  EXPECT_EQ(sniff_recording(write_file("r.bin", std::string("#ROSBAG V2.0\n") + std::string(8, '\0'))), RecordingKind::bag);
  EXPECT_EQ(upload_format_of(RecordingKind::bag), "bag");
  EXPECT_EQ(media_type_of(RecordingKind::bag), "application/x-rosbag");
  EXPECT_EQ(sniff_recording(write_file("t.txt", "\n  {\"kind\": \"hand_track\"}")), RecordingKind::json);
  EXPECT_EQ(sniff_recording(write_file("u.txt", "[1, 2]")), RecordingKind::json);
  EXPECT_EQ(sniff_recording(write_file("bom.json", "\xef\xbb\xbf{\"kind\": \"demonstration\"}")), RecordingKind::json);
  EXPECT_EQ(sniff_recording(write_file("v.bin", "# a demo\r\nt,x,y,z\r\n0,0.4,0,0.2\r\n")), RecordingKind::csv);
  EXPECT_EQ(sniff_recording(write_file("w.csv", "t,x\tnote \xc3\xa9\n")), RecordingKind::csv);  // UTF-8 is text
  EXPECT_EQ(media_type_of(RecordingKind::csv), "text/csv");
}

TEST(RecordingKind, FoldersJunkAndNothing) {
  const std::string dir = temp_path("folder");
  std::filesystem::create_directories(dir);
  EXPECT_EQ(sniff_recording(dir), RecordingKind::folder);
  EXPECT_EQ(sniff_recording(write_file("junk", std::string("\x89PNG\r\n\x1a\n\0\0", 10))), RecordingKind::unknown);
  EXPECT_EQ(sniff_recording(write_file("empty", "")), RecordingKind::unknown);
  EXPECT_EQ(sniff_recording(temp_path("missing")), RecordingKind::unknown);
  EXPECT_EQ(upload_format_of(RecordingKind::unknown), "");
  EXPECT_EQ(media_type_of(RecordingKind::folder), "");
  EXPECT_EQ(describe(RecordingKind::zip), "a zip archive");
}

}  // namespace
}  // namespace mimic::recording

// The .bag structure check (learn/recording/bag_structure.hpp) inside compressed chunks: the seed
// bag of the fuzzer with its chunk compressed (bz2, lz4) still reads, and a message record that
// lies about its length inside a compressed chunk (issue 35, finding 1: rosbag_storage read past
// its buffer and mimicd died) is refused before rosbag_storage sees it.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "core/error.hpp"
#include "learn/recording/bag_structure.hpp"
#include "learn/recording/realsense_bag.hpp"
#include "tests/support/bag_chunks.hpp"

namespace mimic::recording {
namespace {

namespace fs = std::filesystem;
using test::ChunkCompression;

std::string plain_bag() {
  std::ifstream in(std::string(MIMIC_BAG_SEEDS) + "/plain.bag", std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string written(const std::string& bytes, const std::string& name) {
  const std::string path = ::testing::TempDir() + "/" + std::to_string(::getpid()) + "-" + name + ".bag";
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::size_t frames_in(const std::string& path) {
  auto source = open_realsense_bag(path);
  RgbdFrame frame;
  std::size_t n = 0;
  while (source->next(frame)) ++n;
  return n;
}

std::string refusal(const std::string& path) {
  try {
    check_bag_structure(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class CompressedChunks : public ::testing::TestWithParam<ChunkCompression> {};

TEST_P(CompressedChunks, AreWalkedAndStillRead) {
  const std::string plain = written(plain_bag(), "plain");
  const auto packed = test::compress_chunks(plain_bag(), GetParam());
  ASSERT_TRUE(packed);
  ASSERT_LT(packed->size(), plain_bag().size());
  const std::string path = written(*packed, "packed");
  EXPECT_EQ(refusal(path), "");
  EXPECT_EQ(frames_in(path), frames_in(plain));
  EXPECT_GT(frames_in(path), 0u);
}

TEST_P(CompressedChunks, AMessageThatLiesAboutItsLengthIsRefused) {
  // The colour image's message record, at offset 21003 of the seed's chunk at byte 4117.
  const auto packed = test::compress_chunks(plain_bag(), GetParam(), [](std::string& records) {
    test::set_data_length(records, 21003, 0x7FFFFFF0);
  });
  ASSERT_TRUE(packed);
  const std::string path = written(*packed, "lying");
  const std::string why = refusal(path);
  EXPECT_NE(why.find("the record at offset 21003 of the chunk at byte 4117"), std::string::npos) << why;
  EXPECT_NE(why.find("past the end of its space"), std::string::npos) << why;
  EXPECT_THROW(open_realsense_bag(path), InputError);
}

TEST_P(CompressedChunks, AChunkThatDecompressesToOtherThanItsSizeIsRefused) {
  std::string bag = *test::compress_chunks(plain_bag(), GetParam());
  // The chunk's declared size ("size=" + 4 bytes in its header) one byte short of its records.
  const auto at = bag.find("size=", 4117);
  ASSERT_NE(at, std::string::npos);
  std::uint32_t size;
  std::memcpy(&size, bag.data() + at + 5, 4);
  --size;
  std::memcpy(bag.data() + at + 5, &size, 4);
  const std::string why = refusal(written(bag, "short"));
  EXPECT_NE(why.find("does not decompress to its declared"), std::string::npos) << why;
}

INSTANTIATE_TEST_SUITE_P(Bz2AndLz4, CompressedChunks, ::testing::Values(ChunkCompression::bz2, ChunkCompression::lz4),
                         [](const auto& p) { return std::string(p.param == ChunkCompression::bz2 ? "bz2" : "lz4"); });

}  // namespace
}  // namespace mimic::recording

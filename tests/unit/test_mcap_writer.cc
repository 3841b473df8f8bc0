// The MCAP writer against the specification (https://mcap.dev/spec): the file's layout byte
// by byte for the smallest file, chunking at the configured size with a message index per
// channel, the summary's chunk indexes and statistics, every CRC recomputed with zlib, zstd
// chunks that decompress to their records, and the refusals. (The ecosystem's own readers
// read our files in reference_mcap_read_by_foxglove_libraries.)
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>
#include <zstd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "quad/monitor/mcap_writer.h"

namespace fs = std::filesystem;
using quad::mcap::Compression;
using quad::mcap::Writer;
using quad::mcap::WriterOptions;

namespace {

// A little-endian integer of n bytes at `at`.
std::uint64_t le(const std::string& s, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = n - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(s.at(at + i));
  return v;
}

std::uint32_t crc(const std::string& s, std::size_t from, std::size_t to) {
  return static_cast<std::uint32_t>(
      ::crc32(0, reinterpret_cast<const Bytef*>(s.data() + from), static_cast<uInt>(to - from)));
}

struct Record {
  int op;
  std::size_t offset;  // of its opcode in the file (or in the chunk's records)
  std::string body;
};

// The records of bytes[from, to): <opcode><uint64 length><content>, ...
std::vector<Record> records(const std::string& b, std::size_t from, std::size_t to) {
  std::vector<Record> out;
  for (std::size_t at = from; at < to;) {
    const std::uint64_t n = le(b, at + 1, 8);
    out.push_back({static_cast<unsigned char>(b.at(at)), at, b.substr(at + 9, n)});
    at += 9 + n;
  }
  return out;
}

std::vector<int> ops(const std::vector<Record>& rs) {
  std::vector<int> v;
  for (const auto& r : rs) v.push_back(r.op);
  return v;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

const std::string kMagic("\x89MCAP0\r\n", 8);

class McapWriter : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("quad_mcap_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// The file's sections: records of the data section (from the Header to the Data End), of the
// summary and of the summary offsets, as the footer gives them.
struct Sections {
  std::vector<Record> data, summary, offsets;
  std::uint64_t summary_start, offsets_start;
};

Sections sections(const std::string& b) {
  EXPECT_EQ(b.substr(0, 8), kMagic);
  EXPECT_EQ(b.substr(b.size() - 8), kMagic);
  const std::size_t footer = b.size() - 8 - 29;  // 1 + 8 + 20 bytes
  EXPECT_EQ(b.at(footer), 0x02);
  Sections s;
  s.summary_start = le(b, footer + 9, 8);
  s.offsets_start = le(b, footer + 17, 8);
  s.data = records(b, 8, s.summary_start);
  s.summary = records(b, s.summary_start, s.offsets_start);
  s.offsets = records(b, s.offsets_start, footer);
  // The summary's CRC: from its first byte through the footer's summary_offset_start field.
  EXPECT_EQ(le(b, footer + 25, 4), crc(b, s.summary_start, footer + 25));
  // The Data End's CRC: every byte before it, the magic included.
  const Record& end = s.data.back();
  EXPECT_EQ(end.op, 0x0F);
  EXPECT_EQ(le(end.body, 0, 4), crc(b, 0, end.offset));
  return s;
}

}  // namespace

TEST_F(McapWriter, TheSmallestFileIsMagicHeaderDataEndStatisticsOffsetFooterMagic) {
  const fs::path p = dir_ / "empty.mcap";
  {
    Writer w(p, {Compression::None, 1024, "", "lib"});
    w.close();
  }
  const std::string b = slurp(p);
  // magic 8; Header 9 + (4 + 0) + (4 + 3); Data End 9 + 4; Statistics 9 + (8 + 2 + 4 + 4 + 4 +
  // 4 + 8 + 8 + 4); one Summary Offset 9 + (1 + 8 + 8); Footer 9 + 20; magic 8.
  EXPECT_EQ(b.size(), 8u + 20 + 13 + 55 + 26 + 29 + 8);
  const Sections s = sections(b);
  EXPECT_EQ(ops(s.data), (std::vector<int>{0x01, 0x0F}));
  EXPECT_EQ(le(s.data[0].body, 0, 4), 0u);     // profile ""
  EXPECT_EQ(s.data[0].body.substr(8), "lib");  // library
  EXPECT_EQ(s.summary_start, 8u + 20 + 13);
  EXPECT_EQ(ops(s.summary), (std::vector<int>{0x0B}));
  EXPECT_EQ(le(s.summary[0].body, 0, 8), 0u);  // no messages
  ASSERT_EQ(ops(s.offsets), (std::vector<int>{0x0E}));
  EXPECT_EQ(s.offsets[0].body.at(0), 0x0B);                 // the Statistics group,
  EXPECT_EQ(le(s.offsets[0].body, 1, 8), s.summary_start);  // where it starts,
  EXPECT_EQ(le(s.offsets[0].body, 9, 8), 55u);              // its length
}

TEST_F(McapWriter, MessagesFillChunksOfTheConfiguredSizeWithAnIndexPerChannel) {
  const fs::path p = dir_ / "chunks.mcap";
  {
    // Each message record: 9 + (2 + 4 + 8 + 8) + 10 payload bytes = 41; a chunk closes at
    // 200 bytes, after its 5th message (205): 12 messages make chunks of 5, 5 and 2.
    Writer w(p, {Compression::None, 200, "", "lib"});
    const auto schema = w.add_schema("quad_msgs::Truth", "omgidl", "module quad_msgs {};");
    EXPECT_EQ(w.add_channel(schema, "/vehicle_0/truth", "cdr", {{"vehicle_id", "0"}}), 1);
    EXPECT_EQ(w.add_channel(schema, "/vehicle_1/truth", "cdr", {{"vehicle_id", "1"}}), 2);
    const std::uint8_t payload[10] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
    for (std::uint64_t i = 0; i < 12; ++i)
      w.write(static_cast<std::uint16_t>(1 + i % 2), 1000 * i, 1000 * i + 7, payload, 10);
    w.close();
  }
  const std::string b = slurp(p);
  const Sections s = sections(b);
  const int H = 1, S = 3, C = 4, CH = 6, MI = 7, CI = 8, ST = 11, SO = 14, DE = 15;
  EXPECT_EQ(ops(s.data), (std::vector<int>{H, S, C, C, CH, MI, MI, CH, MI, MI, CH, MI, MI, DE}));
  EXPECT_EQ(ops(s.summary), (std::vector<int>{S, C, C, CI, CI, CI, ST}));
  EXPECT_EQ(ops(s.offsets), (std::vector<int>{SO, SO, SO, SO}));

  // The first chunk: messages at 0..4000 ns, 205 bytes of records, their CRC, no compression.
  const Record& chunk = s.data[4];
  EXPECT_EQ(le(chunk.body, 0, 8), 0u);
  EXPECT_EQ(le(chunk.body, 8, 8), 4000u);
  EXPECT_EQ(le(chunk.body, 16, 8), 205u);
  EXPECT_EQ(le(chunk.body, 28, 4), 0u);  // compression "": a zero-length string
  EXPECT_EQ(le(chunk.body, 32, 8), 205u);
  const std::string inner = chunk.body.substr(40);
  EXPECT_EQ(le(chunk.body, 24, 4), crc(inner, 0, inner.size()));
  const auto messages = records(inner, 0, inner.size());
  ASSERT_EQ(messages.size(), 5u);
  // Channels 1, 2, 1, 2, 1; each channel's sequence counts its own messages: 0, 0, 1, 1, 2.
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(messages[i].op, 0x05);
    EXPECT_EQ(le(messages[i].body, 0, 2), 1 + i % 2);
    EXPECT_EQ(le(messages[i].body, 2, 4), i / 2);
    EXPECT_EQ(le(messages[i].body, 6, 8), 1000 * i);       // log time
    EXPECT_EQ(le(messages[i].body, 14, 8), 1000 * i + 7);  // publish time
    EXPECT_EQ(messages[i].body.size(), 22u + 10);
  }
  // Channel 1's message index: (log time, offset in the records) of its three messages.
  const Record& index1 = s.data[5];
  EXPECT_EQ(le(index1.body, 0, 2), 1u);
  EXPECT_EQ(le(index1.body, 2, 4), 3u * 16);
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_EQ(le(index1.body, 6 + 16 * j, 8), 2000 * j);
    EXPECT_EQ(le(index1.body, 14 + 16 * j, 8), 82 * j);  // every other 41-byte record
  }
  // The chunk index of the first chunk points at it and at its two message indexes.
  const Record& ci = s.summary[3];
  EXPECT_EQ(le(ci.body, 16, 8), chunk.offset);
  EXPECT_EQ(le(ci.body, 24, 8), 9 + chunk.body.size());
  EXPECT_EQ(le(ci.body, 32, 4), 2u * 10);  // Map<uint16, uint64>: 2 entries
  EXPECT_EQ(le(ci.body, 36, 2), 1u);
  EXPECT_EQ(le(ci.body, 38, 8), s.data[5].offset);
  EXPECT_EQ(le(ci.body, 46, 2), 2u);
  EXPECT_EQ(le(ci.body, 48, 8), s.data[6].offset);
  EXPECT_EQ(le(ci.body, 56, 8), 9 + s.data[5].body.size() + 9 + s.data[6].body.size());
  // Statistics: 12 messages, 1 schema, 2 channels, 0 attachments, 0 metadata, 3 chunks, from 0
  // to 11 000 ns, 6 messages on each channel.
  const std::string& st = s.summary[6].body;
  EXPECT_EQ(le(st, 0, 8), 12u);
  EXPECT_EQ(le(st, 8, 2), 1u);
  EXPECT_EQ(le(st, 10, 4), 2u);
  EXPECT_EQ(le(st, 14, 4), 0u);
  EXPECT_EQ(le(st, 18, 4), 0u);
  EXPECT_EQ(le(st, 22, 4), 3u);
  EXPECT_EQ(le(st, 26, 8), 0u);
  EXPECT_EQ(le(st, 34, 8), 11000u);
  EXPECT_EQ(le(st, 42, 4), 2u * 10);
  EXPECT_EQ(le(st, 46, 2), 1u);
  EXPECT_EQ(le(st, 48, 8), 6u);
  EXPECT_EQ(le(st, 56, 2), 2u);
  EXPECT_EQ(le(st, 58, 8), 6u);
  // Each summary offset names its group's opcode, start and length.
  const int groups[] = {S, C, CI, ST};
  for (std::size_t g = 0; g < 4; ++g) EXPECT_EQ(s.offsets[g].body.at(0), groups[g]);
  EXPECT_EQ(le(s.offsets[1].body, 1, 8), s.summary[1].offset);
  EXPECT_EQ(le(s.offsets[1].body, 9, 8), s.summary[3].offset - s.summary[1].offset);
}

TEST_F(McapWriter, ZstdChunksDecompressToRecordsWithTheirCrc) {
  const fs::path p = dir_ / "zstd.mcap";
  std::vector<std::uint8_t> payload(300);
  for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<std::uint8_t>(i % 7);
  {
    Writer w(p, {Compression::Zstd, 1 << 20, "", "lib"});
    const auto ch = w.add_channel(0, "/raw", "x-bytes");
    for (std::uint64_t i = 0; i < 100; ++i) w.write(ch, i, i, payload.data(), payload.size());
    w.add_metadata("run", {{"mode", "test"}});
    w.close();
  }
  const std::string b = slurp(p);
  const Sections s = sections(b);
  // Header, Channel, the Metadata (written when added), the Chunk (when closed), its index.
  ASSERT_EQ(ops(s.data), (std::vector<int>{0x01, 0x04, 0x0C, 0x06, 0x07, 0x0F}));
  const Record& chunk = s.data[3];
  EXPECT_EQ(chunk.body.substr(28, 8), std::string("\x04\0\0\0zstd", 8));
  const std::uint64_t size = le(chunk.body, 16, 8), packed = le(chunk.body, 36, 8);
  EXPECT_EQ(size, 100u * (9 + 22 + 300));
  EXPECT_LT(packed, size / 10);  // a repetitive payload compresses
  std::string inner(size, '\0');
  ASSERT_EQ(ZSTD_decompress(inner.data(), size, chunk.body.data() + 44, packed), size);
  EXPECT_EQ(le(chunk.body, 24, 4), crc(inner, 0, inner.size()));
  EXPECT_EQ(records(inner, 0, inner.size()).size(), 100u);
  // The metadata record's index in the summary points at it.
  EXPECT_EQ(ops(s.summary), (std::vector<int>{0x04, 0x08, 0x0D, 0x0B}));
  EXPECT_EQ(le(s.summary[2].body, 0, 8), s.data[2].offset);
}

TEST_F(McapWriter, AWriterDestroyedUnclosedFinishesItsFile) {
  const fs::path p = dir_ / "unclosed.mcap";
  {
    Writer w(p, {Compression::None, 1 << 20, "", "lib"});
    const std::uint8_t x = 42;
    w.write(w.add_channel(0, "/x", "x-bytes"), 5, 5, &x, 1);
  }
  const Sections s = sections(slurp(p));
  EXPECT_EQ(le(s.summary.back().body, 0, 8), 1u);  // the statistics count its message
}

TEST_F(McapWriter, RefusesUnknownIdsASymlinkAndReportsAFullDisk) {
  Writer w(dir_ / "ids.mcap", {});
  const std::uint8_t x = 0;
  EXPECT_THROW(w.add_channel(1, "/x", "cdr"), std::invalid_argument);  // no schema 1 yet
  EXPECT_THROW(w.write(1, 0, 0, &x, 1), std::invalid_argument);        // no channel 1 yet
  EXPECT_THROW(quad::mcap::compression_of("gzip"), std::invalid_argument);

  const fs::path target = dir_ / "target", link = dir_ / "link.mcap";
  std::ofstream(target) << "keep";
  fs::create_symlink(target, link);
  try {
    Writer refused(link, {});
    FAIL() << "a symlink was followed";
  } catch (const quad::RecordingWriteError& e) {
    EXPECT_NE(std::string(e.what()).find(link.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(target), "keep");
  // /dev/full takes nothing: the magic and header fail at once, naming the file.
  try {
    Writer full("/dev/full", {});
    FAIL() << "a write to /dev/full succeeded";
  } catch (const quad::RecordingWriteError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
  }
}

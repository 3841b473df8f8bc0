// The MCAP reader (quad/monitor/mcap_reader.h): what the writer wrote comes back, message for
// message, with every compression; a file whose writer was killed reads to its last whole
// chunk and says that it stops early; damage is refused naming the file and the byte.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "quad/monitor/mcap_reader.h"
#include "quad/monitor/mcap_writer.h"

namespace fs = std::filesystem;
using quad::mcap::Compression;
using quad::mcap::Reader;
using quad::mcap::ReadError;
using quad::mcap::Writer;
using quad::mcap::WriterOptions;

namespace {

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".mcap");
}

struct Got {
  std::string topic;
  std::uint32_t sequence;
  std::uint64_t log_time, publish_time;
  std::string data;
};

std::vector<Got> read_all(Reader& r, quad::mcap::ReadResult* result = nullptr) {
  std::vector<Got> out;
  const auto res = r.read([&](const quad::mcap::Message& m) {
    out.push_back({m.channel->topic, m.sequence, m.log_time, m.publish_time,
                   std::string(reinterpret_cast<const char*>(m.data), m.size)});
  });
  if (result) *result = res;
  return out;
}

// Message i of the test files: on channel a (even i) or b (odd i), 40 to 139 bytes.
std::string payload(int i) {
  return std::string(static_cast<std::size_t>(40 + i % 100), 'a' + i % 26);
}

// Writes n messages into `path` with chunks of about 1 KiB; `flush_after`: the writer's
// flush() after that many (the file is copied then into `snapshot`, as a reader would see
// it while the writer still runs).
void write_file(const fs::path& path, Compression c, int n, int flush_after = -1,
                const fs::path& snapshot = {}) {
  Writer w(path, WriterOptions{c, 1024, "", "test"});
  const auto schema = w.add_schema("quad_msgs::Truth", "omgidl", "module quad_msgs {};");
  const auto a = w.add_channel(schema, "/vehicle_0/truth", "cdr", {{"vehicle_id", "0"}});
  const auto b = w.add_channel(0, "/events", "json");
  w.add_metadata("run", {{"mode", "lockstep"}});
  for (int i = 0; i < n; ++i) {
    const std::string p = payload(i);
    w.write(i % 2 ? b : a, static_cast<std::uint64_t>(i) * 1000, static_cast<std::uint64_t>(i),
            reinterpret_cast<const std::uint8_t*>(p.data()), p.size());
    if (i + 1 == flush_after) {
      w.flush();
      fs::copy_file(path, snapshot, fs::copy_options::overwrite_existing);
    }
  }
  w.close();
}

std::string file_bytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(McapReader, EveryMessageComesBackWithEachCompression) {
  for (Compression c : {Compression::None, Compression::Zstd, Compression::Lz4}) {
    const fs::path f = temp_file("reader_roundtrip");
    write_file(f, c, 500);
    Reader r(f);
    quad::mcap::ReadResult res;
    const auto got = read_all(r, &res);
    EXPECT_TRUE(res.finished);
    EXPECT_EQ(res.whole_bytes, fs::file_size(f));
    EXPECT_EQ(res.messages, 500u);
    EXPECT_GT(res.chunks, 10u);  // 500 messages of ~90 bytes in chunks of 1 KiB
    ASSERT_EQ(got.size(), 500u);
    for (int i = 0; i < 500; ++i) {
      const auto& m = got[static_cast<std::size_t>(i)];
      EXPECT_EQ(m.topic, i % 2 ? "/events" : "/vehicle_0/truth");
      EXPECT_EQ(m.sequence, static_cast<std::uint32_t>(i / 2));  // per channel, from 0
      EXPECT_EQ(m.log_time, static_cast<std::uint64_t>(i) * 1000);
      EXPECT_EQ(m.publish_time, static_cast<std::uint64_t>(i));
      EXPECT_EQ(m.data, payload(i));
    }
    EXPECT_EQ(r.library(), "test");
    ASSERT_EQ(r.schemas().size(), 1u);
    EXPECT_EQ(r.schemas().begin()->second.name, "quad_msgs::Truth");
    EXPECT_EQ(r.channels().at(1).metadata.at("vehicle_id"), "0");
    EXPECT_EQ(r.channels().at(2).schema_id, 0);
    ASSERT_EQ(r.metadata().size(), 1u);
    EXPECT_EQ(r.metadata()[0].second.at("mode"), "lockstep");
    fs::remove(f);
  }
}

TEST(McapReader, AFileWhoseWriterWasKilledReadsToItsLastWholeChunk) {
  // The snapshot after flush() at message 300 is what a SIGKILL then leaves: whole chunks, no
  // summary, no footer. A cut in the middle of a chunk loses that chunk only.
  const fs::path f = temp_file("reader_full"), snap = temp_file("reader_snapshot");
  write_file(f, Compression::None, 500, 300, snap);  // chunks of ~1 KiB as they are
  Reader r(snap);
  quad::mcap::ReadResult res;
  const auto got = read_all(r, &res);
  EXPECT_FALSE(res.finished);
  EXPECT_EQ(got.size(), 300u);
  EXPECT_EQ(res.whole_bytes, fs::file_size(snap));
  EXPECT_EQ(got.back().data, payload(299));

  const auto size = fs::file_size(snap);
  // Past the last chunk's message indexes (2 of about 110 bytes) into its records.
  fs::resize_file(snap, size - 600);
  Reader cut(snap);
  const auto got_cut = read_all(cut, &res);
  EXPECT_FALSE(res.finished);
  EXPECT_LT(got_cut.size(), 300u);
  EXPECT_GT(got_cut.size(), 270u);  // one chunk of about 11 messages lost
  EXPECT_LT(res.whole_bytes, size - 600);
  fs::remove(f);
  fs::remove(snap);
}

TEST(McapReader, DamageIsRefusedNamingTheFileAndTheByte) {
  const fs::path f = temp_file("reader_damage");
  write_file(f, Compression::None, 100);
  // A byte inside the first chunk's records: its CRC-32 no longer matches.
  std::string bytes = file_bytes(f);
  const auto at = bytes.find(payload(10));
  ASSERT_NE(at, std::string::npos);
  bytes[at] ^= 0x20;
  std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes;
  Reader r(f);
  try {
    read_all(r);
    FAIL() << "a damaged chunk was read";
  } catch (const ReadError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(f.string() + ": at byte "), std::string::npos) << what;
    EXPECT_NE(what.find("CRC-32"), std::string::npos) << what;
  }
  std::ofstream(f, std::ios::binary | std::ios::trunc) << "step,t\n0,0\n";
  EXPECT_THROW(Reader{f}, ReadError);
  try {
    Reader bad(f);
  } catch (const ReadError& e) {
    EXPECT_NE(std::string(e.what()).find("not an MCAP file"), std::string::npos) << e.what();
  }
  fs::remove(f);
}

// A finished file with any one byte changed is refused, naming the byte, or reads the same:
// never fewer messages as if its writer had been killed (a flipped length once read as a torn
// last record), never a footer taken on trust (a flipped summary offset once passed).
TEST(McapReader, AnyOneFlippedByteOfAFinishedFileIsNamedOrHarmless) {
  const fs::path f = temp_file("reader_flips"), g = temp_file("reader_flipped");
  write_file(f, Compression::None, 30);
  std::string bytes = file_bytes(f);
  Reader whole(f);
  const auto want = read_all(whole);
  ASSERT_EQ(want.size(), 30u);
  long refused = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::string b = bytes;
    b[i] = static_cast<char>(b[i] ^ 0x01);
    std::ofstream(g, std::ios::binary | std::ios::trunc) << b;
    try {
      Reader r(g);
      quad::mcap::ReadResult res;
      const auto got = read_all(r, &res);
      ASSERT_TRUE(res.finished) << "byte " << i << ": read as a file that stops early";
      ASSERT_EQ(got.size(), want.size()) << "byte " << i;
      for (std::size_t k = 0; k < got.size(); ++k) {
        ASSERT_EQ(got[k].data, want[k].data) << "byte " << i << ", message " << k;
        ASSERT_EQ(got[k].log_time, want[k].log_time) << "byte " << i << ", message " << k;
      }
    } catch (const ReadError& e) {
      ++refused;
      ASSERT_NE(std::string(e.what()).find(g.string() + ": at byte "), std::string::npos)
          << "byte " << i << ": " << e.what();
    }
  }
  // Every byte of our files is covered by a CRC, the magic or a length: all are refused.
  EXPECT_EQ(refused, static_cast<long>(bytes.size()));
  fs::remove(f);
  fs::remove(g);
}

// A file cut anywhere (a copy that stopped) reads as one that stops early, up to its last
// whole record, never as damaged: only a file that ends with the magic claims to be whole.
TEST(McapReader, AFileCutAnywhereStopsEarlyWithItsWholeRecords) {
  const fs::path f = temp_file("reader_cuts"), g = temp_file("reader_cut");
  write_file(f, Compression::None, 30);
  const auto size = fs::file_size(f);
  for (std::uintmax_t cut = 40; cut + 8 < size; cut += 7) {  // after the Header
    fs::copy_file(f, g, fs::copy_options::overwrite_existing);
    fs::resize_file(g, cut);
    Reader r(g);
    quad::mcap::ReadResult res;
    read_all(r, &res);
    EXPECT_FALSE(res.finished) << cut;
    EXPECT_LE(res.whole_bytes, cut) << cut;
  }
  fs::remove(f);
  fs::remove(g);
}

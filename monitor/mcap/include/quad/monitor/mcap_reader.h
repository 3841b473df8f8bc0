// Reading an MCAP file (https://mcap.dev/spec) front to back: the records of its data section
// in file order, each chunk decompressed (zstd, lz4 or none) and checked against its CRC-32.
// No index is needed, so a file its writer never finished (a killed recorder: whole chunks, no
// summary, no footer; mcap_writer.h, "Durability") reads up to its last whole record, and the
// result says so. Reads what our writer writes and any conforming file's schemas, channels,
// messages and metadata; other records are skipped, as the specification asks.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "quad/monitor/mcap_writer.h"  // Metadata

namespace quad::mcap {

// A file that is not MCAP or is damaged: the message names the path and the byte offset.
class ReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Schema {
  std::uint16_t id = 0;
  std::string name, encoding, data;
};

struct Channel {
  std::uint16_t id = 0, schema_id = 0;  // schema 0: none
  std::string topic, message_encoding;
  Metadata metadata;
};

struct Message {
  const Channel* channel = nullptr;  // the channel record that came before it
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0, publish_time = 0;  // [ns]
  const std::uint8_t* data = nullptr;            // valid during the callback only
  std::size_t size = 0;
};

struct ReadResult {
  std::uint64_t messages = 0, chunks = 0;
  // The footer and the closing magic were reached. False: the file stops early (its writer
  // was killed, or it was cut); everything up to `whole_bytes` was read.
  bool finished = false;
  std::uint64_t whole_bytes = 0;
};

class Reader {
 public:
  // Opens `path` and checks the magic and the Header; ReadError naming the path otherwise.
  explicit Reader(const std::filesystem::path& path);

  // Reads the file: `on_message` for every message, in file order. Throws ReadError naming
  // the path and offset for a damaged record (a bad CRC, a chunk that does not decompress, a
  // message on a channel never declared), never for a file that merely stops early.
  ReadResult read(const std::function<void(const Message&)>& on_message);
  // The same, one top-level record at a time (a chunk: all its messages): false once the file
  // is read through (or stops early); result() then says how. Throws as read() does.
  bool next(const std::function<void(const Message&)>& on_message);
  const ReadResult& result() const { return result_; }

  const std::map<std::uint16_t, Schema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }
  // The Metadata records, in file order: (name, pairs).
  const std::vector<std::pair<std::string, Metadata>>& metadata() const { return metadata_; }
  const std::string& profile() const { return profile_; }
  const std::string& library() const { return library_; }

 private:
  // The records of a decompressed chunk that starts at file offset `at`.
  void chunk_records(const std::string& records, std::uint64_t at,
                     const std::function<void(const Message&)>& on_message, ReadResult& r);
  // A record of the data section or of a chunk; returns false for a Footer.
  bool record(std::uint8_t op, const std::string& content, std::uint64_t at,
              const std::function<void(const Message&)>& on_message, ReadResult& r);
  [[noreturn]] void fail(std::uint64_t offset, const std::string& what) const;

  std::filesystem::path path_;
  std::ifstream in_;
  std::uint64_t size_ = 0;      // of the file when opened
  std::uint64_t offset_ = 0;    // of the next record
  std::uint32_t data_crc_ = 0;  // CRC-32 of the bytes before the next record
  // The file ends with the MCAP magic: it claims to be whole, so a record that runs past its
  // end is damage, not a writer killed mid-record.
  bool closed_ = false;
  bool after_data_end_ = false, done_ = false;
  ReadResult result_;
  std::string content_;              // the record being read
  std::uint64_t summary_start_ = 0;  // offset of the first record after Data End; 0: none yet
  std::uint32_t summary_crc_ = 0;    // CRC-32 of the summary section's bytes read so far
  std::string profile_, library_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::vector<std::pair<std::string, Metadata>> metadata_;
};

}  // namespace quad::mcap

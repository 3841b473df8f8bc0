// An MCAP file writer (the container of Foxglove, PlotJuggler and rosbag2; format version 0,
// https://mcap.dev/spec), written from the specification: what our recordings need, no more.
//
// Layout of a finished file:
//   magic, Header,
//   data section: Schema and Channel records as they are added, then per full chunk a Chunk
//     (Message records, compressed) followed by one Message Index per channel in it, Metadata
//     records as they are added, Data End (the CRC-32 of every byte before it, magic included);
//   summary section, grouped by opcode: the Schemas, the Channels, a Chunk Index per chunk, a
//     Metadata Index per metadata record, one Statistics;
//   summary offset section: one Summary Offset per group;
//   Footer (where the summary and its offsets start, the CRC-32 of the summary through the
//     footer's own offset field), magic.
// So readers can seek (through the chunk indexes) and check every chunk (its uncompressed
// CRC-32), the data section and the summary.
//
// Durability: a chunk and its message indexes reach the file in one write(2), so a process
// killed between writes leaves a file of whole records that stops after a chunk (no summary,
// no footer): a streaming reader reads every whole chunk of it. A failed write (a full disk)
// throws RecordingWriteError naming the path at once.
//
// Integers little-endian; times in nanoseconds (the recording chooses the epoch: simulation
// time or the wall clock, docs/operations.md "Recordings").
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "quad/monitor/recording.h"  // RecordingWriteError

namespace quad::mcap {

enum class Compression { None, Zstd, Lz4 };

// "", "zstd", "lz4": the names the specification gives the compressions.
const char* compression_name(Compression c);
// The compression of a command-line word: "zstd", "lz4" or "none"; std::invalid_argument
// naming the word otherwise.
Compression compression_of(const std::string& word);

struct WriterOptions {
  Compression compression = Compression::Zstd;  // zstd level 1: fast enough for real time
  // A chunk is closed and written once its uncompressed records reach this many bytes.
  std::size_t chunk_bytes = 1024 * 1024;
  std::string profile;  // the Header's profile: "" (none of the well-known ones)
  std::string library;  // the Header's library: the writer's name and version
};

using Metadata = std::map<std::string, std::string>;

class Writer {
 public:
  // Creates `path` (truncating it; a symlink in the way is refused) and writes the magic and
  // the Header. Throws RecordingWriteError naming the path when it cannot.
  Writer(const std::filesystem::path& path, WriterOptions options);
  // Finishes the file if close() was not called (errors then are swallowed: call close()).
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // A schema: its name (e.g. "quad_msgs::Truth"), encoding (e.g. "omgidl") and text. Returns
  // its id (1, 2, ...).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string& data);
  // A channel on `topic` of schema `schema_id` (0: none), its messages in `message_encoding`
  // (e.g. "cdr"). Returns its id (1, 2, ...). Throws std::invalid_argument for an unknown
  // schema.
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding, const Metadata& metadata = {});
  // A message on channel `channel_id`; its sequence number is the channel's count so far.
  // Throws std::invalid_argument for an unknown channel, RecordingWriteError when a chunk
  // that filled up cannot be written.
  void write(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
             const std::uint8_t* data, std::size_t size);
  // A named set of key-value pairs (e.g. the run's scenario and mode), in the data section.
  void add_metadata(const std::string& name, const Metadata& metadata);
  // Writes the open chunk now (a reader of the unfinished file then sees its messages).
  void flush();
  // Writes the open chunk, the Data End, the summary and the footer, syncs and closes. Throws
  // RecordingWriteError naming the path on a write error. A second call does nothing.
  void close();

  const std::filesystem::path& path() const { return path_; }
  std::uint64_t messages() const { return message_count_; }
  // Bytes of records in the open chunk (0: none open).
  std::size_t open_chunk_bytes() const { return chunk_.size(); }

 private:
  struct ChannelInfo {
    std::uint64_t count = 0;  // messages so far: the next sequence number
  };
  struct ChunkMessage {
    std::uint64_t log_time, offset;
  };
  void emit(const std::string& bytes);  // to the file, counted in the data section's CRC
  void write_raw(const std::string& bytes);
  void write_chunk();

  std::filesystem::path path_;
  WriterOptions options_;
  int fd_ = -1;
  bool closed_ = false;
  std::uint64_t offset_ = 0;    // bytes in the file
  std::uint32_t data_crc_ = 0;  // CRC-32 of them (the data section: all before Data End)
  std::vector<std::string> schema_records_, channel_records_, chunk_indexes_, metadata_indexes_;
  std::vector<ChannelInfo> channels_;  // index: id - 1
  // The open chunk: its uncompressed records, time span and each channel's message offsets.
  std::string chunk_;
  std::uint64_t chunk_start_time_ = 0, chunk_end_time_ = 0;
  std::vector<std::vector<ChunkMessage>> chunk_messages_;  // index: channel id - 1
  struct Packer;
  std::unique_ptr<Packer> packer_;  // compression context and buffers, kept (mcap_writer.cc)
  // Statistics.
  std::uint64_t message_count_ = 0, start_time_ = 0, end_time_ = 0;
  std::uint32_t chunk_count_ = 0;
};

}  // namespace quad::mcap

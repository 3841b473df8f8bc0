#include "quad/monitor/mcap_writer.h"

#include <fcntl.h>
#include <lz4frame.h>
#include <unistd.h>
#include <zlib.h>
#include <zstd.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <utility>

#include "mcap_format.h"
#include "quad/monitor/recording.h"

namespace quad::mcap {
namespace {

// Little-endian serialisation of the specification's field types.
class Fields {
 public:
  Fields& u8(std::uint8_t v) { return le(v, 1); }
  Fields& u16(std::uint16_t v) { return le(v, 2); }
  Fields& u32(std::uint32_t v) { return le(v, 4); }
  Fields& u64(std::uint64_t v) { return le(v, 8); }
  Fields& bytes(const void* p, std::size_t n) {
    b_.append(static_cast<const char*>(p), n);
    return *this;
  }
  Fields& bytes(const std::string& s) { return bytes(s.data(), s.size()); }
  // String and uint32-prefixed Bytes: a uint32 byte length, then the bytes.
  Fields& str(const std::string& s) { return u32(length32(s.size())).bytes(s); }
  // Map<string, string>: a uint32 byte length, then key, value, key, value, ...
  Fields& map(const Metadata& m) {
    Fields e;
    for (const auto& [k, v] : m) e.str(k).str(v);
    return str(e.b_);
  }
  const std::string& data() const { return b_; }

  static std::uint32_t length32(std::size_t n) {
    if (n > 0xFFFFFFFFu) throw std::length_error("MCAP field longer than 4 GiB");
    return static_cast<std::uint32_t>(n);
  }

 private:
  Fields& le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) b_.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
    return *this;
  }
  std::string b_;
};

// <opcode><uint64 content length><content>.
std::string record(Op op, const Fields& content) {
  Fields r;
  r.u8(op).u64(content.data().size()).bytes(content.data());
  return r.data();
}

std::uint32_t crc32_of(std::uint32_t crc, const std::string& s) {
  return static_cast<std::uint32_t>(
      ::crc32(crc, reinterpret_cast<const Bytef*>(s.data()), static_cast<uInt>(s.size())));
}

}  // namespace

// What a chunk is packed with, kept from one chunk to the next: zstd's context (made per call,
// its tables were allocated and cleared for every chunk) and the buffers (each allocation of a
// chunk's size is a fresh mapping, its pages faulted in again).
struct Writer::Packer {
  ZSTD_CCtx* zstd = nullptr;
  std::unique_ptr<char[]> packed;
  std::size_t capacity = 0;
  std::string out;  // the chunk record and its message indexes, as written

  ~Packer() { ZSTD_freeCCtx(zstd); }
  // `in` compressed with `c` (the bytes stay valid until the next call).
  std::pair<const char*, std::size_t> pack(Compression c, const std::string& in) {
    if (c == Compression::None) return {in.data(), in.size()};
    LZ4F_preferences_t prefs{};
    prefs.frameInfo.contentSize = in.size();
    const std::size_t bound = c == Compression::Zstd ? ZSTD_compressBound(in.size())
                                                     : LZ4F_compressFrameBound(in.size(), &prefs);
    if (bound > capacity) {
      packed = std::make_unique<char[]>(bound);
      capacity = bound;
    }
    if (c == Compression::Zstd) {
      if (!zstd && !(zstd = ZSTD_createCCtx())) throw std::runtime_error("zstd: no context");
      const std::size_t n =
          ZSTD_compressCCtx(zstd, packed.get(), capacity, in.data(), in.size(), 1);
      if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
      return {packed.get(), n};
    }
    const std::size_t n = LZ4F_compressFrame(packed.get(), capacity, in.data(), in.size(), &prefs);
    if (LZ4F_isError(n)) throw std::runtime_error(std::string("lz4: ") + LZ4F_getErrorName(n));
    return {packed.get(), n};
  }
};

const char* compression_name(Compression c) {
  switch (c) {
    case Compression::Zstd:
      return "zstd";
    case Compression::Lz4:
      return "lz4";
    case Compression::None:
      break;
  }
  return "";
}

Compression compression_of(const std::string& word) {
  if (word == "zstd") return Compression::Zstd;
  if (word == "lz4") return Compression::Lz4;
  if (word == "none") return Compression::None;
  throw std::invalid_argument("unknown MCAP compression '" + word + "' (zstd, lz4 or none)");
}

Writer::Writer(const std::filesystem::path& path, WriterOptions options)
    : path_(path), options_(std::move(options)), packer_(std::make_unique<Packer>()) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw RecordingWriteError(path_.string() + ": cannot create: " + std::strerror(errno));
  Fields header;
  header.str(options_.profile).str(options_.library);
  try {
    emit(std::string(kMagic, kMagicSize) + record(kHeader, header));
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
}

Writer::~Writer() {
  try {
    close();
  } catch (const std::exception&) {  // close() reports it; a destructor cannot
  }
  if (fd_ >= 0) ::close(fd_);
}

void Writer::write_raw(const std::string& bytes) {
  if (const int err = write_all(fd_, bytes))
    throw RecordingWriteError(path_.string() + ": cannot write: " + std::strerror(err));
  offset_ += bytes.size();
}

void Writer::emit(const std::string& bytes) {
  write_raw(bytes);
  data_crc_ = crc32_of(data_crc_, bytes);
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding,
                                 const std::string& data) {
  if (schema_records_.size() >= 0xFFFF) throw std::length_error("MCAP: too many schemas");
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);
  Fields f;
  f.u16(id).str(name).str(encoding).str(data);
  schema_records_.push_back(record(kSchema, f));
  emit(schema_records_.back());
  return id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic,
                                  const std::string& message_encoding, const Metadata& metadata) {
  if (schema_id > schema_records_.size())
    throw std::invalid_argument("MCAP: channel '" + topic + "' of unknown schema " +
                                std::to_string(schema_id));
  if (channels_.size() >= 0xFFFF) throw std::length_error("MCAP: too many channels");
  const auto id = static_cast<std::uint16_t>(channels_.size() + 1);
  Fields f;
  f.u16(id).u16(schema_id).str(topic).str(message_encoding).map(metadata);
  channel_records_.push_back(record(kChannel, f));
  channels_.emplace_back();
  chunk_messages_.emplace_back();
  emit(channel_records_.back());
  return id;
}

void Writer::write(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
                   const std::uint8_t* data, std::size_t size) {
  if (channel_id == 0 || channel_id > channels_.size())
    throw std::invalid_argument("MCAP: message on unknown channel " + std::to_string(channel_id));
  ChannelInfo& ch = channels_[channel_id - 1];
  if (chunk_.empty()) chunk_start_time_ = chunk_end_time_ = log_time;
  chunk_start_time_ = std::min(chunk_start_time_, log_time);
  chunk_end_time_ = std::max(chunk_end_time_, log_time);
  chunk_messages_[channel_id - 1].push_back({log_time, chunk_.size()});
  // The Message record, straight into the chunk (the recorder's hot path: no copies).
  const auto le = [this](std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) chunk_.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
  };
  le(kMessage, 1);
  le(2 + 4 + 8 + 8 + size, 8);
  le(channel_id, 2);
  le(ch.count, 4);  // the sequence: the low 32 bits of the channel's count
  le(log_time, 8);
  le(publish_time, 8);
  chunk_.append(reinterpret_cast<const char*>(data), size);
  ++ch.count;
  if (message_count_ == 0) start_time_ = end_time_ = log_time;
  start_time_ = std::min(start_time_, log_time);
  end_time_ = std::max(end_time_, log_time);
  ++message_count_;
  if (chunk_.size() >= options_.chunk_bytes) write_chunk();
}

void Writer::write_chunk() {
  if (chunk_.empty()) return;
  const auto [packed, packed_size] = packer_->pack(options_.compression, chunk_);
  Fields c;  // the Chunk record's fields before its records
  c.u64(chunk_start_time_).u64(chunk_end_time_).u64(chunk_.size()).u32(crc32_of(0, chunk_));
  c.str(compression_name(options_.compression)).u64(packed_size);
  const std::uint64_t chunk_bytes = 1 + 8 + c.data().size() + packed_size;
  // The message indexes follow the chunk, one per channel, in channel order.
  std::string indexes;
  Fields offsets;  // Map<uint16, uint64>: channel id -> its message index's file offset
  for (std::size_t i = 0; i < chunk_messages_.size(); ++i) {
    std::vector<ChunkMessage>& messages = chunk_messages_[i];
    if (messages.empty()) continue;
    const auto channel = static_cast<std::uint16_t>(i + 1);
    offsets.u16(channel).u64(offset_ + chunk_bytes + indexes.size());
    Fields entries;
    for (const ChunkMessage& m : messages) entries.u64(m.log_time).u64(m.offset);
    Fields index;
    index.u16(channel).str(entries.data());
    indexes += record(kMessageIndex, index);
    messages.clear();  // its capacity kept for the next chunk
  }
  Fields ci;
  ci.u64(chunk_start_time_).u64(chunk_end_time_).u64(offset_).u64(chunk_bytes);
  ci.str(offsets.data()).u64(indexes.size());
  ci.str(compression_name(options_.compression)).u64(packed_size).u64(chunk_.size());
  // One write: a kill leaves the chunk whole or absent.
  Fields head;
  head.u8(kChunk).u64(c.data().size() + packed_size);
  std::string& out = packer_->out;
  out.assign(head.data());
  out.append(c.data()).append(packed, packed_size).append(indexes);
  emit(out);
  chunk_indexes_.push_back(record(kChunkIndex, ci));
  ++chunk_count_;
  chunk_.clear();
}

void Writer::add_metadata(const std::string& name, const Metadata& metadata) {
  Fields f;
  f.str(name).map(metadata);
  const std::string r = record(kMetadata, f);
  Fields index;
  index.u64(offset_).u64(r.size()).str(name);
  emit(r);
  metadata_indexes_.push_back(record(kMetadataIndex, index));
}

void Writer::flush() { write_chunk(); }

void Writer::close() {
  if (closed_ || fd_ < 0) return;
  closed_ = true;  // one attempt: after a failed write the file stays as it is
  write_chunk();
  Fields end;
  end.u32(data_crc_);
  write_raw(record(kDataEnd, end));

  Fields stats;
  stats.u64(message_count_).u16(static_cast<std::uint16_t>(schema_records_.size()));
  stats.u32(static_cast<std::uint32_t>(channels_.size())).u32(0);  // attachments: none
  stats.u32(static_cast<std::uint32_t>(metadata_indexes_.size())).u32(chunk_count_);
  stats.u64(start_time_).u64(end_time_);
  Fields counts;
  for (std::size_t i = 0; i < channels_.size(); ++i)
    counts.u16(static_cast<std::uint16_t>(i + 1)).u64(channels_[i].count);
  stats.str(counts.data());
  const std::vector<std::string> statistics{record(kStatistics, stats)};

  // The summary, grouped by opcode, and a Summary Offset per group.
  const std::uint64_t summary_start = offset_;
  std::string summary, group_offsets;
  const std::pair<Op, const std::vector<std::string>*> groups[] = {
      {kSchema, &schema_records_},
      {kChannel, &channel_records_},
      {kChunkIndex, &chunk_indexes_},
      {kMetadataIndex, &metadata_indexes_},
      {kStatistics, &statistics}};
  for (const auto& [op, records] : groups) {
    if (records->empty()) continue;
    const std::uint64_t start = summary_start + summary.size();
    for (const std::string& r : *records) summary += r;
    Fields so;
    so.u8(op).u64(start).u64(summary_start + summary.size() - start);
    group_offsets += record(kSummaryOffset, so);
  }
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  Fields footer_prefix;
  footer_prefix.u8(kFooter).u64(20).u64(summary_start).u64(summary_offset_start);
  const std::uint32_t crc =
      crc32_of(crc32_of(crc32_of(0, summary), group_offsets), footer_prefix.data());
  Fields tail;
  tail.bytes(footer_prefix.data()).u32(crc).bytes(kMagic, kMagicSize);
  write_raw(summary + group_offsets + tail.data());
  if (::fsync(fd_) != 0 && errno != EINVAL)
    throw RecordingWriteError(path_.string() + ": cannot sync: " + std::strerror(errno));
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0)
    throw RecordingWriteError(path_.string() + ": cannot close: " + std::strerror(errno));
}

}  // namespace quad::mcap

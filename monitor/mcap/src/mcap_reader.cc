#include "quad/monitor/mcap_reader.h"

#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <cstring>
#include <memory>

#include "mcap_format.h"

namespace quad::mcap {
namespace {

// A chunk larger than this uncompressed is taken for damage, not allocated.
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{1} << 32;

// Little-endian fields of one record's content; `fail` is called on reading past its end.
class Cursor {
 public:
  Cursor(const std::string& b, std::function<void(const std::string&)> fail)
      : p_(reinterpret_cast<const std::uint8_t*>(b.data())), n_(b.size()), fail_(std::move(fail)) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::string str() { return bytes(u32()); }
  std::string bytes(std::uint64_t n) {
    need(n);
    std::string s(reinterpret_cast<const char*>(p_ + at_), n);
    at_ += n;
    return s;
  }
  Metadata map() {
    const std::string pairs = str();
    Cursor c(pairs, fail_);
    Metadata m;
    while (!c.done()) {
      std::string k = c.str();
      m[std::move(k)] = c.str();
    }
    return m;
  }
  const std::uint8_t* here() const { return p_ + at_; }
  std::size_t left() const { return n_ - at_; }
  bool done() const { return at_ == n_; }

 private:
  void need(std::uint64_t n) {
    if (n > n_ - at_) fail_("a field runs past the end of its record");
  }
  std::uint64_t le(int n) {
    need(static_cast<std::uint64_t>(n));
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= std::uint64_t{p_[at_ + i]} << (8 * i);
    at_ += static_cast<std::size_t>(n);
    return v;
  }
  const std::uint8_t* p_;
  std::size_t n_, at_ = 0;
  std::function<void(const std::string&)> fail_;
};

std::uint32_t crc32_of(std::uint32_t crc, const void* p, std::size_t n) {
  return static_cast<std::uint32_t>(
      ::crc32(crc, static_cast<const Bytef*>(p), static_cast<uInt>(n)));
}

// The chunk's records from its compressed bytes; on failure `why` says what went wrong.
std::string decompress(const std::string& compression, const std::string& packed,
                       std::uint64_t size, std::string& why) {
  std::string out;
  if (compression.empty()) {
    if (packed.size() != size) why = "an uncompressed chunk's size differs from its records'";
    return packed;
  }
  out.resize(size);
  if (compression == "zstd") {
    const std::size_t n = ZSTD_decompress(out.data(), out.size(), packed.data(), packed.size());
    if (ZSTD_isError(n))
      why = std::string("zstd: ") + ZSTD_getErrorName(n);
    else if (n != size)
      why = "zstd gave " + std::to_string(n) + " bytes, the chunk says " + std::to_string(size);
    return out;
  }
  if (compression == "lz4") {
    LZ4F_dctx* raw = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&raw, LZ4F_VERSION))) {
      why = "lz4: no decompression context";
      return out;
    }
    std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> ctx(
        raw, &LZ4F_freeDecompressionContext);
    std::size_t in_at = 0, out_at = 0, r = 1;
    while (r != 0 && in_at < packed.size() && out_at <= out.size()) {
      std::size_t in_n = packed.size() - in_at, out_n = out.size() - out_at;
      r = LZ4F_decompress(ctx.get(), out.data() + out_at, &out_n, packed.data() + in_at, &in_n,
                          nullptr);
      if (LZ4F_isError(r)) {
        why = std::string("lz4: ") + LZ4F_getErrorName(r);
        return out;
      }
      in_at += in_n;
      out_at += out_n;
      if (in_n == 0 && out_n == 0) break;
    }
    if (r != 0 || out_at != size)
      why = "lz4 gave " + std::to_string(out_at) + " bytes, the chunk says " + std::to_string(size);
    return out;
  }
  why = "unknown compression '" + compression + "'";
  return out;
}

}  // namespace

Reader::Reader(const std::filesystem::path& path) : path_(path) {
  std::error_code ec;
  size_ = std::filesystem::file_size(path_, ec);
  if (ec) throw ReadError(path_.string() + ": " + ec.message());
  in_.open(path_, std::ios::binary);
  if (!in_) throw ReadError(path_.string() + ": cannot open it");
  char magic[kMagicSize];
  if (!in_.read(magic, kMagicSize) || std::memcmp(magic, kMagic, kMagicSize) != 0)
    fail(0, "not an MCAP file (no MCAP magic at its start)");
  data_crc_ = crc32_of(0, magic, kMagicSize);
  offset_ = kMagicSize;
  unsigned char head[9];
  if (!in_.read(reinterpret_cast<char*>(head), 9) || head[0] != kHeader)
    fail(offset_, "no Header record after the magic");
  std::uint64_t len = 0;
  for (int i = 0; i < 8; ++i) len |= std::uint64_t{head[1 + i]} << (8 * i);
  if (len > size_ - offset_ - 9) fail(offset_, "the Header runs past the end of the file");
  std::string content(len, '\0');
  in_.read(content.data(), static_cast<std::streamsize>(len));
  Cursor c(content, [&](const std::string& what) { fail(offset_, "Header: " + what); });
  profile_ = c.str();
  library_ = c.str();
  data_crc_ = crc32_of(crc32_of(data_crc_, head, 9), content.data(), content.size());
  offset_ += 9 + len;
  if (size_ >= offset_ + kMagicSize) {
    char tail[kMagicSize];
    in_.seekg(static_cast<std::streamoff>(size_ - kMagicSize));
    closed_ = in_.read(tail, kMagicSize) && std::memcmp(tail, kMagic, kMagicSize) == 0;
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(offset_));
  }
}

void Reader::fail(std::uint64_t offset, const std::string& what) const {
  throw ReadError(path_.string() + ": at byte " + std::to_string(offset) + ": " + what);
}

ReadResult Reader::read(const std::function<void(const Message&)>& on_message) {
  while (next(on_message)) {
  }
  return result_;
}

bool Reader::next(const std::function<void(const Message&)>& on_message) {
  if (done_) return false;
  ReadResult& r = result_;
  r.whole_bytes = offset_;
  // A file that ends with the magic is whole: stopping early in it is damage (a cut or a
  // flipped length), named at its byte; one without is a killed writer's, read to its end.
  const auto stops = [&](const char* what) {
    done_ = true;
    if (closed_)
      fail(offset_, std::string(what) + ", in a file that ends with the MCAP magic: it is damaged");
    return false;
  };
  unsigned char head[9];
  if (size_ - offset_ < 9 || !in_.read(reinterpret_cast<char*>(head), 9))
    return stops("no whole record here");
  std::uint64_t len = 0;
  for (int i = 0; i < 8; ++i) len |= std::uint64_t{head[1 + i]} << (8 * i);
  if (len > size_ - offset_ - 9)  // a torn last record
    return stops(("a record of " + std::to_string(len) + " bytes runs past the end").c_str());
  content_.resize(len);
  if (!in_.read(content_.data(), static_cast<std::streamsize>(len))) {
    done_ = true;
    return false;
  }
  const std::string& content = content_;
  const std::uint64_t at = offset_;
  if (after_data_end_ && head[0] != kFooter) {
    if (summary_start_ == 0) summary_start_ = at;
    summary_crc_ = crc32_of(crc32_of(summary_crc_, head, 9), content.data(), content.size());
  }
  if (head[0] == kFooter) {
    // summary_start, summary_offset_start, and the CRC-32 of the summary section through
    // the footer's first two fields (the spec's Footer).
    Cursor f(content, [&](const std::string& what) { fail(at, "Footer: " + what); });
    const std::uint64_t summary_start = f.u64();
    f.u64();
    const std::uint32_t want = f.u32();
    if (summary_start != summary_start_)
      fail(at, "the footer puts the summary at byte " + std::to_string(summary_start) +
                   ", but it starts at byte " + std::to_string(summary_start_));
    const std::uint32_t got = crc32_of(crc32_of(summary_crc_, head, 9), content.data(), 16);
    if (want != 0 && want != got) fail(at, "the summary section does not match its CRC-32");
  }
  if (head[0] == kDataEnd) {
    after_data_end_ = true;
    Cursor c(content, [&](const std::string& what) { fail(at, "Data End: " + what); });
    const std::uint32_t want = c.u32();
    if (want != 0 && want != data_crc_)
      fail(at, "the data section's CRC-32 does not match its Data End record");
  }
  data_crc_ = crc32_of(crc32_of(data_crc_, head, 9), content.data(), content.size());
  offset_ += 9 + len;
  r.whole_bytes = offset_;
  if (!record(head[0], content, at, on_message, r)) {  // the Footer, then the magic again
    done_ = true;
    char magic[kMagicSize];
    if (!in_.read(magic, kMagicSize) || std::memcmp(magic, kMagic, kMagicSize) != 0)
      fail(offset_, "no MCAP magic after the footer");
    offset_ += kMagicSize;
    r.whole_bytes = offset_;
    r.finished = true;
    return false;
  }
  return true;
}

bool Reader::record(std::uint8_t op, const std::string& content, std::uint64_t at,
                    const std::function<void(const Message&)>& on_message, ReadResult& r) {
  Cursor c(content, [&](const std::string& what) { fail(at, what); });
  switch (op) {
    case kFooter:
      return false;
    case kSchema: {
      Schema s;
      s.id = c.u16();
      s.name = c.str();
      s.encoding = c.str();
      s.data = c.str();
      schemas_[s.id] = std::move(s);
      break;
    }
    case kChannel: {
      Channel ch;
      ch.id = c.u16();
      ch.schema_id = c.u16();
      ch.topic = c.str();
      ch.message_encoding = c.str();
      ch.metadata = c.map();
      if (ch.schema_id != 0 && !schemas_.count(ch.schema_id))
        fail(at, "channel '" + ch.topic + "' names schema " + std::to_string(ch.schema_id) +
                     ", which no Schema record declared before it");
      channels_[ch.id] = std::move(ch);
      break;
    }
    case kMessage: {
      Message m;
      const std::uint16_t id = c.u16();
      const auto ch = channels_.find(id);
      if (ch == channels_.end())
        fail(at, "a message on channel " + std::to_string(id) +
                     ", which no Channel record declared before it");
      m.channel = &ch->second;
      m.sequence = c.u32();
      m.log_time = c.u64();
      m.publish_time = c.u64();
      m.data = c.here();
      m.size = c.left();
      ++r.messages;
      on_message(m);
      break;
    }
    case kChunk: {
      c.u64();  // message start and end time
      c.u64();
      const std::uint64_t size = c.u64();
      const std::uint32_t crc = c.u32();
      const std::string compression = c.str();
      const std::string packed = c.bytes(c.u64());
      if (size > kMaxChunkBytes) fail(at, "a chunk of " + std::to_string(size) + " bytes");
      std::string why;
      const std::string records = decompress(compression, packed, size, why);
      if (!why.empty()) fail(at, "chunk: " + why);
      if (crc != 0 && crc32_of(0, records.data(), records.size()) != crc)
        fail(at, "a chunk's records do not match its CRC-32");
      ++r.chunks;
      chunk_records(records, at, on_message, r);
      break;
    }
    case kMetadata: {
      std::string name = c.str();
      metadata_.emplace_back(std::move(name), c.map());
      break;
    }
    default:  // indexes, statistics, attachments, summary offsets, Data End: not needed
      break;
  }
  return true;
}

void Reader::chunk_records(const std::string& records, std::uint64_t at,
                           const std::function<void(const Message&)>& on_message, ReadResult& r) {
  Cursor c(records, [&](const std::string& what) { fail(at, "inside a chunk: " + what); });
  while (!c.done()) {
    const std::uint8_t op = c.u8();
    const std::string content = c.bytes(c.u64());
    if (op == kSchema || op == kChannel || op == kMessage)
      record(op, content, at, on_message, r);
    else
      fail(at, "inside a chunk: a record of opcode " + std::to_string(op) +
                   " (only Schema, Channel and Message belong there)");
  }
}

}  // namespace quad::mcap

// What the MCAP writer and reader share of the specification (https://mcap.dev/spec): the
// opcodes of its records and the magic at both ends of a file.
#pragma once

#include <cstddef>
#include <cstdint>

namespace quad::mcap {

// Opcodes of the specification's records.
enum Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

inline constexpr char kMagic[] = "\x89MCAP0\r\n";  // 8 bytes
inline constexpr std::size_t kMagicSize = 8;

}  // namespace quad::mcap

// The binary frames the Foxglove server sends, byte for byte: the protocol's message data and
// time frames (foxglove.websocket.v1, foxglove/ws-protocol's docs/spec.md, "Binary
// messages"; little-endian) and the WebSocket header of a final, unmasked binary frame
// (RFC 6455, section 5.2), with which one prepared frame goes to every client that has the
// same subscription id for a channel instead of being framed once per client.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace quad::monitor::frames {

// Message data: opcode 0x01, the subscription id (u32), the log time [ns] (u64); the
// payload follows.
std::string message_prefix(std::uint32_t subscription, std::uint64_t log_time_ns);
// Time: opcode 0x02, the time [ns] (u64).
std::string time_frame(std::uint64_t ns);
// FIN and opcode 2 (0x82), then the payload length: 7 bits up to 125, else 126 and 16 bits,
// else 127 and 64 bits (network order); no mask (server to client).
std::string binary_frame_header(std::size_t payload_bytes);

}  // namespace quad::monitor::frames

#include "frames.h"

namespace quad::monitor::frames {

namespace {

void put_le(std::string& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

}  // namespace

std::string message_prefix(std::uint32_t subscription, std::uint64_t log_time_ns) {
  std::string out(1, '\x01');
  put_le(out, subscription, 4);
  put_le(out, log_time_ns, 8);
  return out;
}

std::string time_frame(std::uint64_t ns) {
  std::string out(1, '\x02');
  put_le(out, ns, 8);
  return out;
}

std::string binary_frame_header(std::size_t n) {
  std::string out(1, '\x82');
  int bytes = 0;  // of the extended length
  if (n <= 125) {
    out.push_back(static_cast<char>(n));
  } else if (n <= 0xffff) {
    out.push_back(static_cast<char>(126));
    bytes = 2;
  } else {
    out.push_back(static_cast<char>(127));
    bytes = 8;
  }
  for (int i = bytes - 1; i >= 0; --i)
    out.push_back(static_cast<char>((static_cast<std::uint64_t>(n) >> (8 * i)) & 0xff));
  return out;
}

}  // namespace quad::monitor::frames

// The Foxglove server's binary frames, byte for byte (monitor/foxglove/src/frames.h): the
// protocol's message data and time frames (little-endian) and the WebSocket header of an
// unmasked final binary frame at each of RFC 6455's three length encodings and their edges.
#include <gtest/gtest.h>

#include "frames.h"

namespace quad::monitor::frames {
namespace {

std::string bytes(std::initializer_list<int> b) {
  std::string s;
  for (int x : b) s.push_back(static_cast<char>(x));
  return s;
}

TEST(FoxgloveFrames, AMessagePrefixIsOpcodeOneSubscriptionAndLogTimeLittleEndian) {
  EXPECT_EQ(message_prefix(0x01020304u, 0x1122334455667788ull),
            bytes({0x01, 0x04, 0x03, 0x02, 0x01, 0x88, 0x77, 0x66, 0x55, 0x44, 0x33, 0x22, 0x11}));
}

TEST(FoxgloveFrames, ATimeFrameIsOpcodeTwoAndTheTime) {
  // 1.5 s = 1 500 000 000 ns = 0x59682F00
  EXPECT_EQ(time_frame(1'500'000'000ull), bytes({0x02, 0x00, 0x2f, 0x68, 0x59, 0, 0, 0, 0}));
}

TEST(FoxgloveFrames, TheLengthTakesSevenSixteenOrSixtyFourBits) {
  EXPECT_EQ(binary_frame_header(0), bytes({0x82, 0}));
  EXPECT_EQ(binary_frame_header(125), bytes({0x82, 125}));
  EXPECT_EQ(binary_frame_header(126), bytes({0x82, 126, 0x00, 0x7e}));
  EXPECT_EQ(binary_frame_header(65535), bytes({0x82, 126, 0xff, 0xff}));
  EXPECT_EQ(binary_frame_header(65536), bytes({0x82, 127, 0, 0, 0, 0, 0, 1, 0, 0}));
}

}  // namespace
}  // namespace quad::monitor::frames

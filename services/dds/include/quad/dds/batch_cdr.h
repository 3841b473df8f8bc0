// A record feed's batches with the bytes they came in, and each of their samples' CDR as its
// writer would have sent it alone: what the recorder writes to run.mcap, so that it does not
// serialize again what DDS delivered serialized (at 256 vehicles that was 31 % of its CPU).
//
// KeepCdr<PubSub> is PubSub (a fastddsgen type support of a *Batch type) whose samples are
// WithCdr<Batch>: the batch, deserialized as usual, and the payload's bytes (encapsulation
// header, then XCDR1). A reader created with it hands out Batch& that are WithCdr<Batch>.
//
// sample_cdr() cuts one sample out of those bytes. In XCDR1 alignment counts from the start of
// the body (after the 4-byte header); a batch's samples follow its key (writer_id, group) and
// the sequence's length, the first at offset 12, each at the offset the one before ended (a
// multiple of 4: every member is 4 or 8 bytes). Every sample type starts with vehicle_id
// (4 bytes) and then SampleHeader (8-byte aligned); alone, a sample starts at 0, so its
// header is at 8 after 4 bytes of padding. At an offset of 0 mod 8 in the batch the sample's
// bytes are those; at 4 mod 8 its header follows vehicle_id at once, and the message alone
// has the 4 bytes of padding more. From the header on both are at the same alignment (mod 8),
// so nothing else differs. The padding is written as zeros (Fast CDR leaves it as the buffer
// had it).
// Header-only: Fast CDR and the generated types.
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace quad::dds {

template <typename Batch>
struct WithCdr : Batch {
  std::vector<std::uint8_t> cdr;  // the payload it was deserialized from
};

template <typename PubSub>
class KeepCdr : public PubSub {
 public:
  using Batch = typename PubSub::type;
  void* createData() override { return static_cast<Batch*>(new WithCdr<Batch>()); }
  void deleteData(void* data) override { delete of(data); }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    of(data)->cdr.assign(payload->data, payload->data + payload->length);
    return PubSub::deserialize(payload, data);
  }

 private:
  static WithCdr<Batch>* of(void* data) {
    return static_cast<WithCdr<Batch>*>(static_cast<Batch*>(data));
  }
};

// Walks a batch's samples through its payload `cdr` (deserialized into `samples`): for each,
// sample(i, out) sets `out` to the sample's message alone (header and body). False for a
// payload that is not what the walk expects (big-endian, a length or a size that does not
// match): the caller then serializes the sample itself.
template <typename Msg>
class BatchCdr {
 public:
  BatchCdr(const std::vector<std::uint8_t>& cdr, const std::vector<Msg>& samples)
      : cdr_(cdr), samples_(samples) {
    // Little-endian CDR (encapsulation 0x0001), the key and the sequence's length.
    ok_ = cdr_.size() >= kHeader + kFirst && cdr_[0] == 0 && cdr_[1] == 1 &&
          read_u32(kHeader + kFirst - 4) == samples_.size();
  }
  bool sample(std::size_t i, std::vector<std::uint8_t>& out) {
    if (!ok_ || i != next_ || i >= samples_.size()) return fail();
    const Msg& m = samples_[i];
    const std::size_t size = Msg::getCdrSerializedSize(m, offset_);  // from offset_, aligned
    const std::size_t alone = Msg::getCdrSerializedSize(m, 0);
    const std::size_t at = kHeader + offset_;
    if (at + size > cdr_.size() || size < 8) return fail();
    const bool shifted = offset_ % 8 == 4;
    if (alone != (shifted ? size + 4 : size)) return fail();
    out.resize(kHeader + alone);
    std::memcpy(out.data(), cdr_.data(), kHeader);           // the encapsulation
    std::memcpy(out.data() + kHeader, cdr_.data() + at, 4);  // vehicle_id
    std::memset(out.data() + kHeader + 4, 0, 4);             // the padding before the header
    const std::size_t rest = shifted ? 4 : 8;                // the header's offset in the batch
    std::memcpy(out.data() + kHeader + 8, cdr_.data() + at + rest, size - rest);
    offset_ += size;
    ++next_;
    return true;
  }

 private:
  static constexpr std::size_t kHeader = 4;  // the encapsulation
  static constexpr std::size_t kFirst = 12;  // the first sample's offset in the body
  bool fail() { return ok_ = false; }
  std::uint32_t read_u32(std::size_t at) const {
    return static_cast<std::uint32_t>(cdr_[at]) | static_cast<std::uint32_t>(cdr_[at + 1]) << 8 |
           static_cast<std::uint32_t>(cdr_[at + 2]) << 16 |
           static_cast<std::uint32_t>(cdr_[at + 3]) << 24;
  }
  const std::vector<std::uint8_t>& cdr_;
  const std::vector<Msg>& samples_;
  std::size_t offset_ = kFirst;  // the next sample's offset in the body
  std::size_t next_ = 0;
  bool ok_ = false;
};

}  // namespace quad::dds

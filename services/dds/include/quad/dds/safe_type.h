// The generated type supports (fastddsgen 2.x) catch only NotEnoughMemoryException when they
// decode a sample: any other Fast CDR error, e.g. a payload with an unknown encapsulation
// (found by fuzzing: "Unexpected CDR type received in Cdr::read_encapsulation"), escapes the
// reader's take() and ends the process. SafeType<T> decodes like T and answers false, as for
// a short payload, instead.
#pragma once

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

namespace quad::dds {

template <typename PubSubType>
class SafeType : public PubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return PubSubType::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
  }
};

}  // namespace quad::dds

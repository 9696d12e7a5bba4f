#pragma once
/// A generated type's DDS support whose deserialize never throws: the code fastddsgen 2.x
/// generates lets a malformed sample's BadParamException (a bad encapsulation, for one) escape
/// from DataReader::take into the reader's caller. Anyone who can reach a topic could then end
/// the server with one packet. Here such a sample is refused (false): Fast DDS drops it.
#include <exception>

#include <fastdds/rtps/common/SerializedPayload.h>

namespace velos::transport {

template <typename PubSubType>
class GuardedType : public PubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return PubSubType::deserialize(payload, data);
    } catch (const std::exception&) {
      return false;
    }
  }
};

}  // namespace velos::transport

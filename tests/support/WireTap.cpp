#include "tests/support/WireTap.hpp"

#include <algorithm>

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>

namespace velos::test {

namespace rtps = eprosima::fastdds::rtps;

namespace {

struct TapDescriptor : rtps::ChainingTransportDescriptor {
  TapDescriptor(std::shared_ptr<rtps::TransportDescriptorInterface> low, WireTap* tap)
      : ChainingTransportDescriptor(std::move(low)), tap(tap) {}
  rtps::TransportInterface* create_transport() const override;
  WireTap* tap;
};

class TapTransport : public rtps::ChainingTransport {
 public:
  explicit TapTransport(const TapDescriptor& d) : ChainingTransport(d), descriptor_(d) {}
  rtps::TransportDescriptorInterface* get_configuration() override { return &descriptor_; }
  bool send(eprosima::fastrtps::rtps::SenderResource* low, const eprosima::fastrtps::rtps::octet* buffer, uint32_t size,
            eprosima::fastrtps::rtps::LocatorsIterator* begin, eprosima::fastrtps::rtps::LocatorsIterator* end,
            const std::chrono::steady_clock::time_point& timeout) override {
    descriptor_.tap->add(buffer, size);
    return low->send(buffer, size, begin, end, timeout);
  }
  void receive(rtps::TransportReceiverInterface* next, const eprosima::fastrtps::rtps::octet* buffer, uint32_t size,
               const eprosima::fastrtps::rtps::Locator_t& local, const eprosima::fastrtps::rtps::Locator_t& remote) override {
    descriptor_.tap->add(buffer, size);
    next->OnDataReceived(buffer, size, local, remote);
  }

 private:
  TapDescriptor descriptor_;
};

rtps::TransportInterface* TapDescriptor::create_transport() const { return new TapTransport(*this); }

}  // namespace

transport::TransportWrapper WireTap::wrapper() {
  return [this](std::shared_ptr<rtps::TransportDescriptorInterface> udp) -> std::shared_ptr<rtps::TransportDescriptorInterface> {
    return std::make_shared<TapDescriptor>(std::move(udp), this);
  };
}

void WireTap::add(const std::uint8_t* data, std::uint32_t size) {
  std::lock_guard lock(mutex_);
  bytes_.insert(bytes_.end(), data, data + size);
  ++messages_;
}

std::vector<std::uint8_t> WireTap::bytes() const {
  std::lock_guard lock(mutex_);
  return bytes_;
}

std::size_t WireTap::messages() const {
  std::lock_guard lock(mutex_);
  return messages_;
}

bool WireTap::contains(std::string_view pattern) const {
  std::lock_guard lock(mutex_);
  const auto* p = reinterpret_cast<const std::uint8_t*>(pattern.data());
  return std::search(bytes_.begin(), bytes_.end(), p, p + pattern.size()) != bytes_.end();
}

}  // namespace velos::test

#pragma once
/// A DDS domain participant restricted to this host (or a client of a Discovery Server), and typed
/// endpoints on it. RAII: endpoints are deleted before the participant that made them (declare them
/// after it).
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/TransportDescriptorInterface.h>

#include "idl/transport/GuardedType.hpp"
#include "idl/transport/Topics.hpp"

namespace velos::transport {

/// Both transports keep all traffic on this machine.
enum class Transport {
  /// Data over shared memory, discovery over UDPv4 on 127.0.0.1 (the default, and what tests use).
  /// Shared-memory discovery is not used: under many clients joining and leaving at once, Fast DDS
  /// 2.9's sometimes never completed (docs/soak.md).
  SharedMemory,
  Localhost,  ///< UDPv4 on 127.0.0.1 only, no multicast
};

/// "shm" or "udp-localhost"; false if neither.
bool parse_transport(std::string_view name, Transport& out);

/// Where a Fast DDS Discovery Server listens: a UDPv4 unicast address and port.
struct DiscoveryServerAddress {
  std::array<std::uint8_t, 4> ip{};  ///< e.g. {192, 168, 1, 10}
  std::uint16_t port{0};             ///< UDP port, 1..65535 (`fastdds discovery` uses 11811)
};

/// Parses "HOST:PORT": HOST a dotted IPv4 unicast address (first octet 1..223, no leading zeros,
/// no host names), PORT 1..65535, e.g. "192.168.1.10:11811". False if malformed, and then `why`
/// (if given) says what is wrong, for a command line's error message.
bool parse_discovery_server(std::string_view text, DiscoveryServerAddress& out,
                            std::string* why = nullptr);

/// The files of DDS Security (PKI-DH authentication, permissions, AES-GCM): one person's
/// invitation (idl/transport/Invitation.hpp reads them from a folder). Absolute paths.
struct SecurityFiles {
  std::filesystem::path ca;           ///< the session's CA: identities and permissions
  std::filesystem::path certificate;  ///< this participant's certificate, signed by `ca`
  std::filesystem::path private_key;
  std::filesystem::path governance;   ///< signed by `ca`
  std::filesystem::path permissions;  ///< signed by `ca`
  std::filesystem::path crl;          ///< revoked certificates; empty: none
};

/// Wraps the UDPv4 transport a participant would use (tests read the bytes on the wire with it).
using TransportWrapper = std::function<std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface>(
    std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface>)>;

/// How many participants of one domain on one host a server announces itself to (their ids 0..63).
inline constexpr std::uint32_t kEveryParticipant = 64;
/// After how long without a word from it a participant is forgotten by its peers (s). Short for a
/// server; long for the rest, because each lease check is a chance for Fast DDS 2.9 to abort on
/// a participant that left at that moment (docs/soak.md): fewer checks, fewer chances.
inline constexpr int kServerLease = 3;
inline constexpr int kClientLease = 30;

struct ParticipantOptions {
  std::uint32_t domain{0};  ///< DDS domain id, 0..232; sessions on one host use distinct ids
  Transport transport{Transport::SharedMemory};
  std::string name{"velos"};
  /// A DDS partition for every endpoint: sessions on one domain (or behind one Discovery Server,
  /// where domains do not keep them apart) are kept apart by it. Empty: the default partition.
  std::string partition;
  /// A Discovery Server, "HOST:PORT" (see parse_discovery_server). Empty: the environment
  /// variable ROS_DISCOVERY_SERVER if set (same format), else off (host-only discovery). When
  /// on, the participant is a client of the server with id 0 (the one `fastdds discovery -i 0`
  /// starts) and discovers peers only through it: no multicast, no other initial peers. The domain
  /// id then no longer separates sessions (one server per session). `transport` is ignored:
  /// discovery and data go over UDPv4, on 127.0.0.1 alone if HOST is 127.0.0.1, else on every
  /// interface of this host (no whitelist: that is what lets sessions span hosts). Malformed: the
  /// constructor throws std::invalid_argument. docs/discovery-server.md has the commands and ports.
  std::string discovery_server;
  /// DDS Security on: only participants with a certificate of the same CA are discovered, each
  /// may publish only what its permissions grant, and everything is encrypted. The participant's
  /// announced name is then "velos", whatever `name` says: announcements travel in clear.
  std::optional<SecurityFiles> security;
  /// A session's server (velos-server). It announces itself to the first kEveryParticipant
  /// participant ids of the domain on this host, not Fast DDS's first 5, so that it is found
  /// whatever id it got (a gateway or clients started before it take the low ones); clients keep 5:
  /// they need only the server, and each one they announce to answers. And it announces a lease of
  /// kServerLease, so that its clients forget a killed server soon (a resumed one is not kept
  /// waiting behind it), where every other participant announces kClientLease (docs/soak.md).
  /// The lease's part also holds with a Discovery Server; the announcements' does not apply there.
  bool session_server{false};
  /// Tests only: applied to the UDPv4 descriptor (udp-localhost or a Discovery Server).
  TransportWrapper wrap_udp;
};

class Participant {
 public:
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// The topic `name` of type `PubSubType` (registered on first use).
  template <typename PubSubType>
  eprosima::fastdds::dds::Topic* topic(const std::string& name) {
    eprosima::fastdds::dds::TypeSupport type(new GuardedType<PubSubType>());
    return topic_of(name, type);
  }

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }
  /// DDS Security is on.
  [[nodiscard]] bool secure() const { return secure_; }
  /// Remote participants whose authentication failed so far (secure participants only).
  [[nodiscard]] int refused_participants() const;
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }

 private:
  eprosima::fastdds::dds::Topic* topic_of(const std::string& name,
                                          eprosima::fastdds::dds::TypeSupport type);

  class SecurityListener;
  bool secure_{false};
  std::unique_ptr<SecurityListener> listener_;
  eprosima::fastdds::dds::DomainParticipant* participant_{nullptr};
  eprosima::fastdds::dds::Publisher* publisher_{nullptr};
  eprosima::fastdds::dds::Subscriber* subscriber_{nullptr};
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

/// Polls `done()` every millisecond until it holds or `timeout` passes; true if it held.
template <typename Done>
bool wait_until(Done&& done, std::chrono::milliseconds timeout);

/// A typed data writer. write() reports failure instead of dropping silently.
template <typename PubSubType>
class Writer {
 public:
  using Data = typename PubSubType::type;
  Writer(Participant& p, const std::string& topic, const eprosima::fastdds::dds::DataWriterQos& qos)
      : participant_(p) {
    writer_ = p.publisher()->create_datawriter(p.topic<PubSubType>(topic), qos);
    if (!writer_) throw std::runtime_error("DDS: cannot create a writer on topic " + topic);
  }
  Writer(Participant& p, const std::string& topic, const TopicQos& qos) : Writer(p, topic, writer_qos(qos)) {}
  ~Writer() { participant_.publisher()->delete_datawriter(writer_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  bool write(Data& sample) { return writer_->write(&sample); }
  /// For a reliable writer: blocks until every matched reader has acknowledged all samples, or
  /// `timeout` passes; true if they have.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    const auto ms = timeout.count();
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
               static_cast<int32_t>(ms / 1000), static_cast<uint32_t>((ms % 1000) * 1'000'000))) ==
           ReturnCode_t::RETCODE_OK;
  }
  /// Readers currently matched.
  int matched() const {
    eprosima::fastdds::dds::PublicationMatchedStatus s;
    writer_->get_publication_matched_status(s);
    return s.current_count;
  }
  /// Readers ever matched (a new reader counts even while a gone one is not yet noticed).
  int matched_ever() const {
    eprosima::fastdds::dds::PublicationMatchedStatus s;
    writer_->get_publication_matched_status(s);
    return s.total_count;
  }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_{nullptr};
};

/// A typed data reader.
template <typename PubSubType>
class Reader {
 public:
  using Data = typename PubSubType::type;
  Reader(Participant& p, const std::string& topic, const eprosima::fastdds::dds::DataReaderQos& qos)
      : participant_(p) {
    reader_ = p.subscriber()->create_datareader(p.topic<PubSubType>(topic), qos);
    if (!reader_) throw std::runtime_error("DDS: cannot create a reader on topic " + topic);
  }
  Reader(Participant& p, const std::string& topic, const TopicQos& qos) : Reader(p, topic, reader_qos(qos)) {}
  ~Reader() { participant_.subscriber()->delete_datareader(reader_); }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  /// Takes the next valid sample, if any.
  bool take(Data& out) {
    eprosima::fastdds::dds::SampleInfo info;
    return take(out, info);
  }
  /// The same, with what DDS knows of the sample (its writer, for one).
  bool take(Data& out, eprosima::fastdds::dds::SampleInfo& info) {
    while (reader_->take_next_sample(&out, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data) return true;
    return false;
  }
  /// Blocks until a sample is unread or `timeout` passes.
  bool wait(std::chrono::milliseconds timeout) {
    const auto ms = timeout.count();
    return reader_->wait_for_unread_message(
        eprosima::fastrtps::Duration_t(static_cast<int32_t>(ms / 1000),
                                       static_cast<uint32_t>((ms % 1000) * 1'000'000)));
  }
  /// Writers currently matched.
  int matched() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus s;
    reader_->get_subscription_matched_status(s);
    return s.current_count;
  }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::DataReader* reader_{nullptr};
};

}  // namespace velos::transport

#include "idl/transport/WaitUntil.inl"

#include "idl/transport/Participant.hpp"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

namespace velos::transport {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastdds::rtps;

bool parse_transport(std::string_view name, Transport& out) {
  if (name == "shm") out = Transport::SharedMemory;
  else if (name == "udp-localhost") out = Transport::Localhost;
  else return false;
  return true;
}

namespace {

bool fail(std::string* why, const char* message) {
  if (why) *why = message;
  return false;
}

// A decimal number of at most five digits, no sign, no leading zero (a lone 0 is fine), <= max.
bool parse_decimal(std::string_view field, unsigned max, unsigned& out) {
  if (field.empty() || field.size() > 5 || (field.size() > 1 && field.front() == '0')) return false;
  for (const char c : field)
    if (c < '0' || c > '9') return false;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), out);
  return ec == std::errc{} && end == field.data() + field.size() && out <= max;
}

}  // namespace

bool parse_discovery_server(std::string_view text, DiscoveryServerAddress& out, std::string* why) {
  const auto colon = text.rfind(':');
  if (colon == std::string_view::npos) return fail(why, "no \":PORT\"");
  DiscoveryServerAddress address;
  std::string_view rest = text.substr(0, colon);
  for (std::size_t i = 0; i < address.ip.size(); ++i) {
    const auto dot = rest.find('.');
    const bool last = i + 1 == address.ip.size();
    unsigned octet = 0;
    if ((dot == std::string_view::npos) != last || !parse_decimal(rest.substr(0, dot), 255, octet))
      return fail(why, "HOST is not a dotted IPv4 address (four numbers 0..255 without "
                       "leading zeros; no host names)");
    address.ip[i] = static_cast<std::uint8_t>(octet);
    if (!last) rest.remove_prefix(dot + 1);
  }
  // A server is one host: not 0.x.x.x (unspecified), multicast (224..239) or reserved/broadcast.
  if (address.ip[0] == 0 || address.ip[0] >= 224)
    return fail(why, "HOST is not a unicast address (its first number must be 1..223)");
  unsigned port = 0;
  if (!parse_decimal(text.substr(colon + 1), 65535, port) || port == 0)
    return fail(why, "PORT is not a number 1..65535");
  address.port = static_cast<std::uint16_t>(port);
  out = address;
  return true;
}

namespace {

fdds::DomainParticipantQos host_only_qos(const ParticipantOptions& o) {
  fdds::DomainParticipantQos qos;
  qos.name(o.name);
  qos.transport().use_builtin_transports = false;
  if (o.transport == Transport::SharedMemory) {
    auto shm = std::make_shared<rtps::SharedMemTransportDescriptor>();
    // The default 512 KiB segment is small for the frames of a large crowd.
    shm->segment_size(16u * 1024u * 1024u);
    qos.transport().user_transports.push_back(shm);
  }
  auto udp = std::make_shared<rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList = {"127.0.0.1"};
  // Initial peers without a port are the ports of participant ids 0..maxInitialPeersRange.
  udp->maxInitialPeersRange = o.session_server ? kEveryParticipant : 4;
  qos.transport().user_transports.push_back(o.wrap_udp ? o.wrap_udp(udp) : udp);
  eprosima::fastrtps::rtps::Locator_t peer;
  peer.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
  // Discovery over UDP on 127.0.0.1 alone: naming the unicast locator keeps Fast DDS from adding
  // its default multicast ones (shared memory's too).
  qos.wire_protocol().builtin.initialPeersList.push_back(peer);
  qos.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(peer);
  // Data: over udp-localhost, on 127.0.0.1; with shared memory, the defaults of both transports,
  // and Fast DDS sends to a peer on this host over shared memory.
  if (o.transport == Transport::Localhost) qos.wire_protocol().default_unicast_locator_list.push_back(peer);
  return qos;
}

// A Discovery Server client: its only way to find peers is the server, whose GUID prefix is the
// one `fastdds discovery -i 0` gives it (44.53.00.5f.45.50.52.4f.53.49.4d.41). Fast DDS then sends
// participant announcements only to the server: no multicast, and no initial peers are set.
fdds::DomainParticipantQos discovery_client_qos(const ParticipantOptions& o,
                                                const DiscoveryServerAddress& server) {
  fdds::DomainParticipantQos qos;
  qos.name(o.name);
  qos.transport().use_builtin_transports = false;
  // On loopback the whole session stays on this host (the tests); otherwise every interface, since
  // peers on other hosts must reach this participant's unicast locators.
  const bool loopback = server.ip == std::array<std::uint8_t, 4>{127, 0, 0, 1};
  auto udp = std::make_shared<rtps::UDPv4TransportDescriptor>();
  if (loopback) udp->interfaceWhiteList = {"127.0.0.1"};
  qos.transport().user_transports.push_back(o.wrap_udp ? o.wrap_udp(udp) : udp);
  // Naming our own unicast locator (port 0: Fast DDS picks it from the domain) keeps Fast DDS from
  // adding its default multicast one, so the participant does not even listen for multicast.
  // 0.0.0.0 stands for every interface.
  eprosima::fastrtps::rtps::Locator_t own;
  own.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(own, loopback ? 127 : 0, 0, 0, loopback ? 1 : 0);

  eprosima::fastrtps::rtps::RemoteServerAttributes remote;
  if (!rtps::get_server_client_default_guidPrefix(0, remote.guidPrefix))
    throw std::runtime_error("DDS: no default GUID prefix for discovery server 0");
  eprosima::fastrtps::rtps::Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(locator, server.ip[0], server.ip[1], server.ip[2],
                                               server.ip[3]);
  locator.port = server.port;
  remote.metatrafficUnicastLocatorList.push_back(locator);

  auto& builtin = qos.wire_protocol().builtin;
  builtin.discovery_config.discoveryProtocol =
      eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT;
  builtin.discovery_config.m_DiscoveryServers.push_back(remote);
  builtin.initialPeersList.clear();
  builtin.metatrafficMulticastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.push_back(own);
  return qos;
}

std::string file_uri(const std::filesystem::path& p) { return "file://" + std::filesystem::absolute(p).string(); }

// The builtin plugins of DDS Security 1.1, as Fast DDS names their properties.
void add_security(const SecurityFiles& f, fdds::DomainParticipantQos& qos) {
  auto& props = qos.properties().properties();
  auto add = [&](const char* name, const std::string& value) { props.emplace_back(name, value); };
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add("dds.sec.auth.builtin.PKI-DH.identity_ca", file_uri(f.ca));
  add("dds.sec.auth.builtin.PKI-DH.identity_certificate", file_uri(f.certificate));
  add("dds.sec.auth.builtin.PKI-DH.private_key", file_uri(f.private_key));
  if (!f.crl.empty()) add("dds.sec.auth.builtin.PKI-DH.identity_crl", file_uri(f.crl));
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add("dds.sec.access.builtin.Access-Permissions.permissions_ca", file_uri(f.ca));
  add("dds.sec.access.builtin.Access-Permissions.governance", file_uri(f.governance));
  add("dds.sec.access.builtin.Access-Permissions.permissions", file_uri(f.permissions));
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  // Participant announcements are never encrypted (DDS Security 1.1, 8.8.2): no name in them.
  qos.name("velos");
}

fdds::DomainParticipantQos discovery_qos(const ParticipantOptions& o) {
  // Left to itself, Fast DDS turns a participant with simple discovery into a client of the
  // servers in ROS_DISCOVERY_SERVER but keeps our host-only transports: over shared memory it then
  // reaches neither the server nor anyone else. So read the variable here and make a real client.
  std::string source = "discovery server";
  std::string text = o.discovery_server;
  if (const char* env = std::getenv("ROS_DISCOVERY_SERVER"); text.empty() && env && *env) {
    source = "ROS_DISCOVERY_SERVER";
    text = env;
  }
  if (text.empty()) return host_only_qos(o);
  DiscoveryServerAddress server;
  std::string why;
  if (!parse_discovery_server(text, server, &why))
    throw std::invalid_argument(source + " \"" + text + "\": " + why +
                                "; expected one HOST:PORT, e.g. 192.168.1.10:11811");
  return discovery_client_qos(o, server);
}

fdds::DomainParticipantQos participant_qos(const ParticipantOptions& o) {
  fdds::DomainParticipantQos qos = discovery_qos(o);
  // A server that stops announcing itself (killed) is forgotten after 3 s, not the default 20:
  // until then its peers keep sending to it, and a resumed server waits behind it.
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.leaseDuration = eprosima::fastrtps::Duration_t(o.session_server ? kServerLease : kClientLease, 0);
  discovery.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(1, 0);
  if (o.security) add_security(*o.security, qos);
  return qos;
}

}  // namespace

// Without a listener for it, Fast DDS does not say when it refuses a participant.
class Participant::SecurityListener : public fdds::DomainParticipantListener {
 public:
  explicit SecurityListener(std::string who) : who_(std::move(who)) {}
  void onParticipantAuthentication(fdds::DomainParticipant*,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    if (info.status != eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::UNAUTHORIZED_PARTICIPANT) return;
    ++refused;
    std::fprintf(stderr, "%s: refused a DDS participant that did not authenticate with this session's certificates\n",
                 who_.c_str());
  }
  std::atomic<int> refused{0};

 private:
  std::string who_;
};

int Participant::refused_participants() const { return listener_ ? listener_->refused.load() : 0; }

Participant::Participant(const ParticipantOptions& options) {
  if (options.domain > 232) throw std::invalid_argument("DDS domain id must be in 0..232");
  const fdds::DomainParticipantQos qos = participant_qos(options);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  secure_ = options.security.has_value();
  if (secure_) listener_ = std::make_unique<SecurityListener>(options.name);
  participant_ =
      factory->create_participant(options.domain, qos, listener_.get(), fdds::StatusMask::none());
  if (!participant_)
    throw std::runtime_error("DDS: cannot create a participant on domain " + std::to_string(options.domain) +
                             (options.security ? " with DDS Security: a certificate, key, governance or "
                                                 "permissions file is missing, expired or not signed by the CA"
                                               : ""));
  fdds::PublisherQos pub_qos = fdds::PUBLISHER_QOS_DEFAULT;
  fdds::SubscriberQos sub_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
  if (!options.partition.empty()) {
    pub_qos.partition().push_back(options.partition.c_str());
    sub_qos.partition().push_back(options.partition.c_str());
  }
  publisher_ = participant_->create_publisher(pub_qos);
  subscriber_ = participant_->create_subscriber(sub_qos);
  if (!publisher_ || !subscriber_) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw std::runtime_error("DDS: cannot create a publisher and subscriber");
  }
}

Participant::~Participant() {
  // Endpoints are deleted by their owners first; this removes the rest (topics, publisher, ...).
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* Participant::topic_of(const std::string& name, fdds::TypeSupport type) {
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  if (participant_->find_type(type.get_type_name()).empty()) type.register_type(participant_);
  fdds::Topic* t = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (!t) throw std::runtime_error("DDS: cannot create topic " + name);
  topics_.emplace(name, t);
  return t;
}

}  // namespace velos::transport

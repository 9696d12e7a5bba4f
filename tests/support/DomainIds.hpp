#pragma once
/// DDS domain ids of the tests, one per test, listed in one place so that tests running in
/// parallel (ctest -j) never share a domain. Tests use shared memory only, so nothing leaves this host.
#include <cstdint>

namespace velos::test::domain {
inline constexpr std::uint32_t kSessionViewUnit = 101;
inline constexpr std::uint32_t kServerClientSession = 102;
inline constexpr std::uint32_t kServerClientSessionUdp = 103;
inline constexpr std::uint32_t kLateClient = 104;
inline constexpr std::uint32_t kDiscoveryServer = 105;
inline constexpr std::uint32_t kDiscoveryServerAbsent = 106;
inline constexpr std::uint32_t kMultiUserSession = 107;
inline constexpr std::uint32_t kMultiUserReplay = 108;
inline constexpr std::uint32_t kLateJoiner = 109;
inline constexpr std::uint32_t kKilledClient = 110;
inline constexpr std::uint32_t kBadInputs = 111;
inline constexpr std::uint32_t kDiscoverySession = 112;
inline constexpr std::uint32_t kFlood = 113;
inline constexpr std::uint32_t kPartitions = 114;
inline constexpr std::uint32_t kImpersonation = 115;
inline constexpr std::uint32_t kLiveCapture = 116;
inline constexpr std::uint32_t kGatewayRelay = 117;
inline constexpr std::uint32_t kGatewayBadInput = 118;
inline constexpr std::uint32_t kGatewayRoles = 119;
inline constexpr std::uint32_t kGatewayTokens = 120;
inline constexpr std::uint32_t kGatewayTls = 121;
inline constexpr std::uint32_t kGatewayReplay = 122;
inline constexpr std::uint32_t kGatewaySlowReader = 123;
inline constexpr std::uint32_t kGatewayPartition = 124;
inline constexpr std::uint32_t kSecureForeignCa = 125;
inline constexpr std::uint32_t kSecureUnauthenticated = 126;
inline constexpr std::uint32_t kSecureRoles = 127;
inline constexpr std::uint32_t kSecureRevoked = 128;
inline constexpr std::uint32_t kSecureOnTheWire = 129;
inline constexpr std::uint32_t kPlainOnTheWire = 130;
inline constexpr std::uint32_t kSecureGateway = 131;
inline constexpr std::uint32_t kFloodOthers = 132;
inline constexpr std::uint32_t kResume = 133;
inline constexpr std::uint32_t kResumeRefused = 134;
inline constexpr std::uint32_t kSeaRate = 135;
inline constexpr std::uint32_t kJoinRetry = 136;
inline constexpr std::uint32_t kJoinRejected = 137;
inline constexpr std::uint32_t kSoak = 138;
inline constexpr std::uint32_t kHazardSession = 139;
inline constexpr std::uint32_t kGatewayBench = 191;
// The browser tests (tests/web/) take theirs from 150..189.
inline constexpr std::uint32_t kSessionBench = 190;
}  // namespace velos::test::domain

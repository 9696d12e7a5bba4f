#pragma once
/// Topic names and the QoS of each, shared by server and clients (docs/wire.md explains why).
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace velos::transport {

// Server to clients.
inline constexpr const char* kSessionTopic = "velos/session";
inline constexpr const char* kAgentsTopic = "velos/agents";
inline constexpr const char* kAgentsReliableTopic = "velos/agents/reliable";
inline constexpr const char* kShipTopic = "velos/ship";
inline constexpr const char* kEventsTopic = "velos/events";
// Clients to the server.
inline constexpr const char* kJoinTopic = "velos/join";
inline constexpr const char* kLeaveTopic = "velos/leave";
inline constexpr const char* kHeartbeatTopic = "velos/heartbeat";
inline constexpr const char* kAvatarTopic = "velos/avatar";
inline constexpr const char* kCrewTopic = "velos/crew";
inline constexpr const char* kControlTopic = "velos/control";
inline constexpr const char* kHazardTopic = "velos/hazard";

/// Agents per AgentFrame chunk: 2,000 x 28 B of CDR is 56 KB, under the 64 KB that best-effort
/// samples must stay below with Fast DDS 2.9 (../shared/TOOLCHAIN.md). The IDL bounds it at 2,048.
inline constexpr std::size_t kAgentsPerChunk = 2000;
/// Events a late joiner can still read from the server's history (the recording holds them all).
/// Held in memory taken when the session starts: a history that filled as the session went on
/// made the server grow with every join until it was full (docs/soak.md).
inline constexpr int kEventHistory = 256;
/// Samples of the reliable frame topic buffered for a slow recorder (chunks, not ticks): 32 per chunk key.
inline constexpr int kReliableFrameHistory = 2048;

enum class Reliability { BestEffort, Reliable };
enum class Durability { Volatile, TransientLocal };

/// Chunks a tick may have: 64 x 2,000 agents.
inline constexpr int kMaxChunks = 64;

struct TopicQos {
  Reliability reliability;
  Durability durability;
  bool keep_all;  ///< keep-all within `depth` samples per instance, else keep-last `depth`
  int depth;      ///< per instance
  int instances{1};  ///< keys held at once (chunks, clients); 1 for a topic without a key
  /// The writer takes the memory of its whole history when it is made, not as samples come.
  bool preallocated{false};
};

/// SessionInfo: a late joiner gets it at once.
inline constexpr TopicQos kSessionQos{Reliability::Reliable, Durability::TransientLocal, false, 1};
/// AgentFrame, ShipState: a slow subscriber never holds the server back; it sees the newest chunk
/// of each key.
inline constexpr TopicQos kStreamQos{Reliability::BestEffort, Durability::Volatile, false, 1, kMaxChunks};
/// AgentFrame for recorders: every chunk, as long as the recorder keeps up within the buffer.
inline constexpr TopicQos kRecorderQos{Reliability::Reliable, Durability::Volatile, true,
                                       kReliableFrameHistory / kMaxChunks, kMaxChunks};
/// Events: every one, a late joiner included, within the bound.
inline constexpr TopicQos kEventsQos{Reliability::Reliable, Durability::TransientLocal, false, kEventHistory, 1, true};
/// Join: reliable and transient-local, so a join written before the server matched still arrives.
/// The writer (one per client) keeps its one join; the server's reader keeps every client's.
inline constexpr TopicQos kJoinWriterQos{Reliability::Reliable, Durability::TransientLocal, false, 1};
inline constexpr TopicQos kJoinReaderQos{Reliability::Reliable, Durability::TransientLocal, true, 256};
/// Leave, AvatarInput, CrewAction, SessionControl: every input, in order per client. Keyed by
/// participant: the server's reader keeps at most 128 unread inputs of each (the server takes them
/// every turn of its loop, at least every tick; a client over its rate is refused long before), so
/// a client that floods waits on its own full instance while the others' inputs still arrive.
/// Transient-local: a client's writer keeps its newest 1,024 inputs, so that a resumed server
/// (velos-server --resume) gets those its killed predecessor never committed, and the server drops
/// what it has applied already by each participant's sequence numbers. Leaves are volatile: a
/// leave the killed server applied must not come again.
inline constexpr TopicQos kInputWriterQos{Reliability::Reliable, Durability::TransientLocal, false, 1024};
inline constexpr TopicQos kInputReaderQos{Reliability::Reliable, Durability::TransientLocal, true, 128, 256};
inline constexpr TopicQos kLeaveReaderQos{Reliability::Reliable, Durability::Volatile, true, 128, 256};
/// Heartbeat: keyed by participant, as the inputs; only the newest of each matters. The server
/// reuses a departed participant's id (kParticipantReuseAfter), so its keyed readers see about as
/// many keys as participants present at once; 256 instances at most (four times a full session).
/// Keyed by client key (new with every join), the readers' instance tables grew with every join.
inline constexpr TopicQos kHeartbeatQos{Reliability::BestEffort, Durability::Volatile, false, 1, 256};

eprosima::fastdds::dds::DataWriterQos writer_qos(const TopicQos& t);
eprosima::fastdds::dds::DataReaderQos reader_qos(const TopicQos& t);

}  // namespace velos::transport

#pragma once
/// The --transport option's help, the same in every program (docs/wire.md: the transports).
namespace velos::transport {

inline constexpr const char* kTransportOptionHelp =
    "shm (data over shared memory, discovery over UDP on 127.0.0.1; the default) or udp-localhost";

}  // namespace velos::transport

#include <fastrtps/rtps/common/SerializedPayload.h>

#include <algorithm>
#include <memory>
#include <optional>

#include "common/scene/SceneLoader.hpp"
#include "idl/transport/GuardedType.hpp"
#include "server/session/SessionHost.hpp"
#include "tests/fuzz/FuzzBodies.hpp"

namespace velos::fuzz {

namespace {

// The shipped session scene: small (16 people on Deck 5), with doors and groups for the crew's
// actions to name, its navigation mesh cached beside the deck's mesh.
const scene::Scene& session_scene() {
  static const scene::Scene s = scene::load_scene(VELOS_SOURCE_DIR "/scenes/ropax-deck5-session");
  return s;
}

// A session with someone of each acting role, so that controls (participant 1), crew actions
// (participant 2) and avatar inputs (participants 1-3, avatars 16-18) reach their validation.
std::unique_ptr<server::SessionHost> session_with_everyone() {
  server::HostOptions options;
  options.seed = 1;
  options.speed = 0.0;
  auto host = std::make_unique<server::SessionHost>(session_scene(), options);
  for (auto [client, role] : {std::pair{"designer", Role::ROLE_DESIGNER}, std::pair{"crew", Role::ROLE_CREW},
                              std::pair{"passenger", Role::ROLE_PASSENGER}}) {
    Join j;
    j.client(client);
    j.name(client);
    j.role(role);
    host->apply(j);
  }
  (void)host->take_events();
  return host;
}

// As the server's intake (through DDS) and the recording's reader make an input of a sample's
// bytes: with the type support that refuses a malformed sample instead of throwing.
template <typename PubSub>
std::optional<server::Input> from_cdr(const std::uint8_t* data, std::size_t size) {
  transport::GuardedType<PubSub> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  std::copy_n(data, size, payload.data);
  payload.length = static_cast<std::uint32_t>(size);
  typename PubSub::type out;
  if (!type.deserialize(&payload, &out)) return std::nullopt;
  return server::Input{out};
}

std::optional<server::Input> input_of(std::uint8_t type, const std::uint8_t* data, std::size_t size) {
  switch (type % 6) {
    case 0: return from_cdr<JoinPubSubType>(data, size);
    case 1: return from_cdr<LeavePubSubType>(data, size);
    case 2: return from_cdr<AvatarInputPubSubType>(data, size);
    case 3: return from_cdr<CrewActionPubSubType>(data, size);
    case 4: return from_cdr<SessionControlPubSubType>(data, size);
    default: return from_cdr<HazardInputPubSubType>(data, size);
  }
}

// A session built once (about 0.4 s): brought back to one where every kind of input is checked,
// or built again when it cannot be, so that a finding depends on its one input, not on the ones
// before it.
server::SessionHost& session() {
  static std::unique_ptr<server::SessionHost> host;
  const auto everyone_present = [&] {
    for (std::uint32_t id = 1; id <= 3; ++id)
      if (!host->participant(id)) return false;
    return host->participants().size() <= 8;
  };
  if (!host || host->finished() || !everyone_present()) host = session_with_everyone();
  if (host->status() != SessionStatus::SESSION_RUNNING) {
    SessionControl resume;
    resume.participant(1);
    resume.kind(ControlKind::CONTROL_RESUME);
    host->apply(resume);
  }
  (void)host->take_events();
  return *host;
}

}  // namespace

void server_input(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const auto input = input_of(data[0], data + 1, size - 1);
  if (!input) return;
  server::SessionHost& host = session();
  (void)server::describe(*input);
  host.apply(*input);
  for (int tick = 0; tick < 2; ++tick) (void)host.step();
  (void)host.take_events();
  (void)host.session_info();
}

}  // namespace velos::fuzz

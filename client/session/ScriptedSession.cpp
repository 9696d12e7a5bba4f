#include "client/session/ScriptedSession.hpp"

#include <numbers>
#include <stdexcept>

#include "idl/transport/AgentCodes.hpp"

namespace velos::client {

using script::ActionKind;

ScriptedSession::ScriptedSession(SessionClient& client)
    : client_(client), previous_on_event_(client.view().on_event), previous_on_frame_(client.view().on_frame) {
  // The client's own bookkeeping stays first.
  client_.view().on_event = [this](const Event& e) {
    if (previous_on_event_) previous_on_event_(e);
    count(e);
  };
  client_.view().on_frame = [this](const WholeFrame& f) {
    if (previous_on_frame_) previous_on_frame_(f);
    count(f);
  };
  if (client_.view().frame()) count(*client_.view().frame());
}

ScriptedSession::~ScriptedSession() {
  client_.view().on_event = previous_on_event_;
  client_.view().on_frame = previous_on_frame_;
}

void ScriptedSession::count(const Event& e) {
  ++events_;
  mii_ += e.kind() == EventKind::EVENT_MII_STARTED;
}

void ScriptedSession::count(const WholeFrame& f) {
  agents_ = arrived_ = moving_ = interrupted_ = waiting_ = 0;
  for (const AgentState& a : f.agents) {
    namespace status = transport::agent_status;
    if (a.flags() & transport::agent_flag::kAvatar) continue;  // avatars are not the crowd
    ++agents_;
    arrived_ += a.status() == status::kArrived;
    moving_ += a.status() == status::kMoving;
    interrupted_ += a.status() == status::kInterrupted;
    waiting_ += a.status() == status::kWaiting || a.status() == status::kResponding;
  }
}

void ScriptedSession::perform(const script::Action& a) {
  const auto& n = a.numbers;
  const std::int32_t deck = a.deck ? *a.deck : -1;
  bool ok = true;
  switch (a.kind) {
    case ActionKind::OpenDoor: ok = client_.crew(CrewActionKind::CREW_OPEN_DOOR, a.name); break;
    case ActionKind::CloseDoor: ok = client_.crew(CrewActionKind::CREW_CLOSE_DOOR, a.name); break;
    case ActionKind::BlockArea: ok = client_.crew(CrewActionKind::CREW_BLOCK_AREA, "", n[0], n[1], n[2], n[3], deck); break;
    case ActionKind::UnblockArea: ok = client_.crew(CrewActionKind::CREW_UNBLOCK_AREA, "", n[0], n[1], n[2], n[3], deck); break;
    case ActionKind::GuideGroup: ok = client_.crew(CrewActionKind::CREW_GUIDE_GROUP, a.name, n[0], n[1], 0, 0, deck); break;
    case ActionKind::SoundAlarm: ok = client_.crew(CrewActionKind::CREW_SOUND_ALARM); break;
    case ActionKind::Move:
    case ActionKind::Halt: ok = client_.move(n[0], n[1]); break;
    case ActionKind::GoTo: ok = client_.go_to(n[0], n[1]); break;
    case ActionKind::Pause: ok = client_.control(ControlKind::CONTROL_PAUSE); break;
    case ActionKind::Resume:
      // Resume also starts a session that waits for its start (velos-server --wait-start).
      ok = client_.control(client_.view().session() && client_.view().session()->status() == SessionStatus::SESSION_WAITING
                               ? ControlKind::CONTROL_START
                               : ControlKind::CONTROL_RESUME);
      break;
    case ActionKind::Step: ok = client_.control(ControlKind::CONTROL_STEP, a.integer); break;
    case ActionKind::Speed: ok = client_.control(ControlKind::CONTROL_SPEED, 0, n[0]); break;
    case ActionKind::Stop: ok = client_.control(ControlKind::CONTROL_STOP); break;
    case ActionKind::Reset: ok = client_.control(ControlKind::CONTROL_RESET, a.integer); break;
    case ActionKind::SeaState: ok = client_.control(ControlKind::CONTROL_SEA_STATE, 0, n[0], n[1]); break;
    case ActionKind::Heading: ok = client_.control(ControlKind::CONTROL_HEADING, 0, n[0] * std::numbers::pi / 180.0); break;
    case ActionKind::Hazard: ok = client_.hazard(a.name, static_cast<HazardState>(static_cast<int>(n[0])), n[1], n[2], n[3]); break;
    case ActionKind::Leave: client_.leave(); break;
  }
  if (!ok) throw std::runtime_error("could not send '" + a.text + "' to the server");
}

bool ScriptedSession::advance(std::chrono::milliseconds budget) {
  client_.wait_and_poll(budget);
  return !client_.view().finished();
}

double ScriptedSession::value(std::string_view name) const {
  const SessionView& v = client_.view();
  const auto& f = v.frame();
  const auto& s = v.session();
  if (name == "time") {
    const double ft = f ? f->sim_time : 0.0, st = s ? s->sim_time() : 0.0;
    return std::max(ft, st);
  }
  if (name == "tick") return static_cast<double>(std::max<std::uint64_t>(f ? f->tick : 0, s ? s->tick() : 0));
  if (name == "agents") return static_cast<double>(agents_);
  if (name == "arrived") return static_cast<double>(arrived_);
  if (name == "moving") return static_cast<double>(moving_);
  if (name == "interrupted") return static_cast<double>(interrupted_);
  if (name == "waiting") return static_cast<double>(waiting_);
  if (name == "mii") return static_cast<double>(mii_);
  if (name == "events") return static_cast<double>(events_);
  if (name == "rejected") return static_cast<double>(client_.rejections());
  if (name == "participants") return s ? static_cast<double>(s->participants().size()) : 0.0;
  if (name == "frames") return static_cast<double>(v.frames_received());
  throw std::invalid_argument("no quantity '" + std::string(name) + "'");
}

bool ScriptedSession::flag(std::string_view name) const {
  const auto& s = client_.view().session();
  if (name == "all arrived") return agents_ > 0 && arrived_ == agents_;
  if (name == "finished") return s && s->status() == SessionStatus::SESSION_FINISHED;
  if (name == "paused") return s && s->status() == SessionStatus::SESSION_PAUSED;
  if (name == "running") return s && s->status() == SessionStatus::SESSION_RUNNING;
  throw std::invalid_argument("no flag '" + std::string(name) + "'");
}

}  // namespace velos::client

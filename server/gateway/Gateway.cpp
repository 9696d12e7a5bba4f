#include "server/gateway/Gateway.hpp"

#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <boost/asio/post.hpp>

#include "common/scene/SceneError.hpp"
#include "idl/transport/Invitation.hpp"
#include "idl/transport/Names.hpp"
#include "server/gateway/BrowserCommand.hpp"
#include "server/gateway/BrowserMessages.hpp"

namespace velos::gateway {

namespace {

constexpr auto kPollEvery = std::chrono::milliseconds(2);

/// The path of `target`, without its query.
std::string path_of(const std::string& target) { return target.substr(0, target.find('?')); }

/// The value of `key` in `target`'s query; empty if none. Tokens are [A-Za-z0-9_-]: nothing to
/// percent-decode.
std::string query_value(const std::string& target, const std::string& key) {
  const auto q = target.find('?');
  if (q == std::string::npos) return {};
  std::istringstream in(target.substr(q + 1));
  std::string pair;
  while (std::getline(in, pair, '&'))
    if (pair.rfind(key + "=", 0) == 0) return pair.substr(key.size() + 1);
  return {};
}

const char* content_type(const std::string& name) {
  const auto ends = [&](const char* ext) {
    const std::string e(ext);
    return name.size() >= e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  if (ends(".map") || ends(".json")) return "application/json";
  if (ends(".png")) return "image/png";
  if (ends(".svg")) return "image/svg+xml";
  return "application/octet-stream";
}

bool plain_file_name(const std::string& name) {
  if (name.empty() || name[0] == '.') return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) return false;
  return true;
}

auto share(std::string s) { return std::make_shared<const std::string>(std::move(s)); }

}  // namespace

Gateway::Gateway(GatewayOptions options) : options_(std::move(options)), poll_timer_(io_) {
  std::filesystem::path scene_file;
  std::string case_name;
  if (options_.recording) {
    try {
      player_ = std::make_unique<RecordingPlayer>(*options_.recording);
    } catch (const std::runtime_error& e) {
      throw scene::InputError(options_.recording->string(), 0, 0, e.what(), "a session recording (velos-server --record)");
    }
    scene_file = player_->reader().meta("scene_file");
    case_name = player_->reader().meta().count("case") ? player_->reader().meta("case") : "";
    groups_seed_ = std::stoull(player_->reader().meta("seed"));
  } else {
    participant_ = std::make_unique<transport::Participant>(options_.session);
    view_ = std::make_unique<client::SessionView>(*participant_);
    // From the first poll on: the events the server keeps for late joiners come then.
    view_->on_event = [this](const Event& e) {
      const auto text = share(event_message(e));
      history_.push_back(text);
      if (history_.size() > kEventHistory) history_.pop_front();
      for (auto& [id, b] : browsers_) {
        if (b.seat && e.kind() == EventKind::EVENT_REJECTED && b.seat->is_mine(e)) b.seat->rejected(e.detail());
        b.link->send_text(text);
      }
    };
    view_->on_ship = [this](const ShipState& s) { ship_ = s; };
    const bool answered = transport::wait_until([&] { view_->poll(); return view_->session().has_value(); }, options_.wait_session);
    if (!answered)
      throw std::runtime_error("no session answered on domain " + std::to_string(options_.session.domain) + " within " +
                               std::to_string(options_.wait_session.count() / 1000) + " s (is velos-server running there?)");
    scene_file = view_->session()->scene_file();
    case_name = view_->session()->scene_case();
    groups_seed_ = view_->session()->seed();
  }
  if (options_.scene) scene_file = *options_.scene;
  else if (scene_file.empty() || !std::filesystem::exists(scene_file))
    throw std::runtime_error("the scene (" + scene_file.string() + ") is not on this host: give --scene");
  assets_ = make_scene_assets(scene_file, case_name);
  groups_message_ = share(groups_message(groups_seed_, agent_groups(assets_.scene, groups_seed_)));
  web_ = std::make_unique<WebServer>(io_, *this, options_.web);
}

Gateway::~Gateway() {
  for (auto& [id, b] : browsers_)
    if (b.seat) off_loop_.retire(std::move(b.seat));
}

std::string Gateway::url() const {
  return std::string(web_->tls() ? "https://" : "http://") + options_.web.address + ":" + std::to_string(port());
}

void Gateway::run(const std::atomic<bool>& stop) {
  stop_ = &stop;
  schedule_poll();
  io_.run();
}

void Gateway::schedule_poll() {
  poll_timer_.expires_after(kPollEvery);
  poll_timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec) return;
    if (stop_ && stop_->load()) {
      web_->stop();
      for (auto& [id, b] : browsers_) {
        report(b, "was still here at the stop");
        b.link->close(CloseCode::Normal, "the gateway is stopping");
      }
      // Give the close frames a moment to go out, then end.
      poll_timer_.expires_after(std::chrono::milliseconds(200));
      poll_timer_.async_wait([this](const boost::system::error_code&) { io_.stop(); });
      return;
    }
    poll();
    schedule_poll();
  });
}

void Gateway::session_changed(const SessionInfo& info) {
  if (info.seed() == groups_seed_) return;
  groups_seed_ = info.seed();
  off_loop_.run([this, seed = groups_seed_] {
    auto message = share(groups_message(seed, agent_groups(assets_.scene, seed)));  // assets_ is not changed after the start
    boost::asio::post(io_, [this, seed, message] {
      if (seed != groups_seed_) return;  // another reset came meanwhile
      groups_message_ = message;
      for (auto& [id, b] : browsers_) b.link->send_text(groups_message_);
    });
  });
}

void Gateway::poll() {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = last_poll_ == std::chrono::steady_clock::time_point{} ? 0.0 : std::chrono::duration<double>(now - last_poll_).count();
  last_poll_ = now;
  if (replaying()) poll_replay(elapsed);
  else poll_live();
}

void Gateway::poll_live() {
  client::SessionView& view = *view_;
  const bool arrived = view.poll();
  const auto now = BrowserSeat::Clock::now();
  if (view.session()) {
    const SessionInfo& info = *view.session();
    if (arrived || last_session_.empty()) {  // most polls find nothing new: no message made then
      std::string session = session_message(info);
      if (session != last_session_) {
        session_changed(info);
        const auto shared = share(session);
        for (auto& [id, b] : browsers_) b.link->offer(BrowserLink::Slot::Session, shared);
        last_session_ = std::move(session);
      }
    }
    for (auto& [id, b] : browsers_) {
      if (!b.seat) continue;
      switch (b.seat->update(info, now)) {
        case BrowserSeat::Change::Joined: b.link->send_text(share(joined_message(b.seat->participant(), b.seat->avatar()))); break;
        case BrowserSeat::Change::Failed: b.link->send_text(share(join_failed_message(b.seat->failure()))); break;
        case BrowserSeat::Change::None: break;
      }
    }
  }
  if (view.frames_received() != frames_seen_ && view.frame()) {
    frames_seen_ = view.frames_received();
    const auto frame = share(encode_frame(*view.frame(), assets_.quantiser, assets_.deck_index));
    std::shared_ptr<const std::string> ship = ship_ ? share(ship_message(*ship_)) : nullptr;
    for (auto& [id, b] : browsers_) {
      b.link->offer(BrowserLink::Slot::Frame, frame);
      if (ship) b.link->offer(BrowserLink::Slot::Ship, ship);
    }
  }
  const std::uint64_t tick = view.frame() ? view.frame()->tick : 0;
  for (auto& [id, b] : browsers_)
    if (b.seat) b.seat->heartbeat(tick);
}

void Gateway::poll_replay(double elapsed) {
  for (auto& [id, b] : browsers_) {
    ReplayCursor& c = b.cursor;
    if (!c.playing) continue;
    const double before = c.t;
    c.t = std::min(player_->duration(), c.t + elapsed * c.speed);
    for (const auto& e : player_->events_between(before, c.t)) b.link->send_text(share(e));
    if (c.t >= player_->duration()) c.playing = false;
    show_replay(b);
  }
}

void Gateway::show_replay(Browser& b) {
  const std::size_t i = player_->index_at(b.cursor.t);
  if (i == b.cursor.shown && b.cursor.playing) return;
  b.cursor.shown = i;
  const client::WholeFrame f = player_->frame(i);
  b.link->offer(BrowserLink::Slot::Frame, share(encode_frame(f, assets_.quantiser, assets_.deck_index)));
  b.link->offer(BrowserLink::Slot::Session, share(player_->session_message(i, f, b.cursor.playing)));
  if (const std::string ship = player_->ship_message(i); !ship.empty()) b.link->offer(BrowserLink::Slot::Ship, share(ship));
}

void Gateway::replay_command(Browser& b, const ReplayCommand& c) {
  ReplayCursor& cur = b.cursor;
  if (c.speed > 0) cur.speed = c.speed;
  if (c.t >= 0 && c.t != cur.t) {
    const double to = std::min(c.t, player_->duration());
    // Forward: what happened on the way; back: start over, then everything up to there.
    double from = cur.t;
    if (to < cur.t) {
      b.link->send_text(share(replay_seek_message(to)));
      from = -1.0;
    }
    for (const auto& e : player_->events_between(from, to)) b.link->send_text(share(e));
    cur.t = to;
  }
  cur.playing = c.action == ReplayCommand::Action::Play ? true : c.action == ReplayCommand::Action::Pause ? false : cur.playing;
  if (c.action == ReplayCommand::Action::Play && cur.t >= player_->duration()) {  // play at the end: from the start
    b.link->send_text(share(replay_seek_message(0)));
    cur.t = 0;
    for (const auto& e : player_->events_between(-1.0, 0)) b.link->send_text(share(e));
  }
  cur.shown = static_cast<std::size_t>(-1);
  show_replay(b);
}

HttpAnswer Gateway::file(const std::string& name) const {
  if (!plain_file_name(name)) return {404, "text/plain; charset=utf-8", "not found\n"};
  std::ifstream in(options_.web_root / name, std::ios::binary);
  if (!in) return {404, "text/plain; charset=utf-8", "not found\n"};
  std::ostringstream body;
  body << in.rdbuf();
  return {200, content_type(name), body.str()};
}

HttpAnswer Gateway::answer(const std::string& target) {
  const std::string path = path_of(target);
  if (path.rfind("/api/", 0) == 0) {
    if (!options_.invites.find(query_value(target, "token")))
      return {401, "text/plain; charset=utf-8", "no valid invitation token: open the page with ?token=...\n"};
    if (path == "/api/scene") return {200, "application/json", assets_.scene_json};
    if (path == "/api/decks.glb") return {200, "model/gltf-binary", assets_.decks_glb};
    return {404, "text/plain; charset=utf-8", "not found\n"};
  }
  if (path == "/" || path == "/index.html") return file("index.html");
  return file(path.substr(1));
}

std::optional<Invite> Gateway::admit(const std::string& target) {
  if (path_of(target) != "/ws") return std::nullopt;
  return options_.invites.find(query_value(target, "token"));
}

void Gateway::opened(const std::shared_ptr<BrowserLink>& link, const Invite& who) {
  Browser b{link, nullptr, who, {}, {}};
  link->send_text(share(welcome_message(who.name, who.role, replaying() ? player_->duration() : -1.0)));
  link->send_text(groups_message_);
  std::fprintf(stderr, "velos-gateway: %s (%s) connected\n", who.name.c_str(), transport::role_name(who.role));
  if (replaying()) {
    for (const auto& e : player_->events_between(-1.0, 0.0)) link->send_text(share(e));
    auto& added = browsers_.emplace(link->id(), std::move(b)).first->second;
    show_replay(added);
    return;
  }
  if (!last_session_.empty()) link->offer(BrowserLink::Slot::Session, share(last_session_));
  link->send_history({history_.begin(), history_.end()});
  browsers_.emplace(link->id(), std::move(b));
  off_loop_.run([this, id = link->id(), who, session = options_.session, secure = options_.secure]() mutable {
    std::shared_ptr<BrowserSeat> seat;
    std::string why;
    try {
      if (secure) session.security = transport::load_invitation(*secure / "people" / who.name).files;
      seat = std::make_shared<BrowserSeat>(session, who);
    } catch (const std::exception& e) {
      why = e.what();
    }
    boost::asio::post(io_, [this, id, why, seat]() mutable {
      if (seat) return seated(id, std::move(seat));
      const auto it = browsers_.find(id);
      if (it != browsers_.end()) it->second.link->send_text(share(join_failed_message("the gateway could not join: " + why)));
    });
  });
}

void Gateway::message(BrowserLink& link, const std::string& text) {
  const auto it = browsers_.find(link.id());
  if (it == browsers_.end()) return;
  Browser& b = it->second;
  const DecodedCommand d = decode_command(text);
  if (!d.ok) {
    link.close(CloseCode::InvalidPayload, d.error);
    return;
  }
  const char* type = command_type(d.command);
  if (!role_may(b.who.role, d.command, replaying())) {
    const std::string why = replaying() ? std::string("this is a recording: ") + type + " does nothing here"
                                        : std::string("the role ") + transport::role_name(b.who.role) + " may not send " + type;
    link.send_text(share(refused_message(type, why)));
    return;
  }
  if (const auto* ping = std::get_if<PingCommand>(&d.command)) {
    const std::uint64_t tick = view_ && view_->frame() ? view_->frame()->tick : 0;
    link.send_text(share(pong_message(ping->t, tick)));
    return;
  }
  if (const auto* replay = std::get_if<ReplayCommand>(&d.command)) {
    replay_command(b, *replay);
    return;
  }
  std::string why;
  if (b.seat) why = b.seat->send(d.command);
  else if (b.early.size() < BrowserSeat::kMaxWaiting) b.early.push_back(d.command);
  else why = "not in the session yet, and already " + std::to_string(BrowserSeat::kMaxWaiting) + " inputs wait";
  if (!why.empty()) link.send_text(share(refused_message(type, why)));
}

void Gateway::report(const Browser& b, const char* how) {
  std::fprintf(stderr, "velos-gateway: %s %s (%llu frames sent, %llu skipped for a slow reader, %.1f MB)\n", b.who.name.c_str(), how,
               static_cast<unsigned long long>(b.link->frames_sent()), static_cast<unsigned long long>(b.link->frames_skipped()),
               static_cast<double>(b.link->bytes_sent()) / 1e6);
}

void Gateway::seated(std::uint64_t browser, std::shared_ptr<BrowserSeat> seat) {
  const auto it = browsers_.find(browser);
  if (it == browsers_.end()) return off_loop_.retire(std::move(seat));  // it left before its seat was made
  Browser& b = it->second;
  b.seat = std::move(seat);
  for (const auto& c : b.early)
    if (std::string why = b.seat->send(c); !why.empty()) b.link->send_text(share(refused_message(command_type(c), why)));
  b.early.clear();
}

void Gateway::closed(BrowserLink& link) {
  const auto it = browsers_.find(link.id());
  if (it == browsers_.end()) return;
  report(it->second, "left");
  if (it->second.seat) off_loop_.retire(std::move(it->second.seat));
  browsers_.erase(it);
}

}  // namespace velos::gateway

#pragma once
/// velos-gateway: a DDS participant of one session and a web server for its browsers. It relays
/// the session's state to every browser and each browser's inputs to the server as that person's
/// own participant (BrowserSeat); it decides nothing about the simulation (docs/web-client.md).
#include <atomic>
#include <chrono>
#include <deque>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

#include "client/session/SessionView.hpp"
#include "idl/transport/Participant.hpp"
#include "server/gateway/BrowserSeat.hpp"
#include "server/gateway/Invites.hpp"
#include "server/gateway/RecordingPlayer.hpp"
#include "server/gateway/SceneAssets.hpp"
#include "server/gateway/OffLoopWorker.hpp"
#include "server/gateway/WebServer.hpp"

namespace velos::gateway {

struct GatewayOptions {
  transport::ParticipantOptions session;  ///< the session's domain, transport, partition, discovery server
  WebServerOptions web;
  Invites invites;
  std::filesystem::path web_root;  ///< the bundled page (index.html, app.js, style.css)
  std::optional<std::filesystem::path> scene;  ///< instead of the session's (or recording's) own scene file
  /// Serve this session recording instead of a live session: every browser replays it on its own
  /// timeline, and nothing goes to DDS.
  std::optional<std::filesystem::path> recording;
  std::chrono::milliseconds wait_session{std::chrono::seconds(60)};
  /// A secure session's folder (tools/velos-invite): each browser's participant authenticates with
  /// the invitation of its person, people/NAME (the gateway holds the keys of the web invitations).
  std::optional<std::filesystem::path> secure;
};

class Gateway final : public Hub {
 public:
  /// Waits for the session (throws std::runtime_error if none answers in time) or opens the
  /// recording, loads its scene (scene::InputError if it does not load), and listens.
  explicit Gateway(GatewayOptions options);
  ~Gateway() override;

  /// Serves until `stop` is set (checked every few ms) or the io_context is stopped.
  void run(const std::atomic<bool>& stop);
  [[nodiscard]] std::uint16_t port() const { return web_->port(); }
  [[nodiscard]] std::string url() const;

  HttpAnswer answer(const std::string& target) override;
  std::optional<Invite> admit(const std::string& target) override;
  void opened(const std::shared_ptr<BrowserLink>& link, const Invite& who) override;
  void message(BrowserLink& link, const std::string& text) override;
  void closed(BrowserLink& link) override;

 private:
  struct Browser {
    std::shared_ptr<BrowserLink> link;
    std::shared_ptr<BrowserSeat> seat;  ///< live sessions; made off the io thread (OffLoopWorker)
    Invite who;
    ReplayCursor cursor;                ///< replays
    std::vector<BrowserCommand> early;  ///< inputs that came before its seat was made (at most BrowserSeat::kMaxWaiting)
  };

  void poll();
  void poll_live();
  void poll_replay(double elapsed);
  void show_replay(Browser& b);
  void replay_command(Browser& b, const ReplayCommand& c);
  [[nodiscard]] bool replaying() const { return player_ != nullptr; }
  void schedule_poll();
  void session_changed(const SessionInfo& info);
  HttpAnswer file(const std::string& name) const;
  void seated(std::uint64_t browser, std::shared_ptr<BrowserSeat> seat);
  static void report(const Browser& b, const char* how);

  GatewayOptions options_;
  boost::asio::io_context io_;
  std::unique_ptr<transport::Participant> participant_;  // live sessions
  std::unique_ptr<client::SessionView> view_;
  std::unique_ptr<RecordingPlayer> player_;              // replays
  std::chrono::steady_clock::time_point last_poll_{};
  SceneAssets assets_;
  std::uint64_t groups_seed_{0};
  std::shared_ptr<const std::string> groups_message_;
  std::unique_ptr<WebServer> web_;
  std::map<std::uint64_t, Browser> browsers_;
  OffLoopWorker off_loop_;  // after browsers_: ends before them, so nothing it makes outlives the gateway
  boost::asio::steady_timer poll_timer_;
  const std::atomic<bool>* stop_{nullptr};
  std::uint64_t frames_seen_{0};
  std::string last_session_;
  std::optional<ShipState> ship_;
  /// The session's events so far (the newest kEventHistory), for browsers that come later: the
  /// doors open and areas blocked before they came are in them.
  static constexpr std::size_t kEventHistory = 2048;
  std::deque<std::shared_ptr<const std::string>> history_;
};

}  // namespace velos::gateway

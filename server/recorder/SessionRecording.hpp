#pragma once
/// A whole live session in one SQLite file: the scene and seed, every input with the tick it was
/// applied at, every published frame, every event. Enough to replay it to identical frames
/// (server/session/Replay) and to read it with any SQLite tool. Tables (docs/outputs.md):
///   meta(key, value)
///   inputs(seq, run, tick, topic, participant, summary, cdr)   cdr: the input's CDR bytes
///   frames(run, tick, t, agent, deck, x, y, vx, vy, status, flags)   as published (float precision)
/// `run` counts the session's resets (ticks start from 0 again at each). A frame at (run, tick) is
/// the state at that tick before the inputs applied at that tick.
///   events(seq, tick, t, kind, agent, participant, client, subject, detail)
///   ship(run, tick, t, surge, sway, heave, roll, pitch, yaw, hs, tp, heading)   with every frame
///   joined_from(client, guid)   the DDS participant each present client joined from (for a resume)
/// meta 'checkpoint' is "RUN TICK": the session's state when the last commit was made, which a
/// resume (velos-server --resume) continues from.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <velosPubSubTypes.h>

#include "server/session/SessionHost.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace velos::server {

inline constexpr const char* kRecordingFormat = "velos-session-recording 1";
/// The topic recorded for a participant the server removed after its timeout (not an input).
inline constexpr const char* kTimeoutTopic = "server/timeout";

/// What a replay needs to rebuild a recorded input.
struct RecordedInput {
  std::uint32_t run{0};
  std::uint64_t tick{0};
  std::string topic;
  std::uint32_t participant{0};
  std::optional<Input> input;  ///< empty for a timeout
};

/// The ship's state and the sea state at a recorded frame.
struct RecordedShip {
  std::uint32_t run{0};
  std::uint64_t tick{0};
  double t{0.0};
  double translation[3]{}, rotation[3]{};  ///< m, rad
  double hs{0.0}, tp{0.0}, heading{0.0};   ///< m, s, rad
};

/// Where a recorded session was when its last commit was made.
struct Checkpoint {
  std::uint32_t run{0};
  std::uint64_t tick{0};
};

/// A client key and the GUID prefix (12 bytes) of the DDS participant it joined from.
using JoinedFrom = std::map<std::string, std::array<std::uint8_t, 12>>;

class SessionWriter {
 public:
  /// Creates (replacing) `file` with `meta` rows. Throws std::runtime_error naming the file.
  SessionWriter(const std::filesystem::path& file, const std::map<std::string, std::string>& meta);
  /// Opens the recording `file` to go on writing it (a resumed session). Throws std::runtime_error.
  struct Append {};
  SessionWriter(const std::filesystem::path& file, Append);
  ~SessionWriter();
  SessionWriter(const SessionWriter&) = delete;
  SessionWriter& operator=(const SessionWriter&) = delete;

  void input(std::uint32_t run, std::uint64_t tick, const Input& input);
  void timeout(std::uint32_t run, std::uint64_t tick, std::uint32_t participant);
  void frame(std::uint32_t run, const std::vector<AgentFrame>& chunks);
  /// The ship's state published with a frame, and the sea state then.
  void ship(std::uint32_t run, const ShipState& ship, const SessionInfo& info);
  void events(const std::vector<Event>& events);
  void set_meta(const std::string& key, const std::string& value);
  /// Commits what is written so far: a server killed after this loses nothing before it.
  void commit();
  /// Commits, with the session's place and who joined from where: what a resume starts from.
  void checkpoint(const Checkpoint& at, const JoinedFrom& joined);
  void close();

 private:
  void exec(const char* sql);
  void check(int rc, const char* what);
  sqlite3* db_{nullptr};
  sqlite3_stmt* input_{nullptr};
  sqlite3_stmt* frame_{nullptr};
  sqlite3_stmt* event_{nullptr};
  sqlite3_stmt* meta_{nullptr};
  sqlite3_stmt* ship_{nullptr};
  void prepare_statements();
  std::uint64_t next_input_{1};
  std::string file_;
};

/// A recording opened for reading. Throws std::runtime_error naming the file for anything that is
/// not a VELOS session recording.
class SessionReader {
 public:
  explicit SessionReader(const std::filesystem::path& file);
  ~SessionReader();
  SessionReader(const SessionReader&) = delete;
  SessionReader& operator=(const SessionReader&) = delete;

  [[nodiscard]] const std::map<std::string, std::string>& meta() const { return meta_; }
  /// meta()[key], or a std::runtime_error naming the missing key.
  [[nodiscard]] const std::string& meta(const std::string& key) const;
  [[nodiscard]] std::vector<RecordedInput> inputs() const;
  /// The (run, tick) that have a frame, in order.
  [[nodiscard]] std::vector<std::pair<std::uint32_t, std::uint64_t>> frame_ticks() const;
  /// The agents of the frame at (run, tick), in id order (empty if none).
  [[nodiscard]] std::vector<AgentState> frame(std::uint32_t run, std::uint64_t tick) const;
  [[nodiscard]] std::vector<Event> events() const;
  /// The ship at every recorded frame, in order (empty for a recording made without it).
  [[nodiscard]] std::vector<RecordedShip> ships() const;
  /// The last checkpoint; none for a recording made before checkpoints were kept.
  [[nodiscard]] std::optional<Checkpoint> checkpoint() const;
  [[nodiscard]] JoinedFrom joined_from() const;
  /// The highest event sequence number recorded (0 if none).
  [[nodiscard]] std::uint64_t last_event() const;
  /// Why the file is damaged (truncated, or a page overwritten), if it is; empty if every read so
  /// far reached its end. A read that meets the damage returns the rows before it.
  [[nodiscard]] const std::string& damage() const { return damage_; }

 private:
  sqlite3_stmt* prepare(const char* sql) const;
  /// Steps `s`: true for a row. An error ends the read there, noted in damage_.
  bool row(sqlite3_stmt* s, const char* table) const;

  sqlite3* db_{nullptr};
  sqlite3_stmt* frame_{nullptr};
  std::map<std::string, std::string> meta_;
  std::string file_;
  mutable std::string damage_;
};

}  // namespace velos::server

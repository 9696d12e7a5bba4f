#include "server/recorder/SessionRecording.hpp"

#include <sqlite3.h>

#include <fastrtps/rtps/common/SerializedPayload.h>

#include <cstdio>
#include <stdexcept>

#include "common/scene/SceneError.hpp"
#include "idl/transport/GuardedType.hpp"
#include "idl/transport/Names.hpp"

namespace velos::server {

namespace {

// The writer's page cache. The recording is appended to (every key grows with the tick), so an
// insert touches the rightmost pages of each table only; SQLite's default of 2,000 KiB filled
// over the first 100 s of a session and read as the server's memory growing (docs/soak.md).
constexpr const char* kWriterPragmas = "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA cache_size=-256;";

template <typename PubSub>
std::vector<unsigned char> to_cdr(const typename PubSub::type& v) {
  PubSub type;
  auto copy = v;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&copy)());
  if (!type.serialize(&copy, &payload)) throw std::runtime_error("cannot serialise an input");
  return {payload.data, payload.data + payload.length};
}

template <typename PubSub>
typename PubSub::type from_cdr(const void* data, int size) {
  transport::GuardedType<PubSub> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  std::copy_n(static_cast<const unsigned char*>(data), size, payload.data);
  payload.length = static_cast<std::uint32_t>(size);
  typename PubSub::type out;
  if (!type.deserialize(&payload, &out)) throw std::runtime_error("an input's bytes do not deserialise");
  return out;
}

std::vector<unsigned char> cdr_of(const Input& in) {
  return std::visit(
      [](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, Join>) return to_cdr<JoinPubSubType>(v);
        else if constexpr (std::is_same_v<T, Leave>) return to_cdr<LeavePubSubType>(v);
        else if constexpr (std::is_same_v<T, AvatarInput>) return to_cdr<AvatarInputPubSubType>(v);
        else if constexpr (std::is_same_v<T, CrewAction>) return to_cdr<CrewActionPubSubType>(v);
        else if constexpr (std::is_same_v<T, HazardInput>) return to_cdr<HazardInputPubSubType>(v);
        else return to_cdr<SessionControlPubSubType>(v);
      },
      in);
}

Input input_of(const std::string& topic, const void* data, int size) {
  if (topic == "velos/join") return from_cdr<JoinPubSubType>(data, size);
  if (topic == "velos/leave") return from_cdr<LeavePubSubType>(data, size);
  if (topic == "velos/avatar") return from_cdr<AvatarInputPubSubType>(data, size);
  if (topic == "velos/crew") return from_cdr<CrewActionPubSubType>(data, size);
  if (topic == "velos/control") return from_cdr<SessionControlPubSubType>(data, size);
  if (topic == "velos/hazard") return from_cdr<HazardInputPubSubType>(data, size);
  throw std::runtime_error("an input on an unknown topic " + topic);
}

EventKind kind_of(const std::string& s) {
  for (int k = 0; k <= static_cast<int>(EventKind::EVENT_HAZARD_CHANGED); ++k)
    if (s == transport::event_kind_name(static_cast<EventKind>(k))) return static_cast<EventKind>(k);
  return EventKind::EVENT_REJECTED;
}

std::string column_text(sqlite3_stmt* s, int i) {
  const auto* t = sqlite3_column_text(s, i);
  return t ? reinterpret_cast<const char*>(t) : "";
}

}  // namespace


SessionWriter::SessionWriter(const std::filesystem::path& file, const std::map<std::string, std::string>& meta)
    : file_(file.string()) {
  std::error_code ec;
  std::filesystem::remove(file, ec);
  std::filesystem::remove(file_ + "-wal", ec);
  std::filesystem::remove(file_ + "-shm", ec);
  if (sqlite3_open(file_.c_str(), &db_) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error("cannot create the recording " + file_ + ": " + msg);
  }
  try {
    // WAL: a reader (sqlite3, a report) can open the file while the session still runs, and a
    // crash loses only what was not committed (commit() runs about once a second).
    exec(kWriterPragmas);
    exec("CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT);"
         "CREATE TABLE inputs(seq INTEGER PRIMARY KEY, run INTEGER, tick INTEGER, topic TEXT, participant INTEGER, summary TEXT, cdr BLOB);"
         "CREATE TABLE frames(run INTEGER, tick INTEGER, t REAL, agent INTEGER, deck INTEGER, x REAL, y REAL, vx REAL, vy REAL,"
         " status INTEGER, flags INTEGER, PRIMARY KEY(run, tick, agent)) WITHOUT ROWID;"
         "CREATE TABLE events(seq INTEGER, tick INTEGER, t REAL, kind TEXT, agent INTEGER, participant INTEGER,"
         " client TEXT, subject TEXT, detail TEXT);"
         "CREATE TABLE ship(run INTEGER, tick INTEGER, t REAL, surge REAL, sway REAL, heave REAL, roll REAL, pitch REAL, yaw REAL,"
         " hs REAL, tp REAL, heading REAL, PRIMARY KEY(run, tick)) WITHOUT ROWID;"
         "CREATE TABLE joined_from(client TEXT PRIMARY KEY, guid BLOB);");
    prepare_statements();
    exec("BEGIN;");
    set_meta("format", kRecordingFormat);
    for (const auto& [k, v] : meta) set_meta(k, v);
  } catch (...) {  // a half-made recording does not keep its handle open
    for (sqlite3_stmt* st : {input_, frame_, event_, meta_, ship_}) sqlite3_finalize(st);
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

void SessionWriter::prepare_statements() {
  check(sqlite3_prepare_v2(db_, "INSERT OR REPLACE INTO ship VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?);", -1, &ship_, nullptr), "prepare");
  check(sqlite3_prepare_v2(db_, "INSERT OR REPLACE INTO meta VALUES(?, ?);", -1, &meta_, nullptr), "prepare");
  check(sqlite3_prepare_v2(db_, "INSERT INTO inputs VALUES(?, ?, ?, ?, ?, ?, ?);", -1, &input_, nullptr), "prepare");
  check(sqlite3_prepare_v2(db_, "INSERT OR REPLACE INTO frames VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?);", -1, &frame_, nullptr), "prepare");
  check(sqlite3_prepare_v2(db_, "INSERT INTO events VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?);", -1, &event_, nullptr), "prepare");
}

SessionWriter::SessionWriter(const std::filesystem::path& file, Append) : file_(file.string()) {
  if (sqlite3_open_v2(file_.c_str(), &db_, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error("cannot open the recording " + file_ + " to go on: " + msg);
  }
  try {
    exec(kWriterPragmas);
    exec("CREATE TABLE IF NOT EXISTS joined_from(client TEXT PRIMARY KEY, guid BLOB);");
    prepare_statements();
    sqlite3_stmt* last = nullptr;
    check(sqlite3_prepare_v2(db_, "SELECT coalesce(max(seq), 0) FROM inputs;", -1, &last, nullptr), "prepare");
    if (sqlite3_step(last) == SQLITE_ROW) next_input_ = static_cast<std::uint64_t>(sqlite3_column_int64(last, 0)) + 1;
    sqlite3_finalize(last);
    exec("BEGIN;");
  } catch (...) {
    for (sqlite3_stmt* st : {input_, frame_, event_, meta_, ship_}) sqlite3_finalize(st);
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

void SessionWriter::checkpoint(const Checkpoint& at, const JoinedFrom& joined) {
  if (!db_) return;
  set_meta("checkpoint", std::to_string(at.run) + " " + std::to_string(at.tick));
  exec("DELETE FROM joined_from;");
  sqlite3_stmt* s = nullptr;
  check(sqlite3_prepare_v2(db_, "INSERT INTO joined_from VALUES(?, ?);", -1, &s, nullptr), "prepare");
  for (const auto& [client, guid] : joined) {
    sqlite3_bind_text(s, 1, client.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_blob(s, 2, guid.data(), static_cast<int>(guid.size()), SQLITE_TRANSIENT);
    const int rc = sqlite3_step(s);
    sqlite3_reset(s);
    if (rc != SQLITE_DONE) {
      sqlite3_finalize(s);
      check(rc, "joined_from");
    }
  }
  sqlite3_finalize(s);
  commit();
}

SessionWriter::~SessionWriter() {
  try {
    close();
  } catch (...) {
  }
}

void SessionWriter::exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw std::runtime_error(file_ + ": " + msg);
  }
}

void SessionWriter::check(int rc, const char* what) {
  if (rc != SQLITE_OK && rc != SQLITE_DONE) throw std::runtime_error(file_ + ": " + what + ": " + sqlite3_errmsg(db_));
}

void SessionWriter::set_meta(const std::string& key, const std::string& value) {
  sqlite3_bind_text(meta_, 1, key.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(meta_, 2, value.c_str(), -1, SQLITE_TRANSIENT);
  check(sqlite3_step(meta_), "meta");
  sqlite3_reset(meta_);
}

void SessionWriter::input(std::uint32_t run, std::uint64_t tick, const Input& in) {
  const auto bytes = cdr_of(in);
  const std::string summary = describe(in);
  sqlite3_bind_int64(input_, 1, static_cast<sqlite3_int64>(next_input_++));
  sqlite3_bind_int64(input_, 2, run);
  sqlite3_bind_int64(input_, 3, static_cast<sqlite3_int64>(tick));
  sqlite3_bind_text(input_, 4, topic_of(in), -1, SQLITE_STATIC);
  sqlite3_bind_int64(input_, 5, sender_of(in));
  sqlite3_bind_text(input_, 6, summary.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_blob(input_, 7, bytes.data(), static_cast<int>(bytes.size()), SQLITE_TRANSIENT);
  check(sqlite3_step(input_), "input");
  sqlite3_reset(input_);
}

void SessionWriter::timeout(std::uint32_t run, std::uint64_t tick, std::uint32_t participant) {
  sqlite3_bind_int64(input_, 1, static_cast<sqlite3_int64>(next_input_++));
  sqlite3_bind_int64(input_, 2, run);
  sqlite3_bind_int64(input_, 3, static_cast<sqlite3_int64>(tick));
  sqlite3_bind_text(input_, 4, kTimeoutTopic, -1, SQLITE_STATIC);
  sqlite3_bind_int64(input_, 5, participant);
  sqlite3_bind_text(input_, 6, "timed out", -1, SQLITE_STATIC);
  sqlite3_bind_null(input_, 7);
  check(sqlite3_step(input_), "input");
  sqlite3_reset(input_);
}

void SessionWriter::frame(std::uint32_t run, const std::vector<AgentFrame>& chunks) {
  for (const AgentFrame& f : chunks)
    for (const AgentState& a : f.agents()) {
      sqlite3_bind_int64(frame_, 1, run);
      sqlite3_bind_int64(frame_, 2, static_cast<sqlite3_int64>(f.tick()));
      sqlite3_bind_double(frame_, 3, f.sim_time());
      sqlite3_bind_int64(frame_, 4, a.id());
      sqlite3_bind_int(frame_, 5, a.deck());
      sqlite3_bind_double(frame_, 6, a.x());
      sqlite3_bind_double(frame_, 7, a.y());
      sqlite3_bind_double(frame_, 8, a.vx());
      sqlite3_bind_double(frame_, 9, a.vy());
      sqlite3_bind_int(frame_, 10, a.status());
      sqlite3_bind_int(frame_, 11, a.flags());
      check(sqlite3_step(frame_), "frame");
      sqlite3_reset(frame_);
    }
}

void SessionWriter::ship(std::uint32_t run, const ShipState& ship, const SessionInfo& info) {
  sqlite3_bind_int64(ship_, 1, run);
  sqlite3_bind_int64(ship_, 2, static_cast<sqlite3_int64>(ship.tick()));
  sqlite3_bind_double(ship_, 3, ship.sim_time());
  for (int k = 0; k < 3; ++k) {
    sqlite3_bind_double(ship_, 4 + k, ship.translation()[static_cast<std::size_t>(k)]);
    sqlite3_bind_double(ship_, 7 + k, ship.rotation()[static_cast<std::size_t>(k)]);
  }
  sqlite3_bind_double(ship_, 10, info.hs());
  sqlite3_bind_double(ship_, 11, info.tp());
  sqlite3_bind_double(ship_, 12, info.heading());
  check(sqlite3_step(ship_), "ship");
  sqlite3_reset(ship_);
}

void SessionWriter::events(const std::vector<Event>& events) {
  for (const Event& e : events) {
    sqlite3_bind_int64(event_, 1, static_cast<sqlite3_int64>(e.seq()));
    sqlite3_bind_int64(event_, 2, static_cast<sqlite3_int64>(e.tick()));
    sqlite3_bind_double(event_, 3, e.sim_time());
    sqlite3_bind_text(event_, 4, transport::event_kind_name(e.kind()), -1, SQLITE_STATIC);
    sqlite3_bind_int(event_, 5, e.agent());
    sqlite3_bind_int64(event_, 6, e.participant());
    sqlite3_bind_text(event_, 7, e.client().c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(event_, 8, e.subject().c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(event_, 9, e.detail().c_str(), -1, SQLITE_TRANSIENT);
    check(sqlite3_step(event_), "event");
    sqlite3_reset(event_);
  }
}

void SessionWriter::commit() {
  if (!db_) return;
  exec("COMMIT; BEGIN;");
}

void SessionWriter::close() {
  if (!db_) return;
  for (sqlite3_stmt* s : {input_, frame_, event_, meta_, ship_}) sqlite3_finalize(s);
  input_ = frame_ = event_ = meta_ = ship_ = nullptr;
  exec("COMMIT;");
  // Fold the write-ahead log back in: the file alone is the whole recording.
  exec("PRAGMA wal_checkpoint(TRUNCATE); PRAGMA journal_mode=DELETE;");
  sqlite3_close(db_);
  db_ = nullptr;
}

SessionReader::SessionReader(const std::filesystem::path& file) : file_(file.string()) {
  // What is wrong with the file is the user's input: scene::InputError (exit status 2).
  if (!std::filesystem::is_regular_file(file))
    throw scene::InputError(file_, 0, 0, "no such file", "a session recording written by velos-server --record");
  if (sqlite3_open_v2(file_.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw scene::InputError(file_, 0, 0, "cannot be opened as SQLite: " + msg, "a session recording written by velos-server --record");
  }
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT key, value FROM meta;", -1, &s, nullptr) != SQLITE_OK) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw scene::InputError(file_, 0, 0, "not a VELOS session recording (no meta table)",
                            "a session recording written by velos-server --record");
  }
  while (sqlite3_step(s) == SQLITE_ROW) meta_[column_text(s, 0)] = column_text(s, 1);
  sqlite3_finalize(s);
  if (meta_["format"] != kRecordingFormat) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw scene::InputError(file_, 0, 0, "not a VELOS session recording (format '" + meta_["format"] + "')",
                            std::string("format '") + kRecordingFormat + "'");
  }
  try {
    frame_ = prepare("SELECT agent, deck, x, y, vx, vy, status, flags FROM frames WHERE run = ? AND tick = ? ORDER BY agent;");
  } catch (...) {  // a constructor that throws runs no destructor: the connection is closed here
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
  // A truncated or damaged file opens; its pages say so (SQLite keeps no checksums of values, so
  // this finds damage to its structure, not to a number inside a row).
  sqlite3_stmt* check = nullptr;
  if (sqlite3_prepare_v2(db_, "PRAGMA quick_check(1);", -1, &check, nullptr) == SQLITE_OK) {
    const int rc = sqlite3_step(check);
    if (rc == SQLITE_ROW && column_text(check, 0) != "ok") damage_ = column_text(check, 0);
    else if (rc != SQLITE_ROW && rc != SQLITE_DONE) damage_ = sqlite3_errmsg(db_);
  }
  sqlite3_finalize(check);
}

sqlite3_stmt* SessionReader::prepare(const char* sql) const {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db_, sql, -1, &s, nullptr) != SQLITE_OK) {
    const std::string msg = sqlite3_errmsg(db_);
    sqlite3_finalize(s);
    throw scene::InputError(file_, 0, 0, "a damaged session recording: " + msg,
                            "the tables meta, inputs, frames and events of velos-server --record");
  }
  return s;
}

bool SessionReader::row(sqlite3_stmt* s, const char* table) const {
  const int rc = sqlite3_step(s);
  if (rc == SQLITE_ROW) return true;
  if (rc != SQLITE_DONE && damage_.empty()) damage_ = std::string("table ") + table + ": " + sqlite3_errmsg(db_);
  return false;
}

SessionReader::~SessionReader() {
  sqlite3_finalize(frame_);
  sqlite3_close(db_);
}

const std::string& SessionReader::meta(const std::string& key) const {
  const auto it = meta_.find(key);
  if (it == meta_.end()) throw std::runtime_error(file_ + ": the recording has no meta value '" + key + "'");
  return it->second;
}

std::vector<RecordedInput> SessionReader::inputs() const {
  std::vector<RecordedInput> out;
  sqlite3_stmt* s = prepare("SELECT seq, run, tick, topic, participant, cdr FROM inputs ORDER BY seq;");
  while (row(s, "inputs")) {
    RecordedInput r;
    r.run = static_cast<std::uint32_t>(sqlite3_column_int64(s, 1));
    r.tick = static_cast<std::uint64_t>(sqlite3_column_int64(s, 2));
    r.topic = column_text(s, 3);
    r.participant = static_cast<std::uint32_t>(sqlite3_column_int64(s, 4));
    if (r.topic != kTimeoutTopic) {
      try {
        r.input = input_of(r.topic, sqlite3_column_blob(s, 5), sqlite3_column_bytes(s, 5));
      } catch (const std::exception& e) {
        const auto seq = sqlite3_column_int64(s, 0);
        sqlite3_finalize(s);
        throw std::runtime_error(file_ + ": input " + std::to_string(seq) + ": " + e.what());
      }
    }
    out.push_back(std::move(r));
  }
  sqlite3_finalize(s);
  return out;
}

std::vector<std::pair<std::uint32_t, std::uint64_t>> SessionReader::frame_ticks() const {
  std::vector<std::pair<std::uint32_t, std::uint64_t>> out;
  sqlite3_stmt* s = prepare("SELECT DISTINCT run, tick FROM frames ORDER BY run, tick;");
  while (row(s, "frames"))
    out.emplace_back(static_cast<std::uint32_t>(sqlite3_column_int64(s, 0)), static_cast<std::uint64_t>(sqlite3_column_int64(s, 1)));
  sqlite3_finalize(s);
  return out;
}

std::vector<RecordedShip> SessionReader::ships() const {
  std::vector<RecordedShip> out;
  sqlite3_stmt* probe = prepare("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'ship';");
  const bool present = sqlite3_step(probe) == SQLITE_ROW && sqlite3_column_int(probe, 0) > 0;
  sqlite3_finalize(probe);
  if (!present) return out;  // recordings made before the ship was recorded
  sqlite3_stmt* s = prepare("SELECT run, tick, t, surge, sway, heave, roll, pitch, yaw, hs, tp, heading FROM ship ORDER BY run, tick;");
  while (row(s, "ship")) {
    RecordedShip r;
    r.run = static_cast<std::uint32_t>(sqlite3_column_int64(s, 0));
    r.tick = static_cast<std::uint64_t>(sqlite3_column_int64(s, 1));
    r.t = sqlite3_column_double(s, 2);
    for (int k = 0; k < 3; ++k) {
      r.translation[k] = sqlite3_column_double(s, 3 + k);
      r.rotation[k] = sqlite3_column_double(s, 6 + k);
    }
    r.hs = sqlite3_column_double(s, 9);
    r.tp = sqlite3_column_double(s, 10);
    r.heading = sqlite3_column_double(s, 11);
    out.push_back(r);
  }
  sqlite3_finalize(s);
  return out;
}

std::optional<Checkpoint> SessionReader::checkpoint() const {
  const auto it = meta_.find("checkpoint");
  if (it == meta_.end()) return std::nullopt;
  Checkpoint c;
  unsigned long long run = 0, tick = 0;
  if (std::sscanf(it->second.c_str(), "%llu %llu", &run, &tick) != 2)
    throw scene::InputError(file_, 0, 0, "a damaged checkpoint '" + it->second + "'", "meta checkpoint \"RUN TICK\"");
  c.run = static_cast<std::uint32_t>(run);
  c.tick = tick;
  return c;
}

JoinedFrom SessionReader::joined_from() const {
  JoinedFrom out;
  sqlite3_stmt* probe = prepare("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'joined_from';");
  const bool present = sqlite3_step(probe) == SQLITE_ROW && sqlite3_column_int(probe, 0) > 0;
  sqlite3_finalize(probe);
  if (!present) return out;
  sqlite3_stmt* s = prepare("SELECT client, guid FROM joined_from;");
  while (row(s, "joined_from")) {
    std::array<std::uint8_t, 12> g{};
    if (sqlite3_column_bytes(s, 1) != static_cast<int>(g.size())) continue;
    std::copy_n(static_cast<const std::uint8_t*>(sqlite3_column_blob(s, 1)), g.size(), g.begin());
    out[column_text(s, 0)] = g;
  }
  sqlite3_finalize(s);
  return out;
}

std::uint64_t SessionReader::last_event() const {
  sqlite3_stmt* s = prepare("SELECT coalesce(max(seq), 0) FROM events;");
  std::uint64_t out = 0;
  if (sqlite3_step(s) == SQLITE_ROW) out = static_cast<std::uint64_t>(sqlite3_column_int64(s, 0));
  sqlite3_finalize(s);
  return out;
}

std::vector<AgentState> SessionReader::frame(std::uint32_t run, std::uint64_t tick) const {
  std::vector<AgentState> out;
  sqlite3_reset(frame_);
  sqlite3_bind_int64(frame_, 1, run);
  sqlite3_bind_int64(frame_, 2, static_cast<sqlite3_int64>(tick));
  while (row(frame_, "frames")) {
    AgentState a;
    a.id(static_cast<uint32_t>(sqlite3_column_int64(frame_, 0)));
    a.deck(static_cast<uint16_t>(sqlite3_column_int(frame_, 1)));
    a.x(static_cast<float>(sqlite3_column_double(frame_, 2)));
    a.y(static_cast<float>(sqlite3_column_double(frame_, 3)));
    a.vx(static_cast<float>(sqlite3_column_double(frame_, 4)));
    a.vy(static_cast<float>(sqlite3_column_double(frame_, 5)));
    a.status(static_cast<uint8_t>(sqlite3_column_int(frame_, 6)));
    a.flags(static_cast<uint8_t>(sqlite3_column_int(frame_, 7)));
    out.push_back(a);
  }
  return out;
}

std::vector<Event> SessionReader::events() const {
  std::vector<Event> out;
  sqlite3_stmt* s = prepare("SELECT seq, tick, t, kind, agent, participant, client, subject, detail FROM events ORDER BY seq;");
  while (row(s, "events")) {
    Event e;
    e.seq(static_cast<std::uint64_t>(sqlite3_column_int64(s, 0)));
    e.tick(static_cast<std::uint64_t>(sqlite3_column_int64(s, 1)));
    e.sim_time(sqlite3_column_double(s, 2));
    e.kind(kind_of(column_text(s, 3)));
    e.agent(sqlite3_column_int(s, 4));
    e.participant(static_cast<std::uint32_t>(sqlite3_column_int64(s, 5)));
    e.client(column_text(s, 6));
    e.subject(column_text(s, 7));
    e.detail(column_text(s, 8));
    out.push_back(std::move(e));
  }
  sqlite3_finalize(s);
  return out;
}

}  // namespace velos::server

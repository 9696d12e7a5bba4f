#pragma once
/// A run or session as a sequence of samples in sim time, with the changes between them (doors,
/// blocked areas, avatars' names, interruptions): what a video is rendered from. `at(t)` gives the
/// state at any time, positions interpolated between the samples around it, so a recording
/// sampled every 0.5 s still makes a smooth 25 fps video. Filled by a file reader
/// (RunFile, RecordingFile) or live from DDS (client/capture/).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/scene/Scene.hpp"
#include "render/scene/ViewState.hpp"

namespace velos::render {

/// Codes of AgentSample::status: crowd::AgentStatus's values (the wire's too).
namespace sample_status {
inline constexpr std::uint8_t kWaiting = 0, kResponding = 1, kMoving = 2, kInterrupted = 3, kArrived = 4, kRemoved = 5;
}

struct AgentSample {
  std::uint32_t id{0};
  std::uint16_t deck{0};
  float x{0}, y{0}, vx{0}, vy{0};  ///< m, m/s, ship frame
  std::uint8_t status{sample_status::kMoving};
  bool avatar{false};
};

struct ShipSample {
  Vec3 translation{Vec3::Zero()};  ///< m
  Vec3 rotation{Vec3::Zero()};     ///< roll, pitch, yaw, rad
  double hs{0.0};       ///< m, the sea state then
  double tp{0.0};       ///< s
  double heading{0.0};  ///< rad
};

struct Sample {
  double t{0.0};                     ///< s on the timeline (a session's resets follow each other)
  std::vector<AgentSample> agents;   ///< sorted by id
  std::optional<ShipSample> ship;
};

class Timeline {
 public:
  /// The doors as the scene has them at the start, the case's name and sea state.
  explicit Timeline(const scene::Scene& scene);

  /// Appends a sample; one not later than the last is ignored (a repeated frame).
  void add(Sample sample);
  void door(double t, const std::string& name, bool open);
  void block(double t, const BlockedArea& area, const std::string& name, bool blocked);
  void mii(double t);
  void name(double t, std::uint32_t agent, const std::string& text);
  void unname(double t, std::uint32_t agent);
  /// Everything before `t` is a run that ended: doors, areas and names back to the scene's.
  void reset(double t);
  /// The population (colour) of each agent by id.
  void set_groups(std::vector<std::uint16_t> by_id) { groups_ = std::move(by_id); }

  [[nodiscard]] bool empty() const { return samples_.empty(); }
  [[nodiscard]] double begin() const { return samples_.empty() ? 0.0 : samples_.front().t; }
  [[nodiscard]] double end() const { return samples_.empty() ? 0.0 : samples_.back().t; }
  [[nodiscard]] std::size_t samples() const { return samples_.size(); }
  [[nodiscard]] const Sample& sample(std::size_t i) const { return samples_[i]; }

  /// The state at `t` (clamped to [begin, end]).
  [[nodiscard]] ViewState at(double t) const;

 private:
  struct Change {
    double t;
    enum class Kind { Door, Block, Unblock, Mii, Name, Unname, Reset } kind;
    std::size_t index{0};  ///< door index
    bool open{false};
    BlockedArea area;
    std::string text;      ///< area name, or the avatar's name
    std::uint32_t agent{0};
  };
  void change(Change c);

  std::vector<Sample> samples_;
  std::vector<Change> changes_;  ///< in time order
  std::vector<std::string> door_names_;
  std::vector<bool> doors_at_start_;
  std::vector<std::uint16_t> groups_;
  HudFigures hud_;
  ShipSample still_;
};

}  // namespace velos::render

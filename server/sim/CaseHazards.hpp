#pragma once
/// What a case's scene says of hazards, kept beside its raw records (`raw/CASE/hazards.json`) so
/// that a merge of shards and the report know the zones and which cases have hazards without
/// loading the scene again.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

#include "common/scene/Scene.hpp"

namespace velos::server {

struct CaseHazards {
  std::vector<scene::HazardZone> zones;
  std::size_t timeline_rows{0};
  bool flooding{false};
  /// Something happens: a row of the time table or a flooding (zones alone change nothing).
  [[nodiscard]] bool any() const { return timeline_rows > 0 || flooding; }
};

CaseHazards case_hazards(const scene::Scene& scene);
/// Writes `file` if the scene has zones or a flooding; else removes it.
void write_case_hazards(const std::filesystem::path& file, const CaseHazards& hazards);
/// Nothing if `file` does not exist (a case without hazards, or a batch made before them). Throws
/// std::runtime_error naming the file if it is malformed.
std::optional<CaseHazards> read_case_hazards(const std::filesystem::path& file);

}  // namespace velos::server

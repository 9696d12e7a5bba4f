#pragma once
/// The fuzz input as a file, for readers that take a path: in a folder of this process's own
/// (parallel fuzzers and tests never share one), removed when the process ends.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace velos::fuzz {

/// The process's folder, made on first use.
const std::filesystem::path& temp_dir();

/// Writes the bytes to temp_dir()/`name` (replacing it) and returns its path.
std::filesystem::path write_input(const std::string& name, const std::uint8_t* data, std::size_t size);

}  // namespace velos::fuzz

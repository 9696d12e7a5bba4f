#pragma once
/// What each fuzz target does with one input: the same functions run under libFuzzer
/// (tests/fuzz/fuzz_*.cpp) and over the saved reproducers in the regression test
/// (tests/unit/fuzz/TestFuzzRegressions.cpp). Each returns normally for any input the code under
/// test handles as its contract says (a located InputError, a refused input); anything else
/// (a crash, a sanitizer finding, an exception the contract does not allow) escapes.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace velos::fuzz {

using Body = void (*)(const std::uint8_t* data, std::size_t size);

/// load_scene of the bytes as a scene.yaml: InputError only.
void scene_file(const std::uint8_t* data, std::size_t size);
/// read_motion_history + motion_from_history: InputError only.
void motion_history(const std::uint8_t* data, std::size_t size);
/// read_rao_csv, then the table read at a few points: InputError only.
void rao_table(const std::uint8_t* data, std::size_t size);
/// read_wamit4 (ulen 1), then the table read at a few points: InputError only.
void wamit4(const std::uint8_t* data, std::size_t size);
/// read_accelerometer: InputError only.
void accelerometer(const std::uint8_t* data, std::size_t size);
/// SessionReader on the bytes as an SQLite file, and all it reads: any std::exception is fine.
void recording(const std::uint8_t* data, std::size_t size);
/// parse_script, then every condition printed: InputError only.
void client_script(const std::uint8_t* data, std::size_t size);
/// The first byte picks an input type (Join, Leave, AvatarInput, CrewAction, SessionControl), the
/// rest is its CDR; if it deserialises, SessionHost::apply of it to a session with a designer, a
/// crew member and a passenger joined, then two ticks. Nothing may throw.
void server_input(const std::uint8_t* data, std::size_t size);

struct Target {
  std::string_view name;  ///< the fuzzer's name (fuzz_NAME) and its corpus and regressions folder
  Body body;
};
const std::vector<Target>& targets();

}  // namespace velos::fuzz

#include "tests/fuzz/TempInput.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace velos::fuzz {

namespace fs = std::filesystem;

namespace {

struct OwnDir {
  fs::path path;
  OwnDir() : path(fs::temp_directory_path() / ("velos-fuzz-" + std::to_string(::getpid()))) {
    fs::create_directories(path);
  }
  ~OwnDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

}  // namespace

const fs::path& temp_dir() {
  static const OwnDir dir;
  return dir.path;
}

fs::path write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const fs::path file = temp_dir() / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) throw std::runtime_error("cannot write the fuzz input " + file.string());
  return file;
}

}  // namespace velos::fuzz

#pragma once
/// A CSV line of text fields split at its commas, each without the spaces (and, if asked, the
/// double quotes) around it: for the tables whose columns are not all numbers (CsvReader reads
/// numeric ones).
#include <string>
#include <string_view>
#include <vector>

namespace velos::io {

/// `s` without leading and trailing spaces, tabs and carriage returns (and double quotes if `quotes`).
inline std::string trim_field(std::string_view s, bool quotes = false) {
  const char* strip = quotes ? " \t\r\"" : " \t\r";
  const auto b = s.find_first_not_of(strip);
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(strip);
  return std::string(s.substr(b, e - b + 1));
}

/// The fields of `line`, trimmed as trim_field does; an empty line is one empty field.
inline std::vector<std::string> split_fields(std::string_view line, bool quotes = false) {
  std::vector<std::string> out;
  std::size_t from = 0;
  while (true) {
    const auto comma = line.find(',', from);
    out.push_back(trim_field(line.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from), quotes));
    if (comma == std::string_view::npos) return out;
    from = comma + 1;
  }
}

}  // namespace velos::io

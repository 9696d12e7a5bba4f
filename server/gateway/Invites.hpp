#pragma once
/// Who may open the page: tokens, each with a person's name and role (docs/web-protocol.md).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <velos.h>

namespace velos::gateway {

struct Invite {
  std::string token;  ///< at least 16 characters of [A-Za-z0-9_-]
  std::string name;
  Role role{Role::ROLE_OBSERVER};
};

class Invites {
 public:
  /// Reads an invites file (`invites: [{token, name, role}, ...]`). Throws scene::InputError at
  /// the offending line: a short or repeated token, an unknown role, a missing name.
  static Invites load(const std::filesystem::path& file);
  /// Everybody may watch, nobody may act (`--open`): any token, or none, is an observer.
  static Invites open_to_observers();

  /// The invite of `token`, if it is one. The comparison does not stop at the first differing
  /// character, so that the time it takes does not tell how much of a guess was right.
  [[nodiscard]] std::optional<Invite> find(std::string_view token) const;
  [[nodiscard]] const std::vector<Invite>& list() const { return list_; }
  [[nodiscard]] bool open() const { return open_; }

 private:
  std::vector<Invite> list_;
  bool open_{false};
};

/// "designer", "crew", "passenger", "observer"; false if none.
bool parse_role_name(std::string_view name, Role& out);

}  // namespace velos::gateway

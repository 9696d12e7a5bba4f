#include "server/gateway/Invites.hpp"

#include <cctype>
#include <set>

#include "common/scene/YamlReader.hpp"
#include "idl/transport/Names.hpp"

namespace velos::gateway {

namespace {

bool token_characters(const std::string& t) {
  for (char c : t)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) return false;
  return true;
}

bool same_secret(std::string_view a, std::string_view b) {
  unsigned diff = a.size() == b.size() ? 0u : 1u;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i]) ^ static_cast<unsigned char>(i < b.size() ? b[i] : 0);
  return diff == 0;
}

}  // namespace

bool parse_role_name(std::string_view name, Role& out) {
  for (Role r : {Role::ROLE_OBSERVER, Role::ROLE_DESIGNER, Role::ROLE_CREW, Role::ROLE_PASSENGER})
    if (name == transport::role_name(r)) {
      out = r;
      return true;
    }
  return false;
}

Invites Invites::load(const std::filesystem::path& file) {
  const YAML::Node doc = scene::load_yaml_file(file, "an invites file");
  const scene::YamlReader r(file.string());
  r.expect_map(doc, {"invites"}, "the invites file");
  const YAML::Node list = r.child(doc, "invites", true);
  r.expect_sequence(list, "invites");
  Invites out;
  std::set<std::string> tokens;
  for (const auto& entry : list) {
    r.expect_map(entry, {"token", "name", "role"}, "an invite");
    Invite inv;
    const YAML::Node token = r.child(entry, "token", true);
    inv.token = r.text(token, "the token");
    if (inv.token.size() < 16 || !token_characters(inv.token))
      r.fail(token, "the token '" + inv.token + "' is too short or has other characters",
             "at least 16 characters of A-Z, a-z, 0-9, '-' and '_' (e.g. from `openssl rand -hex 16`)");
    if (!tokens.insert(inv.token).second) r.fail(token, "this token is given twice", "one token per person");
    inv.name = r.text(r.child(entry, "name", true), "the name");
    if (inv.name.empty() || inv.name.size() > 64) r.fail(entry, "the name is empty or longer than 64 characters", "a person's name");
    const YAML::Node role = r.child(entry, "role", true);
    const std::string role_text = r.text(role, "the role");
    if (!parse_role_name(role_text, inv.role)) r.fail(role, "unknown role '" + role_text + "'", "designer, crew, passenger or observer");
    out.list_.push_back(std::move(inv));
  }
  if (out.list_.empty()) r.fail(list, "the invites list is empty", "at least one invite");
  return out;
}

Invites Invites::open_to_observers() {
  Invites out;
  out.open_ = true;
  return out;
}

std::optional<Invite> Invites::find(std::string_view token) const {
  std::optional<Invite> found;
  for (const auto& inv : list_)
    if (same_secret(inv.token, token)) found = inv;
  if (!found && open_) found = Invite{std::string(token), "observer", Role::ROLE_OBSERVER};
  return found;
}

}  // namespace velos::gateway

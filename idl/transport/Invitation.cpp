#include "idl/transport/Invitation.hpp"

#include "common/scene/SceneError.hpp"
#include "common/scene/YamlReader.hpp"
#include "idl/transport/Names.hpp"

namespace velos::transport {

namespace fs = std::filesystem;

namespace {
constexpr const char* kExpected = "an invitation folder made by tools/velos-invite (add DIR NAME ROLE)";
}

std::optional<Role> Invitation::person_role() const {
  for (Role r : {Role::ROLE_OBSERVER, Role::ROLE_DESIGNER, Role::ROLE_CREW, Role::ROLE_PASSENGER})
    if (role == role_name(r)) return r;
  return std::nullopt;
}

bool is_session_folder(const fs::path& dir) { return fs::is_directory(dir / "people") && fs::is_directory(dir / "ca"); }

Invitation load_invitation(const fs::path& given, const char* service) {
  fs::path dir = given;
  if (service && is_session_folder(given)) dir = given / "people" / service;
  const fs::path file = dir / "invitation.yaml";
  if (!fs::is_regular_file(file)) {
    if (is_session_folder(given))
      throw scene::InputError(given.string(), 0, 0, "this is a session folder, not a person's invitation",
                              "your invitation folder, e.g. " + (given / "people" / "NAME").string());
    throw scene::InputError(file.string(), 0, 0, "no such file", kExpected);
  }
  const YAML::Node doc = scene::load_yaml_file(file, "an invitation");
  const scene::YamlReader r(file.string());
  r.expect_map(doc, {"session", "name", "role", "subject"}, "an invitation");
  Invitation inv;
  inv.dir = fs::absolute(dir);
  inv.session = r.text(r.child(doc, "session", true), "the session");
  inv.name = r.text(r.child(doc, "name", true), "the name");
  const YAML::Node role = r.child(doc, "role", true);
  inv.role = r.text(role, "the role");
  if (!inv.person_role() && inv.role != "server" && inv.role != "gateway")
    r.fail(role, "unknown role '" + inv.role + "'", "designer, crew, passenger, observer, server or gateway");
  inv.subject = r.text(r.child(doc, "subject", true), "the certificate's subject");
  auto need = [&](const char* name) {
    const fs::path p = inv.dir / name;
    if (!fs::is_regular_file(p)) throw scene::InputError(p.string(), 0, 0, "no such file", kExpected);
    return p;
  };
  inv.files.ca = need("ca.pem");
  inv.files.certificate = need("cert.pem");
  inv.files.private_key = need("key.pem");
  inv.files.governance = need("governance.p7s");
  inv.files.permissions = need("permissions.p7s");
  if (fs::is_regular_file(inv.dir / "crl.pem")) inv.files.crl = inv.dir / "crl.pem";
  return inv;
}

}  // namespace velos::transport

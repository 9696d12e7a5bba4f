#pragma once
/// One person's invitation to a secure session, as tools/velos-invite writes it: a folder with
/// invitation.yaml (session, name, role, certificate subject), the session's CA, governance and
/// revocation list, and the person's certificate, key and signed permissions (docs/security.md).
#include <filesystem>
#include <optional>
#include <string>

#include <velos.h>

#include "idl/transport/Participant.hpp"

namespace velos::transport {

struct Invitation {
  std::filesystem::path dir;
  std::string session;
  std::string name;
  std::string role;          ///< designer, crew, passenger, observer; server and gateway for the services
  std::string subject;       ///< the certificate's subject, RFC 2253
  SecurityFiles files;
  /// The wire's role, for a person (not for the server or the gateway).
  [[nodiscard]] std::optional<Role> person_role() const;
};

/// Reads the invitation folder `dir`. A session folder (the one `velos-invite init` made) stands
/// for its invitation `service` ("server", "gateway") if one is given. Throws scene::InputError
/// for a folder that is not an invitation, naming the file and what is missing.
Invitation load_invitation(const std::filesystem::path& dir, const char* service = nullptr);

/// True if `dir` is a session folder (it has people/ and ca/).
bool is_session_folder(const std::filesystem::path& dir);

}  // namespace velos::transport

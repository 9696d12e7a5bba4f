#pragma once
/// Who may take part in a secure session, as the server sees it: every invitation of the session
/// folder (tools/velos-invite), the role its certificate grants and whether it was revoked.
/// DDS Security ties a participant's GUID prefix to its certificate's subject (the first 47 bits
/// after the first are those of the SHA-256 of the subject; Fast DDS refuses a participant whose
/// GUID does not match the certificate it authenticated with), so the GUID of an input's writer
/// tells whose certificate wrote it.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/rtps/common/GuidPrefix_t.hpp>
#include <velos.h>

namespace velos::server {

struct InvitedPerson {
  std::string name;
  std::string role;                         ///< as invited: designer, ..., server, gateway
  std::array<unsigned char, 6> guid_key{};  ///< the GUID prefix's first 6 bytes this certificate gives
  bool revoked{false};
};

class Roster {
 public:
  /// Reads the session folder `dir` (people/*/invitation.yaml and cert.pem, crl.pem). Throws
  /// scene::InputError for a folder that is not a session folder or an unreadable certificate.
  explicit Roster(std::filesystem::path dir);

  /// Why the join written from `writer` may not go ahead; empty if it may, and then its name is
  /// the invitation's (a certificate, not the client, says who someone is). The folder is read
  /// again first if an invitation was added or revoked since.
  std::string admit(Join& join, const eprosima::fastrtps::rtps::GuidPrefix_t& writer);
  [[nodiscard]] const std::vector<InvitedPerson>& people() const { return people_; }

 private:
  void load();
  [[nodiscard]] std::filesystem::file_time_type stamp() const;

  std::filesystem::path dir_;
  std::filesystem::file_time_type loaded_at_{};
  std::vector<InvitedPerson> people_;
};

/// The GUID-prefix bytes that DDS Security derives from a certificate's subject (DER).
std::array<unsigned char, 6> guid_key_of_subject(const unsigned char* der, int size);
/// The same bytes as a participant's GUID prefix carries them.
std::array<unsigned char, 6> guid_key_of(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);

}  // namespace velos::server

#include "server/security/Roster.hpp"

#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include <cstdio>
#include <memory>

#include "common/scene/SceneError.hpp"
#include "idl/transport/Invitation.hpp"
#include "idl/transport/Names.hpp"

namespace velos::server {

namespace fs = std::filesystem;

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
struct X509Free {
  void operator()(X509* x) const { X509_free(x); }
};
struct CrlFree {
  void operator()(X509_CRL* c) const { X509_CRL_free(c); }
};

std::unique_ptr<X509, X509Free> read_certificate(const fs::path& file) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(file.c_str(), "r"));
  X509* x = f ? PEM_read_X509(f.get(), nullptr, nullptr, nullptr) : nullptr;
  if (!x) throw scene::InputError(file.string(), 0, 0, "not a PEM certificate", "a certificate made by tools/velos-invite");
  return std::unique_ptr<X509, X509Free>(x);
}

std::unique_ptr<X509_CRL, CrlFree> read_crl(const fs::path& file) {
  if (!fs::is_regular_file(file)) return nullptr;
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(file.c_str(), "r"));
  X509_CRL* c = f ? PEM_read_X509_CRL(f.get(), nullptr, nullptr, nullptr) : nullptr;
  if (!c) throw scene::InputError(file.string(), 0, 0, "not a PEM revocation list", "the crl.pem of tools/velos-invite");
  return std::unique_ptr<X509_CRL, CrlFree>(c);
}

}  // namespace

std::array<unsigned char, 6> guid_key_of_subject(const unsigned char* der, int size) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(der, static_cast<std::size_t>(size), md, &length, EVP_sha256(), nullptr);
  std::array<unsigned char, 6> key{};
  for (std::size_t i = 0; i < key.size(); ++i) key[i] = md[i];
  key[5] &= 0xFE;  // 47 bits
  return key;
}

std::array<unsigned char, 6> guid_key_of(const eprosima::fastrtps::rtps::GuidPrefix_t& p) {
  // The prefix's first bit is a flag; the 47 after it are the digest's first 47.
  std::array<unsigned char, 6> key{};
  for (std::size_t i = 0; i < 5; ++i) key[i] = static_cast<unsigned char>((p.value[i] << 1) | (p.value[i + 1] >> 7));
  key[5] = static_cast<unsigned char>(p.value[5] << 1);
  return key;
}

Roster::Roster(fs::path dir) : dir_(std::move(dir)) {
  if (!transport::is_session_folder(dir_))
    throw scene::InputError(dir_.string(), 0, 0, "not a session folder (no people/ and ca/)",
                            "the folder made by tools/velos-invite init DIR");
  load();
}

fs::file_time_type Roster::stamp() const {
  // An invitation adds a folder under people/; a revocation rewrites crl.pem.
  std::error_code ec;
  auto t = fs::last_write_time(dir_ / "people", ec);
  const auto crl = fs::last_write_time(dir_ / "crl.pem", ec);
  if (!ec && crl > t) t = crl;
  return t;
}

void Roster::load() {
  const auto at = stamp();
  const auto crl = read_crl(dir_ / "crl.pem");
  std::vector<InvitedPerson> people;
  for (const auto& entry : fs::directory_iterator(dir_ / "people")) {
    if (!entry.is_directory() || !fs::is_regular_file(entry.path() / "invitation.yaml")) continue;
    const transport::Invitation inv = transport::load_invitation(entry.path());
    const auto cert = read_certificate(inv.files.certificate);
    unsigned char* der = nullptr;
    const int size = i2d_X509_NAME(X509_get_subject_name(cert.get()), &der);
    if (size <= 0) throw scene::InputError(inv.files.certificate.string(), 0, 0, "a certificate without a subject", "a certificate made by tools/velos-invite");
    InvitedPerson p;
    p.name = inv.name;
    p.role = inv.role;
    p.guid_key = guid_key_of_subject(der, size);
    OPENSSL_free(der);
    X509_REVOKED* revoked = nullptr;
    p.revoked = crl && X509_CRL_get0_by_cert(crl.get(), &revoked, cert.get()) == 1;
    people.push_back(std::move(p));
  }
  people_ = std::move(people);
  loaded_at_ = at;
}

std::string Roster::admit(Join& join, const eprosima::fastrtps::rtps::GuidPrefix_t& writer) {
  if (stamp() != loaded_at_) {
    try {
      load();
    } catch (const std::exception& e) {  // an invitation being written: the last roster stands
      std::fprintf(stderr, "velos-server: the session folder cannot be read again, keeping the last: %s\n", e.what());
    }
  }
  const auto key = guid_key_of(writer);
  for (const auto& p : people_) {
    if (p.guid_key != key) continue;
    if (p.revoked) return "the invitation of " + p.name + " has been revoked";
    const bool as_invited = p.role == transport::role_name(join.role()) ||
                            (p.role == "gateway" && join.role() == Role::ROLE_OBSERVER);
    if (!as_invited)
      return p.name + "'s certificate grants the role " + p.role + ", not " + transport::role_name(join.role());
    join.name(p.name);
    return {};
  }
  return "no invitation of this session matches the certificate of the DDS participant that sent it";
}

}  // namespace velos::server

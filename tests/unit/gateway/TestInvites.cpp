// Who may open the page: an invites file read with located errors, tokens compared in full.
#include <gtest/gtest.h>

#include "server/gateway/Invites.hpp"
#include "tests/support/TempFiles.hpp"

using namespace velos;
using velos::gateway::Invites;

namespace {

std::filesystem::path invites(const std::string& name, const std::string& text) {
  return velos::test::temp_file("invites", name, text, ".yaml");
}

void expect_error(const std::string& name, const std::string& text, int line, const std::string& says) {
  try {
    Invites::load(invites(name, text));
    FAIL() << name << ": no error";
  } catch (const scene::InputError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_TRUE(velos::test::mentions(e, says)) << e.what();
  }
}

}  // namespace

TEST(Invites, FindsEachPersonByTheirWholeToken) {
  const auto list = Invites::load(invites("ok", "invites:\n"
                                                "  - {token: aaaaaaaaaaaaaaaa1, name: Anna, role: designer}\n"
                                                "  - {token: bbbbbbbbbbbbbbbb2, name: Bosun, role: crew}\n"));
  ASSERT_EQ(list.list().size(), 2u);
  const auto anna = list.find("aaaaaaaaaaaaaaaa1");
  ASSERT_TRUE(anna);
  EXPECT_EQ(anna->name, "Anna");
  EXPECT_EQ(anna->role, Role::ROLE_DESIGNER);
  EXPECT_EQ(list.find("bbbbbbbbbbbbbbbb2")->role, Role::ROLE_CREW);
  EXPECT_FALSE(list.find("aaaaaaaaaaaaaaaa"));   // a prefix
  EXPECT_FALSE(list.find("aaaaaaaaaaaaaaaa12"));  // longer
  EXPECT_FALSE(list.find(""));
}

TEST(Invites, OpenToObserversLetsAnyoneWatchAndNobodyAct) {
  const auto open = Invites::open_to_observers();
  ASSERT_TRUE(open.find(""));
  EXPECT_EQ(open.find("")->role, Role::ROLE_OBSERVER);
}

TEST(Invites, BadFilesSayWhereAndWhat) {
  expect_error("short", "invites:\n  - {token: abc, name: A, role: crew}\n", 2, "too short");
  expect_error("chars", "invites:\n  - {token: 'aaaaaaaaaaaaaaaa aaaa', name: A, role: crew}\n", 2, "other characters");
  expect_error("twice", "invites:\n  - {token: aaaaaaaaaaaaaaaa1, name: A, role: crew}\n  - {token: aaaaaaaaaaaaaaaa1, name: B, role: crew}\n",
               3, "twice");
  expect_error("role", "invites:\n  - {token: aaaaaaaaaaaaaaaa1, name: A,\n     role: captain}\n", 3, "unknown role");
  expect_error("no name", "invites:\n  - {token: aaaaaaaaaaaaaaaa1, role: crew}\n", 2, "name");
  expect_error("empty", "invites: []\n", 1, "empty");
  expect_error("key", "invitations:\n  - {}\n", 1, "invitations");
}

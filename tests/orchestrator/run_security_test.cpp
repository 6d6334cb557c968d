#include "orchestrator/run_security.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace swarm::orchestrator {
namespace {

namespace fs = std::filesystem;

int Mode(const fs::path& p) {
  struct stat st {};
  return stat(p.c_str(), &st) == 0 ? static_cast<int>(st.st_mode & 0777) : -1;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class RunSecurityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bnl_run_security_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RunSecurityTest, OneOwnerOnlyIdentityPerRoleSignedByTheRunCaWhoseKeyIsGone) {
  const RunCredentials creds(dir_ / "security", 12, wire::RunGrants(2, true),
                             dir_ / "openssl.log");
  const fs::path sec = dir_ / "security";
  EXPECT_EQ(Mode(sec), 0700);
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(sec)) {
    EXPECT_EQ(Mode(e.path()), e.is_directory() ? 0700 : 0600) << e.path();
  }
  EXPECT_FALSE(fs::exists(sec / "ca_key.pem"));
  for (const char* role : {"orchestrator", "world", "agent_0", "agent_1", "learner"}) {
    const wire::SecurityFiles f = creds.For(role);
    EXPECT_TRUE(fs::exists(f.identity_certificate)) << role;
    EXPECT_TRUE(fs::exists(f.private_key)) << role;
    // The certificate verifies against the run's CA and names the role.
    const std::string verify = "openssl verify -CAfile " + f.identity_ca.string() + " " +
                               f.identity_certificate.string() + " > /dev/null 2>&1";
    EXPECT_EQ(std::system(verify.c_str()), 0) << role;
    const fs::path subject = dir_ / "subject.txt";
    const std::string print = "openssl x509 -noout -subject -in " +
                              f.identity_certificate.string() + " > " + subject.string();
    ASSERT_EQ(std::system(print.c_str()), 0);
    EXPECT_NE(Slurp(subject).find(std::string("CN = ") + role), std::string::npos) << role;
  }
  // Both documents carry the CA's signature over the text that was written.
  for (const char* doc : {"governance", "permissions"}) {
    const std::string verify = "openssl smime -verify -in " +
                               (sec / (std::string(doc) + ".p7s")).string() + " -CAfile " +
                               (sec / "ca_cert.pem").string() + " > /dev/null 2>&1";
    EXPECT_EQ(std::system(verify.c_str()), 0) << doc;
  }
  EXPECT_NE(Slurp(sec / "governance.xml").find("<id>12</id>"), std::string::npos);
  EXPECT_THROW(creds.For("agent_2"), std::out_of_range);
}

TEST_F(RunSecurityTest, RefusesAFolderThatHoldsCredentials) {
  const RunCredentials first(dir_ / "security", 1, wire::RunGrants(1, false),
                             dir_ / "openssl.log");
  EXPECT_THROW(RunCredentials(dir_ / "security", 1, wire::RunGrants(1, false),
                              dir_ / "openssl.log"),
               std::runtime_error);
}

}  // namespace
}  // namespace swarm::orchestrator

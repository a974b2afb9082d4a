// Keystores made by `rtgnav security`: SROS2's layout, certificates and signatures that
// Debian's openssl command (an independent implementation of the checks) accepts, and the
// participant's checks refusing each kind of bad file with its name.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "keystore.hpp"
#include "rtgnav_core/context.hpp"
#include "rtgnav_core/security.hpp"

namespace fs = std::filesystem;
namespace sec = rtgnav_tools::security;

namespace {

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int run(const std::string& command) { return std::system((command + " >/dev/null 2>&1").c_str()); }

class Keystore : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("rtgnav_keystore_" + std::to_string(getpid()));
    fs::remove_all(root_);
    keystore_ = (root_ / "keystore").string();
    setenv("ROS_DOMAIN_ID", "17", 1);
    sec::create_keystore(keystore_);
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path enclave(const std::string& name) const { return fs::path(keystore_) / "enclaves" / name.substr(1); }

  // The participant's check of `name`'s files: "" if they pass, else the error.
  std::string check(const std::string& name) const {
    try {
      rtgnav::validate_enclave_files(enclave(name).string());
      return "";
    } catch (const rtgnav::SecurityError& error) {
      return error.what();
    }
  }

  fs::path root_;
  std::string keystore_;
};

TEST_F(Keystore, LaidOutAsSros2LaysItOut) {
  const fs::path ks(keystore_);
  for (const char* file : {"public/ca.cert.pem", "private/ca.key.pem", "enclaves/governance.xml", "enclaves/governance.p7s"}) {
    EXPECT_TRUE(fs::is_regular_file(ks / file)) << file;
  }
  EXPECT_EQ("ca.cert.pem", fs::read_symlink(ks / "public/identity_ca.cert.pem").string());
  EXPECT_EQ("ca.cert.pem", fs::read_symlink(ks / "public/permissions_ca.cert.pem").string());
  EXPECT_EQ("ca.key.pem", fs::read_symlink(ks / "private/permissions_ca.key.pem").string());
  EXPECT_EQ(fs::perms::owner_read | fs::perms::owner_write, fs::status(ks / "private/ca.key.pem").permissions());
  EXPECT_NE(read(ks / "enclaves/governance.xml").find("<id>17</id>"), std::string::npos) << "ROS_DOMAIN_ID's domain";

  sec::create_enclave(keystore_, "/rtgnav/planner");
  const fs::path dir = enclave("/rtgnav/planner");
  EXPECT_EQ("../../../public/identity_ca.cert.pem", fs::read_symlink(dir / "identity_ca.cert.pem").string());
  EXPECT_EQ("../../governance.p7s", fs::read_symlink(dir / "governance.p7s").string());
  for (const std::string& name : rtgnav::enclave_file_names()) EXPECT_TRUE(fs::exists(dir / name)) << name;
  EXPECT_EQ((std::vector<std::string>{"/rtgnav/planner"}), sec::list_enclaves(keystore_));
  EXPECT_THROW(sec::create_keystore(keystore_), sec::KeystoreError) << "an existing keystore is kept";
  EXPECT_THROW(sec::create_enclave(keystore_, "rtgnav/planner"), sec::KeystoreError);
  EXPECT_THROW(sec::create_enclave((root_ / "none").string(), "/x"), sec::KeystoreError);
}

TEST_F(Keystore, TheOpensslCommandVerifiesItsCertificatesAndSignatures) {
  sec::create_enclave(keystore_, "/rtgnav/planner");
  const fs::path dir = enclave("/rtgnav/planner"), ca = fs::path(keystore_) / "public/ca.cert.pem";
  EXPECT_EQ(0, run("openssl verify -CAfile " + ca.string() + " " + (dir / "cert.pem").string()));
  EXPECT_EQ(0, run("openssl x509 -in " + (dir / "cert.pem").string() + " -noout -subject | grep -q 'CN = /rtgnav/planner'"));
  EXPECT_EQ(0, run("openssl x509 -in " + ca.string() + " -noout -text | grep -q 'CA:TRUE'"));
  EXPECT_EQ(0, run("openssl x509 -in " + (dir / "cert.pem").string() + " -noout -text | grep -q 'ASN1 OID: prime256v1'"));
  for (const fs::path& signed_file : {dir / "governance.p7s", dir / "permissions.p7s"}) {
    EXPECT_EQ(0, run("openssl smime -verify -text -CAfile " + ca.string() + " -in " + signed_file.string()))
        << signed_file;
  }
  EXPECT_EQ("", check("/rtgnav/planner"));
}

TEST_F(Keystore, PermissionsComeFromThePolicyAndLastAsLongAsTheCertificate) {
  sec::generate_artifacts(keystore_, {RTGNAV_CONFIG_DIR "/security/policy.xml"}, {"/extra"});
  const auto enclaves = sec::list_enclaves(keystore_);
  EXPECT_EQ(10u, enclaves.size());
  const std::string nmpc = read(enclave("/rtgnav/nmpc_tracker") / "permissions.xml");
  const std::string sim = read(enclave("/rtgnav/terrain_sim") / "permissions.xml");
  const auto sim_publish = sim.substr(sim.find("<publish>"), sim.find("</publish>") - sim.find("<publish>"));
  EXPECT_NE(nmpc.find("<topic>rt/cmd_vel</topic>"), std::string::npos);
  EXPECT_EQ(sim_publish.find("rt/cmd_vel"), std::string::npos) << "the simulator only subscribes to /cmd_vel";
  EXPECT_NE(read(enclave("/extra") / "permissions.xml").find("<topic>rt/*</topic>"), std::string::npos);
  // The grant's validity is the certificate's (openssl prints notAfter=Mon DD HH:MM:SS YYYY GMT).
  EXPECT_EQ(0, run("test \"$(date -u -d \"$(openssl x509 -in " + (enclave("/rtgnav/nmpc_tracker") / "cert.pem").string() +
                   " -noout -enddate | cut -d= -f2)\" +%Y-%m-%dT%H:%M:%S)\" = \"$(sed -n 's:.*<not_after>\\(.*\\)</not_after>.*:\\1:p' " +
                   (enclave("/rtgnav/nmpc_tracker") / "permissions.xml").string() + ")\""));
  EXPECT_EQ("", check("/rtgnav/nmpc_tracker"));
}

TEST_F(Keystore, TamperedPermissionsAreRefused) {
  sec::create_enclave(keystore_, "/rtgnav/power_budget");
  const fs::path signed_file = enclave("/rtgnav/power_budget") / "permissions.p7s";
  std::string text = read(signed_file);
  const auto at = text.find("<topic>rt/*</topic>");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 19, "<topic>rt/x</topic>");  // a narrower grant, still the signature is broken
  std::ofstream(signed_file, std::ios::trunc) << text;
  const std::string error = check("/rtgnav/power_budget");
  EXPECT_NE(error.find(signed_file.string() + ": its signature does not verify"), std::string::npos) << error;
}

TEST_F(Keystore, AnExpiredCertificateIsRefused) {
  const auto now = std::chrono::system_clock::now();
  sec::create_enclave(keystore_, "/rtgnav/old", sec::Validity{now - std::chrono::hours(48), now - std::chrono::hours(24)});
  const std::string error = check("/rtgnav/old");
  EXPECT_NE(error.find((enclave("/rtgnav/old") / "cert.pem").string() + ": certificate has expired"), std::string::npos)
      << error;
  const auto later = sec::Validity{now + std::chrono::hours(24), now + std::chrono::hours(48)};
  sec::create_enclave(keystore_, "/rtgnav/early", later);
  EXPECT_NE(check("/rtgnav/early").find("certificate is not yet valid"), std::string::npos) << check("/rtgnav/early");
}

TEST_F(Keystore, ACertificateFromAnotherCaOrAnotherKeyIsRefused) {
  const std::string other = (root_ / "other").string();
  sec::create_keystore(other);
  sec::create_enclave(other, "/rtgnav/planner");
  sec::create_enclave(keystore_, "/rtgnav/planner");
  sec::create_enclave(keystore_, "/rtgnav/nmpc_tracker");
  const fs::path planner = enclave("/rtgnav/planner");
  fs::copy_file(fs::path(other) / "enclaves/rtgnav/planner/cert.pem", planner / "cert.pem",
                fs::copy_options::overwrite_existing);
  // Both CAs are "CN=sros2CA", as SROS2 names every CA: the names match, the signature does not.
  EXPECT_NE(check("/rtgnav/planner").find(planner.string() + "/cert.pem: certificate signature failure"),
            std::string::npos) << check("/rtgnav/planner");
  const fs::path nmpc = enclave("/rtgnav/nmpc_tracker");
  fs::copy_file(planner / "key.pem", nmpc / "key.pem", fs::copy_options::overwrite_existing);
  EXPECT_NE(check("/rtgnav/nmpc_tracker").find(nmpc.string() + "/key.pem: not the private key of"), std::string::npos)
      << check("/rtgnav/nmpc_tracker");
}

TEST_F(Keystore, AContextWithABadEnclaveDoesNotStartAndSaysWhichFile) {
  const auto now = std::chrono::system_clock::now();
  sec::create_enclave(keystore_, "/rtgnav/old", sec::Validity{now - std::chrono::hours(48), now - std::chrono::hours(24)});
  setenv("ROS_LOCALHOST_ONLY", "1", 1);
  setenv("ROS_SECURITY_ENABLE", "true", 1);
  setenv("ROS_SECURITY_KEYSTORE", keystore_.c_str(), 1);
  for (const char* strategy : {"Enforce", "Permissive"}) {  // present but bad: refused in both
    setenv("ROS_SECURITY_STRATEGY", strategy, 1);
    rtgnav::ContextOptions options;
    options.arguments = {"--ros-args", "--enclave", "/rtgnav/old"};
    try {
      rtgnav::Context::make(options);
      ADD_FAILURE() << strategy << ": a context started with an expired certificate";
    } catch (const rtgnav::ContextError& error) {
      EXPECT_NE(std::string(error.what()).find("cert.pem: certificate has expired"), std::string::npos) << error.what();
    }
  }
  for (const char* name : {"ROS_SECURITY_ENABLE", "ROS_SECURITY_KEYSTORE", "ROS_SECURITY_STRATEGY"}) unsetenv(name);
}

}  // namespace

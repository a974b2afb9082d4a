// ROS 2's security environment, read as rcl reads it, and what a missing enclave does in
// each strategy. (Valid and broken enclaves: rtgnav_tools' keystore tests and tests/security.)
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "rtgnav_core/context.hpp"
#include "rtgnav_core/security.hpp"

namespace fs = std::filesystem;
using rtgnav::SecurityError;

namespace {

class SecurityEnvironment : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* name : kNames) unsetenv(name);
    keystore_ = fs::temp_directory_path() / ("rtgnav_security_settings_" + std::to_string(getpid()));
    fs::create_directories(keystore_ / "enclaves" / "rtgnav" / "planner");
  }
  void TearDown() override {
    for (const char* name : kNames) unsetenv(name);
    fs::remove_all(keystore_);
  }
  static constexpr const char* kNames[] = {"ROS_SECURITY_ENABLE", "ROS_SECURITY_STRATEGY", "ROS_SECURITY_KEYSTORE",
                                           "ROS_SECURITY_ENCLAVE_OVERRIDE"};
  fs::path keystore_;
};

TEST_F(SecurityEnvironment, OnlyExactlyTrueEnablesAndOnlyEnforceEnforces) {
  for (const char* value : {"True", "1", "yes", ""}) {
    setenv("ROS_SECURITY_ENABLE", value, 1);
    EXPECT_FALSE(rtgnav::security_settings_from_environment("").enabled) << value;
  }
  setenv("ROS_SECURITY_ENABLE", "true", 1);
  EXPECT_TRUE(rtgnav::security_settings_from_environment("").enabled);
  EXPECT_FALSE(rtgnav::security_settings_from_environment("").enforce);  // Permissive by default
  setenv("ROS_SECURITY_STRATEGY", "enforce", 1);
  EXPECT_FALSE(rtgnav::security_settings_from_environment("").enforce);
  setenv("ROS_SECURITY_STRATEGY", "Enforce", 1);
  EXPECT_TRUE(rtgnav::security_settings_from_environment("").enforce);
}

TEST_F(SecurityEnvironment, EnclaveFromOverrideThenArgumentThenRoot) {
  setenv("ROS_SECURITY_KEYSTORE", keystore_.c_str(), 1);
  auto settings = rtgnav::security_settings_from_environment("");
  EXPECT_EQ("/", settings.enclave);
  EXPECT_EQ((keystore_ / "enclaves").string(), settings.enclave_directory);
  settings = rtgnav::security_settings_from_environment("/rtgnav/planner");
  EXPECT_EQ("/rtgnav/planner", settings.enclave);
  EXPECT_EQ((keystore_ / "enclaves/rtgnav/planner").string(), settings.enclave_directory);
  setenv("ROS_SECURITY_ENCLAVE_OVERRIDE", "/rtgnav/tools", 1);
  settings = rtgnav::security_settings_from_environment("/rtgnav/planner");
  EXPECT_EQ("/rtgnav/tools", settings.enclave);
  setenv("ROS_SECURITY_ENCLAVE_OVERRIDE", "rtgnav/tools", 1);
  EXPECT_THROW(rtgnav::security_settings_from_environment(""), SecurityError);
}

TEST_F(SecurityEnvironment, OffMeansNoPropertiesAndNoWarning) {
  const auto security = rtgnav::participant_security(rtgnav::security_settings_from_environment(""));
  EXPECT_TRUE(security.properties.empty());
  EXPECT_TRUE(security.warning.empty());
}

TEST_F(SecurityEnvironment, EnforceRefusesWhatPermissiveOnlyWarnsAbout) {
  setenv("ROS_SECURITY_ENABLE", "true", 1);
  // No keystore at all.
  setenv("ROS_SECURITY_STRATEGY", "Enforce", 1);
  try {
    rtgnav::participant_security(rtgnav::security_settings_from_environment("/rtgnav/planner"));
    FAIL() << "Enforce without a keystore must refuse";
  } catch (const SecurityError& error) {
    EXPECT_NE(std::string(error.what()).find("ROS_SECURITY_KEYSTORE"), std::string::npos) << error.what();
  }
  // A keystore without the enclave's directory.
  setenv("ROS_SECURITY_KEYSTORE", keystore_.c_str(), 1);
  const std::string missing_dir = (keystore_ / "enclaves/rtgnav/nmpc_tracker").string();
  try {
    rtgnav::participant_security(rtgnav::security_settings_from_environment("/rtgnav/nmpc_tracker"));
    FAIL() << "Enforce without the enclave's directory must refuse";
  } catch (const SecurityError& error) {
    EXPECT_NE(std::string(error.what()).find("directory '" + missing_dir + "' does not exist"), std::string::npos)
        << error.what();
  }
  // The directory without its files: the first missing one is named.
  try {
    rtgnav::participant_security(rtgnav::security_settings_from_environment("/rtgnav/planner"));
    FAIL() << "Enforce without the enclave's files must refuse";
  } catch (const SecurityError& error) {
    EXPECT_NE(std::string(error.what()).find((keystore_ / "enclaves/rtgnav/planner/identity_ca.cert.pem").string()),
              std::string::npos)
        << error.what();
  }
  // Permissive: the same two run unsecured, with a warning saying why.
  setenv("ROS_SECURITY_STRATEGY", "Permissive", 1);
  for (const char* enclave : {"/rtgnav/nmpc_tracker", "/rtgnav/planner"}) {
    const auto security = rtgnav::participant_security(rtgnav::security_settings_from_environment(enclave));
    EXPECT_TRUE(security.properties.empty()) << enclave;
    EXPECT_NE(security.warning.find("running without security"), std::string::npos) << security.warning;
  }
}

TEST_F(SecurityEnvironment, FilesThatAreThereButNotCertificatesAreAnErrorInEitherStrategy) {
  setenv("ROS_SECURITY_ENABLE", "true", 1);
  setenv("ROS_SECURITY_KEYSTORE", keystore_.c_str(), 1);
  for (const std::string& name : rtgnav::enclave_file_names()) {
    std::ofstream(keystore_ / "enclaves/rtgnav/planner" / name) << "not a certificate\n";
  }
  try {
    rtgnav::participant_security(rtgnav::security_settings_from_environment("/rtgnav/planner"));
    FAIL() << "garbage files must be refused";
  } catch (const SecurityError& error) {
    EXPECT_NE(std::string(error.what()).find("identity_ca.cert.pem: not a PEM certificate"), std::string::npos)
        << error.what();
  }
}

TEST_F(SecurityEnvironment, AContextInEnforceWithoutItsEnclaveDoesNotStart) {
  setenv("ROS_LOCALHOST_ONLY", "1", 1);  // should it start after all, on loopback only
  setenv("ROS_SECURITY_ENABLE", "true", 1);
  setenv("ROS_SECURITY_STRATEGY", "Enforce", 1);
  setenv("ROS_SECURITY_KEYSTORE", keystore_.c_str(), 1);
  rtgnav::ContextOptions options;
  options.arguments = {"--ros-args", "--enclave", "/rtgnav/nmpc_tracker"};
  EXPECT_THROW(rtgnav::Context::make(options), rtgnav::ContextError);
}

}  // namespace

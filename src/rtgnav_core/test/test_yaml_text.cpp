// rtgnav::load_yaml_documents: yaml-cpp 0.7's documents without its infinite LoadAll and
// its silent null for text it cannot read (both found by fuzzing, tests/fuzz).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "rtgnav_core/parameter_file.hpp"
#include "rtgnav_core/yaml_text.hpp"

namespace {

int error_line(const std::string& text) {
  try {
    rtgnav::load_yaml_documents(text);
  } catch (const YAML::ParserException& error) {
    return error.mark.line + 1;
  }
  return 0;
}

}  // namespace

TEST(YamlText, DocumentsAreSplitAtTheirMarkersAndKeepTheirLines) {
  const auto documents = rtgnav::load_yaml_documents("# settings\na: 1\n---\nb: 2\n--- {c: 3}\n...\n");
  ASSERT_EQ(documents.size(), 3u);
  EXPECT_EQ(documents[0]["a"].as<int>(), 1);
  EXPECT_EQ(documents[1]["b"].as<int>(), 2);
  EXPECT_EQ(documents[2]["c"].as<int>(), 3);
  EXPECT_EQ(documents[1]["b"].Mark().line + 1, 4) << "a line of the whole text";
  EXPECT_TRUE(rtgnav::load_yaml_documents("# only a comment\n\n").empty());
  EXPECT_TRUE(rtgnav::load_yaml_document("").IsNull());
  EXPECT_TRUE(rtgnav::load_yaml_document("~  # null, written out\n").IsNull());
  EXPECT_EQ(rtgnav::load_yaml_documents("a: 1\n---\n").size(), 2u) << "an empty document after a marker";
  EXPECT_EQ(rtgnav::load_yaml_document("text: '--- not a marker'\n")["text"].as<std::string>(), "--- not a marker");
}

TEST(YamlText, TextThatReadsAsNothingIsAnErrorAtItsFirstCharacter) {
  EXPECT_EQ(error_line(",\n"), 1);  // yaml-cpp's Load: a null document; its LoadAll: for ever
  EXPECT_EQ(error_line("# comment\n,name: 1\n"), 2);
  EXPECT_EQ(error_line("a: 1\n---\n# two\n,b: 2\n"), 4);
  EXPECT_EQ(error_line("a: [1, 2"), 1) << "yaml-cpp's own syntax errors pass through";
}

// A directory opens as an empty stream: it must not read as an empty document.
TEST(YamlText, ADirectoryIsNoFile) {
  EXPECT_THROW(rtgnav::load_yaml_file(testing::TempDir()), YAML::BadFile);
  EXPECT_THROW(rtgnav::load_yaml_file(testing::TempDir() + "no_such_file.yaml"), YAML::BadFile);
}

// The parameter file that made load_parameter_file loop for ever (yaml-cpp's LoadAll),
// taking memory as it went: now an error naming the file and the line.
TEST(YamlText, AParameterFileWithAStrayCommaIsAnErrorNotAHang) {
  const std::string path = testing::TempDir() + "stray_comma_params.yaml";
  std::ofstream(path) << "# parameters\n,talker:\n  ros__parameters:\n    period_s: 0.5\n";
  try {
    rtgnav::load_parameter_file(path);
    ADD_FAILURE() << "no error";
  } catch (const rtgnav::ParameterFileError& error) {
    EXPECT_NE(std::string(error.what()).find(path + ":2:"), std::string::npos) << error.what();
  }
  std::remove(path.c_str());
}

// Reading YAML text with Debian's yaml-cpp 0.7 without its two traps, both found by fuzzing
// (tests/fuzz): YAML::LoadAll loops for ever, allocating, on a document it cannot parse (a
// stray ',' at the top: jbeder/yaml-cpp issue 1040, fixed after 0.7 by PR 1319), and
// YAML::Load returns a null document for the same text instead of an error, so a file
// of settings would silently read as empty. Here documents are split at their "---"
// markers (a marker at the start of a line always is one) and loaded one by one, and a
// null document from text that holds more than comments, markers or a null scalar is a
// YAML::ParserException at its first character, as yaml-cpp's own syntax errors are.
// Header-only, on yaml-cpp alone: the libraries that read configuration use it too.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace rtgnav {
namespace yaml_text_detail {

inline bool starts_marker(const std::string& text, size_t line_start, const char* marker) {
  if (text.compare(line_start, 3, marker) != 0) return false;
  const size_t after = line_start + 3;
  return after >= text.size() || std::isspace(static_cast<unsigned char>(text[after]));
}

// The first character of the document that is not space, a comment, a directive or a marker.
inline size_t first_content(const std::string& text, size_t begin, size_t end) {
  size_t at = begin;
  while (at < end) {
    const size_t line_end = std::min(text.find('\n', at), end);
    const bool at_line_start = at == 0 || text[at - 1] == '\n';
    if (at_line_start && (text[at] == '%' || starts_marker(text, at, "---") || starts_marker(text, at, "..."))) {
      at = text[at] == '%' ? line_end : at + 3;
      continue;
    }
    const unsigned char c = static_cast<unsigned char>(text[at]);
    if (c == '#') {
      at = line_end;
    } else if (std::isspace(c)) {
      ++at;
    } else {
      return at;
    }
  }
  return std::string::npos;
}

inline bool is_null_scalar(const std::string& text, size_t at, size_t end) {
  size_t stop = at;
  while (stop < end && !std::isspace(static_cast<unsigned char>(text[stop])) && text[stop] != '#') ++stop;
  const std::string word = text.substr(at, stop - at);
  return (word == "~" || word == "null" || word == "Null" || word == "NULL") &&
         first_content(text, stop, end) == std::string::npos;
}

inline YAML::Mark mark_at(const std::string& text, size_t at) {
  YAML::Mark mark;
  mark.pos = static_cast<int>(at);
  const size_t line_start = text.rfind('\n', at == 0 ? 0 : at - 1);
  mark.line = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  mark.column = static_cast<int>(line_start == std::string::npos || at == 0 ? at : at - line_start - 1);
  return mark;
}

}  // namespace yaml_text_detail

// Every document of the text, in order; an empty text is no document. Throws
// YAML::ParserException (with its mark: line and column in the whole text).
inline std::vector<YAML::Node> load_yaml_documents(const std::string& text) {
  using namespace yaml_text_detail;
  std::vector<size_t> starts{0};
  for (size_t line = 0; line < text.size(); line = text.find('\n', line) + 1) {
    if (line > 0 && starts_marker(text, line, "---")) starts.push_back(line);
    if (text.find('\n', line) == std::string::npos) break;
  }
  std::vector<YAML::Node> documents;
  for (size_t i = 0; i < starts.size(); ++i) {
    const size_t begin = starts[i], end = i + 1 < starts.size() ? starts[i + 1] : text.size();
    const size_t content = first_content(text, begin, end);
    if (content == std::string::npos) {
      if (i > 0) documents.emplace_back();  // "---" alone: an empty document, as yaml-cpp reads it
      continue;
    }
    // Newlines in front keep yaml-cpp's marks on the lines of the whole text.
    const std::string padded = std::string(static_cast<size_t>(std::count(text.begin(), text.begin() + static_cast<long>(begin), '\n')), '\n') +
                               text.substr(begin, end - begin);
    YAML::Node document = YAML::Load(padded);
    if (document.IsNull() && !is_null_scalar(text, content, end)) {
      throw YAML::ParserException(mark_at(text, content), std::string("the document cannot be read from its '") +
                                                              text[content] + "' on");
    }
    documents.push_back(document);
  }
  return documents;
}

// The single document of the text (null for an empty text). Throws as above.
inline YAML::Node load_yaml_document(const std::string& text) {
  const std::vector<YAML::Node> documents = load_yaml_documents(text);
  return documents.empty() ? YAML::Node() : documents.front();
}

// The whole text of a file; YAML::BadFile when it cannot be read. A directory too: an
// ifstream opens one and reads it as empty, which would load as an empty document.
inline std::string read_yaml_text_file(const std::string& path) {
  std::error_code ignored;
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path, ignored)) throw YAML::BadFile(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The single document of a file; YAML::BadFile when it cannot be read.
inline YAML::Node load_yaml_file(const std::string& path) { return load_yaml_document(read_yaml_text_file(path)); }

}  // namespace rtgnav

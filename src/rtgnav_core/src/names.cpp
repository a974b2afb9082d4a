// ROS 2 name rules as rcl/rmw apply them: validation, expansion, remapping.
#include "rtgnav_core/names.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace rtgnav {
namespace {

constexpr std::size_t kNodeNameMaxLength = 255;                       // RMW_NODE_NAME_MAX_NAME_LENGTH
constexpr std::size_t kTopicNameMaxLength = 255 - 8;                  // 8 reserved for DDS prefixes
constexpr std::size_t kNamespaceMaxLength = kTopicNameMaxLength - 2;  // leaves room for "/x"

// Where a name breaks a rule, and which rule.
struct Violation {
  std::string reason;
  std::size_t index;
};
using Check = std::optional<Violation>;

// ASCII only: rcutils_isalnum_no_locale ignores the locale, so must we.
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_name_char(char c) { return is_alpha(c) || is_digit(c) || c == '_'; }

std::string quoted(const std::string& text) { return "'" + text + "'"; }

std::string describe(const std::string& kind, const std::string& name, const Violation& violation) {
  return "invalid " + kind + " " + quoted(name) + ": " + violation.reason + " (at index " +
         std::to_string(violation.index) + ")";
}

void require(const Check& check, const std::string& kind, const std::string& name) {
  if (check) throw NameError(describe(kind, name, *check));
}

// rmw_validate_node_name.
Check check_node_name(const std::string& name) {
  if (name.empty()) return Violation{"must not be empty", 0};
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (!is_name_char(name[i])) {
      return Violation{"must contain only alphanumerics and '_'", i};
    }
  }
  if (is_digit(name[0])) return Violation{"must not start with a number", 0};
  if (name.size() > kNodeNameMaxLength) {
    return Violation{"must not be longer than " + std::to_string(kNodeNameMaxLength) + " characters",
                     kNodeNameMaxLength - 1};
  }
  return std::nullopt;
}

// rmw_validate_full_topic_name; namespaces share the rules with a shorter limit.
Check check_fully_qualified_name(const std::string& name, std::size_t max_length) {
  if (name.empty()) return Violation{"must not be empty", 0};
  if (name[0] != '/') return Violation{"must be absolute (start with '/')", 0};
  if (name.back() == '/') return Violation{"must not end with '/'", name.size() - 1};
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (!is_name_char(name[i]) && name[i] != '/') {
      return Violation{"must contain only alphanumerics, '_' and '/'", i};
    }
  }
  for (std::size_t i = 0; i + 1 < name.size(); ++i) {
    if (name[i] != '/') continue;
    if (name[i + 1] == '/') return Violation{"must not contain repeated '/'", i + 1};
    if (is_digit(name[i + 1])) return Violation{"tokens must not start with a number", i + 1};
  }
  if (name.size() > max_length) {
    return Violation{"must not be longer than " + std::to_string(max_length) + " characters", max_length - 1};
  }
  return std::nullopt;
}

// rmw_validate_namespace: "/" alone is the root namespace.
Check check_namespace(const std::string& node_namespace) {
  if (node_namespace == "/") return std::nullopt;
  return check_fully_qualified_name(node_namespace, kNamespaceMaxLength);
}

// rcl_validate_topic_name, in rcl's order of checks, plus "//" (rcl finds it only after
// expansion, which keeps every "//" of the input). Unlike rcl it also rejects "~x" of two
// characters, which rcl lets through by an off-by-one.
Check check_topic_name_as_written(const std::string& topic) {
  const std::string bad_substitution = "substitution names must contain only alphanumerics and '_'";
  if (topic.empty()) return Violation{"must not be empty", 0};
  if (is_digit(topic[0])) return Violation{"tokens must not start with a number", 0};
  if (topic.back() == '/') return Violation{"must not end with '/'", topic.size() - 1};

  bool in_substitution = false;
  std::size_t opening_brace = 0;
  for (std::size_t i = 0; i < topic.size(); ++i) {
    const char c = topic[i];
    if (is_alpha(c) || c == '_') continue;
    if (is_digit(c)) {
      if (in_substitution && i == opening_brace + 1) {
        return Violation{"substitution names must not start with a number", i};
      }
    } else if (c == '/') {
      if (in_substitution) return Violation{bad_substitution, i};
    } else if (c == '~') {
      if (i != 0) return Violation{"'~' is allowed only as the first character", i};
    } else if (c == '{') {
      if (in_substitution) return Violation{bad_substitution, i};
      in_substitution = true;
      opening_brace = i;
    } else if (c == '}') {
      if (!in_substitution) return Violation{"must not have unmatched curly braces", i};
      in_substitution = false;
    } else {
      if (in_substitution) return Violation{bad_substitution, i};
      return Violation{"must contain only alphanumerics, '_', '/', '~', '{' and '}'", i};
    }
  }
  if (in_substitution) return Violation{"must not have unmatched curly braces", opening_brace};

  if (topic[0] == '~' && topic.size() > 1 && topic[1] != '/') {
    return Violation{"'~' must be followed by '/'", 1};
  }
  for (std::size_t i = 0; i + 1 < topic.size(); ++i) {
    if (topic[i] != '/') continue;
    if (topic[i + 1] == '/') return Violation{"must not contain repeated '/'", i + 1};
    if (is_digit(topic[i + 1])) return Violation{"tokens must not start with a number", i + 1};
  }
  return std::nullopt;
}

// "/ns" + "x" -> "/ns/x"; the root namespace needs no separator.
std::string join(const std::string& node_namespace, const std::string& relative_name) {
  return node_namespace == "/" ? "/" + relative_name : node_namespace + "/" + relative_name;
}

// ---- remap rule lexer: the lexemes of rcl's lexer.c that a rule can contain ----

enum class Lexeme {
  Token,
  ForwardSlash,
  TildeSlash,
  UrlTopic,
  UrlService,
  Colon,
  Separator,
  Node,
  Namespace,
  Wildcard,
  Backreference,
  End,
  Invalid
};

struct LexemeSpan {
  Lexeme kind;
  std::size_t begin;
  std::size_t length;
};

bool text_starts_with(const std::string& text, std::size_t position, const std::string& prefix) {
  return text.compare(position, prefix.size(), prefix) == 0;
}

LexemeSpan lex_at(const std::string& text, std::size_t position) {
  auto span = [position](Lexeme kind, std::size_t length) { return LexemeSpan{kind, position, length}; };
  if (position >= text.size()) return span(Lexeme::End, 0);
  const char c = text[position];
  if (text_starts_with(text, position, "rostopic://")) return span(Lexeme::UrlTopic, 11);
  if (text_starts_with(text, position, "rosservice://")) return span(Lexeme::UrlService, 13);
  if (text_starts_with(text, position, "~/")) return span(Lexeme::TildeSlash, 2);
  if (text_starts_with(text, position, ":=")) return span(Lexeme::Separator, 2);
  if (c == ':') return span(Lexeme::Colon, 1);
  if (c == '/') return span(Lexeme::ForwardSlash, 1);
  if (text_starts_with(text, position, "**")) return span(Lexeme::Wildcard, 2);
  if (c == '*') return span(Lexeme::Wildcard, 1);
  if (c == '\\' && position + 1 < text.size() && text[position + 1] >= '1' && text[position + 1] <= '9') {
    return span(Lexeme::Backreference, 2);
  }
  // A leading "__" is reserved: only __node, __name and __ns exist.
  if (text_starts_with(text, position, "__")) {
    if (text_starts_with(text, position, "__node") || text_starts_with(text, position, "__name")) {
      return span(Lexeme::Node, 6);
    }
    if (text_starts_with(text, position, "__ns")) return span(Lexeme::Namespace, 4);
    return span(Lexeme::Invalid, 1);
  }
  if (is_alpha(c) || c == '_') {
    // As rcl's lexer: a second '_' in a row ends the token (after the first one).
    std::size_t length = 1;
    while (position + length < text.size()) {
      const char next = text[position + length];
      const bool follows_underscore = text[position + length - 1] == '_';
      if (!(is_alpha(next) || is_digit(next) || (next == '_' && !follows_underscore))) break;
      ++length;
    }
    return span(Lexeme::Token, length);
  }
  return span(Lexeme::Invalid, 1);
}

// Recursive descent over rcl's remap grammar:
//   rule      := [token ':'] ( '__node' ':=' token | '__ns' ':=' namespace | name_remap ) EOF
//   name_remap:= ['rostopic://'] name ':=' name
//   name      := ['/' | '~/'] token ('/' token)*
//   namespace := '/' (token '/'?)*
class RemapRuleParser {
 public:
  explicit RemapRuleParser(const std::string& rule_text) : text_(rule_text) {}

  RemapRule parse() {
    RemapRule rule;
    if (text_.empty()) fail("must not be empty", 0);
    const LexemeSpan first = peek();
    if (first.kind == Lexeme::Token && lex_at(text_, first.begin + first.length).kind == Lexeme::Colon) {
      rule.node_name = text_of(take());
      take();  // ':'
    }
    switch (peek().kind) {
      case Lexeme::Node:
        parse_node_name_replacement(rule);
        break;
      case Lexeme::Namespace:
        parse_namespace_replacement(rule);
        break;
      default:
        parse_name_remap(rule);
        break;
    }
    expect(Lexeme::End, "expected the end of the rule");
    return rule;
  }

 private:
  LexemeSpan peek() const { return lex_at(text_, position_); }
  LexemeSpan take() {
    const LexemeSpan span = peek();
    position_ = span.begin + span.length;
    return span;
  }
  std::string text_of(const LexemeSpan& span) const { return text_.substr(span.begin, span.length); }

  [[noreturn]] void fail(const std::string& reason, std::size_t index) const {
    throw NameError(describe("remap rule", text_, Violation{reason, index}));
  }
  // Names what was found instead, so "f oo:=bar" says "found ' '".
  [[noreturn]] void fail_here(const std::string& expectation) const {
    const LexemeSpan span = peek();
    const std::string found =
        span.kind == Lexeme::End ? "the end of the rule" : quoted(text_.substr(span.begin, 1));
    fail(expectation + ", found " + found, span.begin);
  }
  LexemeSpan expect(Lexeme kind, const std::string& expectation) {
    if (peek().kind != kind) fail_here(expectation);
    return take();
  }

  void parse_node_name_replacement(RemapRule& rule) {
    take();  // __node
    expect(Lexeme::Separator, "expected ':=' after '__node'");
    const LexemeSpan name = expect(Lexeme::Token, "expected the new node name");
    rule.kind = RemapRule::Kind::NodeName;
    rule.to = text_of(name);
    if (const Check check = check_node_name(rule.to))
      fail("new node name " + check->reason, name.begin + check->index);
  }

  void parse_namespace_replacement(RemapRule& rule) {
    take();  // __ns
    expect(Lexeme::Separator, "expected ':=' after '__ns'");
    const std::size_t begin = position_;
    expect(Lexeme::ForwardSlash, "expected a fully qualified namespace (starting with '/')");
    // Take every '/' and token (two tokens in a row cannot join) so that the namespace check
    // below, not the grammar, explains a "//".
    Lexeme previous = Lexeme::ForwardSlash;
    for (Lexeme kind = peek().kind;
         kind == Lexeme::ForwardSlash || (kind == Lexeme::Token && previous != kind); kind = peek().kind) {
      previous = take().kind;
    }
    rule.kind = RemapRule::Kind::Namespace;
    rule.to = text_.substr(begin, position_ - begin);
    // rcl's grammar lets "/a/" through, and node creation then fails on it: fail here instead.
    if (const Check check = check_namespace(rule.to))
      fail("new namespace " + check->reason, begin + check->index);
  }

  void parse_name_remap(RemapRule& rule) {
    if (peek().kind == Lexeme::UrlService) {
      fail("service remapping ('rosservice://') is not supported: rtgnav has no services", position_);
    }
    if (peek().kind == Lexeme::UrlTopic) take();
    rule.kind = RemapRule::Kind::Topic;
    rule.from = parse_name();
    expect(Lexeme::Separator, "expected ':='");
    rule.to = parse_name();
  }

  std::string parse_name() {
    const std::size_t begin = position_;
    if (peek().kind == Lexeme::ForwardSlash || peek().kind == Lexeme::TildeSlash) take();
    parse_name_token();
    while (peek().kind == Lexeme::ForwardSlash) {
      take();
      parse_name_token();
    }
    return text_.substr(begin, position_ - begin);
  }

  void parse_name_token() {
    const Lexeme kind = peek().kind;
    if (kind == Lexeme::Token) {
      take();
      return;
    }
    if (kind == Lexeme::Wildcard) fail("wildcards ('*', '**') are not supported", position_);
    if (kind == Lexeme::Backreference) fail("backreferences ('\\1'..'\\9') are not supported", position_);
    fail_here("expected a name token ([A-Za-z_][A-Za-z0-9_]*)");
  }

  const std::string& text_;
  std::size_t position_ = 0;
};

}  // namespace

void validate_node_name(const std::string& node_name) {
  require(check_node_name(node_name), "node name", node_name);
}

void validate_namespace(const std::string& node_namespace) {
  require(check_namespace(node_namespace), "namespace", node_namespace);
}

void validate_topic_name(const std::string& topic_name) {
  require(check_topic_name_as_written(topic_name), "topic name", topic_name);
}

void validate_full_topic_name(const std::string& topic_name) {
  require(check_fully_qualified_name(topic_name, kTopicNameMaxLength), "topic name", topic_name);
}

std::string normalize_namespace(const std::string& node_namespace) {
  std::string normalized = node_namespace;
  if (normalized.empty() || normalized[0] != '/') normalized = "/" + normalized;
  if (const Check check = check_namespace(normalized)) {
    const std::string shown = normalized == node_namespace
                                  ? quoted(node_namespace)
                                  : quoted(node_namespace) + " (as " + quoted(normalized) + ")";
    throw NameError("invalid namespace " + shown + ": " + check->reason + " (at index " +
                    std::to_string(check->index) + ")");
  }
  return normalized;
}

std::string fully_qualified_node_name(const std::string& node_namespace, const std::string& node_name) {
  validate_namespace(node_namespace);
  validate_node_name(node_name);
  return join(node_namespace, node_name);
}

std::string expand_topic_name(const std::string& topic_name, const std::string& node_name,
                              const std::string& node_namespace) {
  validate_topic_name(topic_name);
  validate_node_name(node_name);
  validate_namespace(node_namespace);

  // One pass over the name as written, so an unknown substitution is reported where written.
  std::string expanded;
  std::size_t i = 0;
  if (topic_name[0] == '~') {
    expanded = join(node_namespace, node_name);
    i = 1;
  }
  while (i < topic_name.size()) {
    if (topic_name[i] != '{') {
      expanded += topic_name[i++];
      continue;
    }
    const std::size_t closing = topic_name.find('}', i);  // validation guarantees one
    const std::string substitution = topic_name.substr(i, closing - i + 1);
    if (substitution == "{node}") {
      expanded += node_name;
    } else if (substitution == "{ns}" || substitution == "{namespace}") {
      expanded += node_namespace;
    } else {
      throw NameError(
          describe("topic name", topic_name, Violation{"unknown substitution " + quoted(substitution), i}));
    }
    i = closing + 1;
  }
  if (expanded[0] != '/') expanded = join(node_namespace, expanded);

  if (const Check check = check_fully_qualified_name(expanded, kTopicNameMaxLength)) {
    throw NameError("invalid topic name " + quoted(topic_name) + ": expands to " + quoted(expanded) +
                    ", which " + check->reason + " (at index " + std::to_string(check->index) + ")");
  }
  return expanded;
}

RemapRule parse_remap_rule(const std::string& rule_text) { return RemapRuleParser(rule_text).parse(); }

std::string remap_topic_name(const std::string& expanded_topic_name, const std::vector<RemapRule>& rules,
                             const std::string& node_name, const std::string& node_namespace) {
  // rcl stops on a bad node name or namespace rather than skipping every rule.
  validate_node_name(node_name);
  validate_namespace(node_namespace);
  for (const RemapRule& rule : rules) {
    if (rule.kind != RemapRule::Kind::Topic) continue;
    if (!rule.node_name.empty() && rule.node_name != node_name) continue;
    std::string expanded_match;
    try {
      expanded_match = expand_topic_name(rule.from, node_name, node_namespace);
    } catch (const NameError&) {
      continue;  // as rcl: a rule whose match cannot be expanded for this node is skipped
    }
    if (expanded_match == expanded_topic_name) {
      return expand_topic_name(rule.to, node_name, node_namespace);
    }
  }
  return expanded_topic_name;
}

std::string remap_node_name(const std::string& node_name, const std::vector<RemapRule>& rules) {
  for (const RemapRule& rule : rules) {
    if (rule.kind == RemapRule::Kind::NodeName && (rule.node_name.empty() || rule.node_name == node_name)) {
      return rule.to;
    }
  }
  return node_name;
}

std::string remap_namespace(const std::string& node_namespace, const std::string& original_node_name,
                            const std::vector<RemapRule>& rules) {
  for (const RemapRule& rule : rules) {
    if (rule.kind == RemapRule::Kind::Namespace &&
        (rule.node_name.empty() || rule.node_name == original_node_name)) {
      return rule.to;
    }
  }
  return node_namespace;
}

std::string dds_topic_name(const std::string& fully_qualified_topic_name) {
  validate_full_topic_name(fully_qualified_topic_name);
  return "rt" + fully_qualified_topic_name;
}

}  // namespace rtgnav

// ROS 2 name rules, case for case against rcl's and rmw's own tests
// (test_validate_topic_name, test_expand_topic_name, test_remap, test_arguments,
// rmw's test_validate_*) and the design article "Topic and Service names".
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "rtgnav_core/names.hpp"

namespace rtgnav {
namespace {

// Passes when `action` throws a NameError whose what() is exactly `expected_message`.
::testing::AssertionResult throws_name_error(const std::function<void()>& action,
                                             const std::string& expected_message) {
  try {
    action();
  } catch (const NameError& error) {
    if (error.what() == expected_message) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "message was\n  " << error.what() << "\nexpected\n  " << expected_message;
  }
  return ::testing::AssertionFailure() << "no NameError thrown; expected\n  " << expected_message;
}

std::string message(const std::string& kind, const std::string& name, const std::string& reason,
                    size_t index) {
  return "invalid " + kind + " '" + name + "': " + reason + " (at index " + std::to_string(index) + ")";
}

struct InvalidName {
  std::string name;
  std::string reason;
  size_t index;
};

const std::string kNodeNameChars = "must contain only alphanumerics and '_'";
const std::string kFullNameChars = "must contain only alphanumerics, '_' and '/'";
const std::string kTopicChars = "must contain only alphanumerics, '_', '/', '~', '{' and '}'";
const std::string kSubstitutionChars = "substitution names must contain only alphanumerics and '_'";
const std::string kTokenNumber = "tokens must not start with a number";

// ---------------------------------------------------------------- node names

TEST(NodeName, ValidNamesPass) {
  for (const std::string& name :
       {std::string("my_node"), std::string("MyNode"), std::string("_private"), std::string("node42"),
        std::string("a"), std::string("node__double"), std::string(255, 'n')}) {
    SCOPED_TRACE(name);
    EXPECT_NO_THROW(validate_node_name(name));
  }
}

TEST(NodeName, InvalidNamesNameTheReason) {
  const std::vector<InvalidName> cases = {
      {"", "must not be empty", 0},
      {"my-node", kNodeNameChars, 2},
      {"my node", kNodeNameChars, 2},
      {"/invalid_node", kNodeNameChars, 0},
      {"node.name", kNodeNameChars, 4},
      {"ns/node", kNodeNameChars, 2},
      {"42node", "must not start with a number", 0},
      {"4", "must not start with a number", 0},
      {std::string(256, 'n'), "must not be longer than 255 characters", 254},
  };
  for (const InvalidName& invalid : cases) {
    SCOPED_TRACE(invalid.name);
    EXPECT_TRUE(throws_name_error([&] { validate_node_name(invalid.name); },
                                  message("node name", invalid.name, invalid.reason, invalid.index)));
  }
}

// ---------------------------------------------------------------- namespaces

TEST(Namespace, ValidNamespacesPass) {
  for (const std::string& node_namespace :
       {std::string("/"), std::string("/basename_only"), std::string("/with_one/child"),
        std::string("/with_number123/child"), std::string("/_private/thing"), "/" + std::string(244, 'n')}) {
    SCOPED_TRACE(node_namespace);
    EXPECT_NO_THROW(validate_namespace(node_namespace));
  }
}

TEST(Namespace, InvalidNamespacesNameTheReason) {
  const std::vector<InvalidName> cases = {
      {"", "must not be empty", 0},
      {"not/absolute", "must be absolute (start with '/')", 0},
      {"/with/trailing/slash/", "must not end with '/'", 20},
      {"/with/$/special", kFullNameChars, 6},
      {"/white space", kFullNameChars, 6},
      {"/repeated//slashes", "must not contain repeated '/'", 10},
      {"/starts/with/1number", kTokenNumber, 13},
      {"/~/private", kFullNameChars, 1},
      {"/" + std::string(245, 'n'), "must not be longer than 245 characters", 244},
  };
  for (const InvalidName& invalid : cases) {
    SCOPED_TRACE(invalid.name);
    EXPECT_TRUE(throws_name_error([&] { validate_namespace(invalid.name); },
                                  message("namespace", invalid.name, invalid.reason, invalid.index)));
  }
}

TEST(Namespace, NormalizeAddsTheLeadingSlashAsRclDoes) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "/"}, {"/", "/"}, {"ns", "/ns"}, {"/ns", "/ns"}, {"a/b", "/a/b"}, {"/a/b", "/a/b"},
  };
  for (const auto& [given, normalized] : cases) {
    SCOPED_TRACE(given);
    EXPECT_EQ(normalized, normalize_namespace(given));
  }
}

TEST(Namespace, NormalizeRejectsWhatIsStillInvalidAndShowsBothForms) {
  EXPECT_TRUE(throws_name_error([] { normalize_namespace("ns/"); },
                                "invalid namespace 'ns/' (as '/ns/'): must not end with '/' (at index 3)"));
  EXPECT_TRUE(throws_name_error([] { normalize_namespace("/ns//x"); },
                                "invalid namespace '/ns//x': must not contain repeated '/' (at index 4)"));
  EXPECT_TRUE(throws_name_error([] { normalize_namespace("1ns"); },
                                "invalid namespace '1ns' (as '/1ns'): " + kTokenNumber + " (at index 1)"));
  EXPECT_TRUE(
      throws_name_error([] { normalize_namespace("my-ns"); },
                        "invalid namespace 'my-ns' (as '/my-ns'): " + kFullNameChars + " (at index 3)"));
}

TEST(Namespace, FullyQualifiedNodeName) {
  EXPECT_EQ("/ns/node", fully_qualified_node_name("/ns", "node"));
  EXPECT_EQ("/node", fully_qualified_node_name("/", "node"));
  EXPECT_EQ("/a/b/talker", fully_qualified_node_name("/a/b", "talker"));
  EXPECT_TRUE(throws_name_error([] { fully_qualified_node_name("ns", "node"); },
                                message("namespace", "ns", "must be absolute (start with '/')", 0)));
  EXPECT_TRUE(throws_name_error([] { fully_qualified_node_name("/ns", "bad-name"); },
                                message("node name", "bad-name", kNodeNameChars, 3)));
}

// ---------------------------------------------------------------- topic names as written

TEST(TopicName, ValidNamesAsWrittenPass) {
  // rcl test_validate_topic_name, and the design article's examples.
  // clang-format off
  const char* const valid_topics[] = {
      "foo", "abc123", "_foo", "Foo", "BAR", "~", "foo/bar", "~/foo", "{foo}_bar", "foo/{ping}/bar",
      "foo/_bar", "foo_/bar", "foo_", "/foo", "/bar/baz", "/_private/thing",
      "/public_namespace/_private/thing", "{foo1}", "{foo_bar}", "{_bar}", "{node}", "~/{ns}/x"};
  // clang-format on
  for (const char* topic : valid_topics) {
    SCOPED_TRACE(topic);
    EXPECT_NO_THROW(validate_topic_name(topic));
  }
}

TEST(TopicName, InvalidNamesAsWrittenNameTheReasonAndIndex) {
  // Names and indices from rcl's test_validate_topic_name; "//" and "~a" as documented.
  const std::vector<InvalidName> cases = {
      {"123abc", kTokenNumber, 0},
      {"123", kTokenNumber, 0},
      {" ", kTopicChars, 0},
      {"foo bar", kTopicChars, 3},
      {"/~", "'~' is allowed only as the first character", 1},
      {"~foo", "'~' must be followed by '/'", 1},
      {"~a", "'~' must be followed by '/'", 1},
      {"foo~", "'~' is allowed only as the first character", 3},
      {"foo~/bar", "'~' is allowed only as the first character", 3},
      {"foo/~bar", "'~' is allowed only as the first character", 4},
      {"foo/~/bar", "'~' is allowed only as the first character", 4},
      {"foo/", "must not end with '/'", 3},
      {"/", "must not end with '/'", 0},
      {"~/", "must not end with '/'", 1},
      {"", "must not be empty", 0},
      {"foo/123bar", kTokenNumber, 4},
      {"foo/bar}/baz", "must not have unmatched curly braces", 7},
      {"foo/{bar", "must not have unmatched curly braces", 4},
      {"{$}", kSubstitutionChars, 1},
      {"{{bar}_baz}", kSubstitutionChars, 1},
      {"foo/{bar/baz}", kSubstitutionChars, 8},
      {"{1foo}", "substitution names must not start with a number", 1},
      {"foo//bar", "must not contain repeated '/'", 4},
      {"foo.bar", kTopicChars, 3},
  };
  for (const InvalidName& invalid : cases) {
    SCOPED_TRACE(invalid.name);
    EXPECT_TRUE(throws_name_error([&] { validate_topic_name(invalid.name); },
                                  message("topic name", invalid.name, invalid.reason, invalid.index)));
  }
}

TEST(TopicName, FullyQualifiedNames) {
  EXPECT_NO_THROW(validate_full_topic_name("/chatter"));
  EXPECT_NO_THROW(validate_full_topic_name("/a/b_c/D9"));
  EXPECT_NO_THROW(validate_full_topic_name("/" + std::string(246, 't')));  // 247 in all
  const std::vector<InvalidName> cases = {
      {"", "must not be empty", 0},
      {"chatter", "must be absolute (start with '/')", 0},
      {"/chatter/", "must not end with '/'", 8},
      {"/cha tter", kFullNameChars, 4},
      {"/{ns}", kFullNameChars, 1},
      {"/a//b", "must not contain repeated '/'", 3},
      {"/a/1b", kTokenNumber, 3},
      {"/" + std::string(247, 't'), "must not be longer than 247 characters", 246},
  };
  for (const InvalidName& invalid : cases) {
    SCOPED_TRACE(invalid.name);
    EXPECT_TRUE(throws_name_error([&] { validate_full_topic_name(invalid.name); },
                                  message("topic name", invalid.name, invalid.reason, invalid.index)));
  }
}

// ---------------------------------------------------------------- expansion

struct Expansion {
  std::string topic;
  std::string node_name;
  std::string node_namespace;
  std::string expected;
};

TEST(ExpandTopicName, RclCasesAndTheDesignArticle) {
  const std::vector<Expansion> cases = {
      // rcl test_expand_topic_name, various_valid_topics
      {"/chatter", "my_node", "/my_ns", "/chatter"},
      {"chatter", "my_node", "/my_ns", "/my_ns/chatter"},
      {"{node}/chatter", "my_node", "/my_ns", "/my_ns/my_node/chatter"},
      {"/{node}", "my_node", "/my_ns", "/my_node"},
      {"{node}", "my_node", "/my_ns", "/my_ns/my_node"},
      {"{ns}", "my_node", "/my_ns", "/my_ns"},
      {"{namespace}", "my_node", "/my_ns", "/my_ns"},
      {"{namespace}/{node}/chatter", "my_node", "/my_ns", "/my_ns/my_node/chatter"},
      {"ping", "my_node", "/", "/ping"},
      {"ping", "my_node", "/my_ns", "/my_ns/ping"},
      {"/ping", "my_node", "/", "/ping"},
      {"/ping", "my_node", "/my_ns", "/ping"},
      {"~", "my_node", "/", "/my_node"},
      {"~", "my_node", "/my_ns", "/my_ns/my_node"},
      {"~/ping", "my_node", "/", "/my_node/ping"},
      {"~/ping", "my_node", "/my_ns", "/my_ns/my_node/ping"},
      // a nested namespace
      {"chatter", "talker", "/ns/sub", "/ns/sub/chatter"},
      {"a/b", "talker", "/ns/sub", "/ns/sub/a/b"},
      {"/abs", "talker", "/ns/sub", "/abs"},
      {"~", "talker", "/ns/sub", "/ns/sub/talker"},
      {"~/state", "talker", "/ns/sub", "/ns/sub/talker/state"},
      {"{node}/x", "talker", "/ns/sub", "/ns/sub/talker/x"},
      {"{ns}/x", "talker", "/ns/sub", "/ns/sub/x"},
      {"/foo/{node}/bar", "talker", "/ns/sub", "/foo/talker/bar"},
      {"{node}_state", "talker", "/", "/talker_state"},
      {"~/{node}", "talker", "/ns", "/ns/talker/talker"},
      // the header's examples
      {"chatter", "talker", "/ns", "/ns/chatter"},
      {"~/state", "talker", "/ns", "/ns/talker/state"},
  };
  for (const Expansion& expansion : cases) {
    SCOPED_TRACE("'" + expansion.topic + "' for node '" + expansion.node_name + "' in '" +
                 expansion.node_namespace + "'");
    EXPECT_EQ(expansion.expected,
              expand_topic_name(expansion.topic, expansion.node_name, expansion.node_namespace));
  }
}

TEST(ExpandTopicName, InvalidInputsAndResultsNameTheReason) {
  struct Failure {
    std::string topic, node_name, node_namespace, expected_message;
  };
  const std::vector<Failure> cases = {
      // rcl passes these through expansion and rmw_validate_full_topic_name catches them.
      {"/foo/{namespace}", "my_node", "/my_ns",
       "invalid topic name '/foo/{namespace}': expands to '/foo//my_ns', which must not contain "
       "repeated '/' (at index 5)"},
      {"{ns}/foo", "my_node", "/",
       "invalid topic name '{ns}/foo': expands to '//foo', which must not contain repeated '/' (at index 1)"},
      {"{ns}", "my_node", "/",
       "invalid topic name '{ns}': expands to '/', which must not end with '/' (at index 0)"},
      {std::string(240, 't') + "x", "n", "/my_ns",
       "invalid topic name '" + std::string(240, 't') + "x': expands to '/my_ns/" + std::string(240, 't') +
           "x', which must not be longer than 247 characters (at index 246)"},
      {"{doesnotexist}", "my_node", "/my_ns",
       message("topic name", "{doesnotexist}", "unknown substitution '{doesnotexist}'", 0)},
      {"foo/{}", "my_node", "/my_ns", message("topic name", "foo/{}", "unknown substitution '{}'", 4)},
      {"~/{ping}", "my_node", "/my_ns",
       message("topic name", "~/{ping}", "unknown substitution '{ping}'", 2)},
      {"white space", "my_node", "/my_ns", message("topic name", "white space", kTopicChars, 5)},
      {"foo//bar", "talker", "/ns",
       "invalid topic name 'foo//bar': must not contain repeated '/' (at index 4)"},
      {"{node}/chatter", "/invalid_node", "/my_ns", message("node name", "/invalid_node", kNodeNameChars, 0)},
      {"{node}/chatter", "my_node", "white space",
       message("namespace", "white space", "must be absolute (start with '/')", 0)},
      {"chatter", "my_node", "", message("namespace", "", "must not be empty", 0)},
  };
  for (const Failure& failure : cases) {
    SCOPED_TRACE(failure.topic);
    EXPECT_TRUE(throws_name_error(
        [&] { expand_topic_name(failure.topic, failure.node_name, failure.node_namespace); },
        failure.expected_message));
  }
  // 240 + "/my_ns/" is exactly the 247-character limit.
  EXPECT_EQ("/my_ns/" + std::string(240, 't'), expand_topic_name(std::string(240, 't'), "n", "/my_ns"));
}

// ---------------------------------------------------------------- remap rules: parsing

struct ParsedRule {
  std::string text;
  RemapRule::Kind kind;
  std::string node_name, from, to;
};

TEST(ParseRemapRule, ValidRulesFromRclTestArguments) {
  using Kind = RemapRule::Kind;
  const std::vector<ParsedRule> cases = {
      {"foo:=bar", Kind::Topic, "", "foo", "bar"},
      {"/foo/bar:=bar", Kind::Topic, "", "/foo/bar", "bar"},
      {"foo:=/bar", Kind::Topic, "", "foo", "/bar"},
      {"~/foo:=~/bar", Kind::Topic, "", "~/foo", "~/bar"},
      {"/foo123:=/bar123", Kind::Topic, "", "/foo123", "/bar123"},
      {"node:/foo123:=/bar123", Kind::Topic, "node", "/foo123", "/bar123"},
      {"_:=kq", Kind::Topic, "", "_", "kq"},
      {"foo_/bar:=baz", Kind::Topic, "", "foo_/bar", "baz"},
      {"rostopic:=/foo/bar", Kind::Topic, "", "rostopic", "/foo/bar"},
      {"rosservice:=baz", Kind::Topic, "", "rosservice", "baz"},
      {"rostopic://rostopic:=rosservice", Kind::Topic, "", "rostopic", "rosservice"},
      {"rostopic:///rosservice:=rostopic", Kind::Topic, "", "/rosservice", "rostopic"},
      {"rostopic:///foo/bar:=baz", Kind::Topic, "", "/foo/bar", "baz"},
      {"talker:rostopic://chatter:=speech", Kind::Topic, "talker", "chatter", "speech"},
      {"__node:=node_name", Kind::NodeName, "", "", "node_name"},
      {"__node:=nodename123", Kind::NodeName, "", "", "nodename123"},
      {"old_name:__node:=node_name", Kind::NodeName, "old_name", "", "node_name"},
      {"_:__node:=node_name", Kind::NodeName, "_", "", "node_name"},
      {"__name:=alias", Kind::NodeName, "", "", "alias"},
      {"__ns:=/foo/bar", Kind::Namespace, "", "", "/foo/bar"},
      {"__ns:=/", Kind::Namespace, "", "", "/"},
      {"nodename:__ns:=/foobar", Kind::Namespace, "nodename", "", "/foobar"},
  };
  for (const ParsedRule& expected : cases) {
    SCOPED_TRACE(expected.text);
    const RemapRule rule = parse_remap_rule(expected.text);
    EXPECT_EQ(expected.kind, rule.kind);
    EXPECT_EQ(expected.node_name, rule.node_name);
    EXPECT_EQ(expected.from, rule.from);
    EXPECT_EQ(expected.to, rule.to);
  }
}

TEST(ParseRemapRule, InvalidRulesNameTheRuleAndTheReason) {
  const std::string name_token = "expected a name token ([A-Za-z_][A-Za-z0-9_]*)";
  const std::vector<InvalidName> cases = {
      // rcl test_arguments, check_valid_vs_invalid_args
      {":", name_token + ", found ':'", 0},
      {"1", name_token + ", found '1'", 0},
      {"~", name_token + ", found '~'", 0},
      {":=", name_token + ", found ':'", 0},
      {"foo:=", name_token + ", found the end of the rule", 5},
      {":=bar", name_token + ", found ':'", 0},
      {"::=", name_token + ", found ':'", 0},
      {"1:=", name_token + ", found '1'", 0},
      {"~:=", name_token + ", found '~'", 0},
      {"__node:=", "expected the new node name, found the end of the rule", 8},
      {"__node:=/foo/bar", "expected the new node name, found '/'", 8},
      {"__ns:=", "expected a fully qualified namespace (starting with '/'), found the end of the rule", 6},
      {"__ns:=foo", "expected a fully qualified namespace (starting with '/'), found 'f'", 6},
      {":__node:=nodename", name_token + ", found ':'", 0},
      {"~:__node:=nodename", name_token + ", found '~'", 0},
      {"}foo:=/bar", name_token + ", found '}'", 0},
      {"f oo:=/bar", "expected ':=', found ' '", 1},
      {"foo:=/b ar", "expected the end of the rule, found ' '", 7},
      {"f{oo:=/bar", "expected ':=', found '{'", 1},
      {"foo:=/b}ar", "expected the end of the rule, found '}'", 7},
      {"rostopic://:=rosservice", name_token + ", found ':'", 11},
      {"rostopic::=rosservice", name_token + ", found ':'", 9},
      // further cases
      {"", "must not be empty", 0},
      {"foo", "expected ':=', found the end of the rule", 3},
      {"{node}/x:=y", name_token + ", found '{'", 0},
      {"foo__bar:=x", "expected ':=', found '_'", 4},
      {"__foo:=x", name_token + ", found '_'", 0},
      {"foo:=~", name_token + ", found '~'", 5},
      {"foo/*:=bar", "wildcards ('*', '**') are not supported", 4},
      {"foo:=\\1", "backreferences ('\\1'..'\\9') are not supported", 5},
      {"rosservice://foo:=bar",
       "service remapping ('rosservice://') is not supported: rtgnav has no services", 0},
      {"__ns:=/foo/", "new namespace must not end with '/'", 10},
      {"__ns:=/foo//bar", "new namespace must not contain repeated '/'", 11},
      {"__ns:=/a__b", "expected the end of the rule, found '_'", 9},
      {"__ns:=/1a", "expected the end of the rule, found '1'", 7},
      {"__node:=" + std::string(256, 'n'), "new node name must not be longer than 255 characters", 262},
      // a fully qualified node-name prefix (accepted by ROS 2 Rolling only)
      {"/Node4:/foo:=/bar/foo", "expected ':=', found ':'", 6},
  };
  for (const InvalidName& invalid : cases) {
    SCOPED_TRACE(invalid.name);
    EXPECT_TRUE(throws_name_error([&] { parse_remap_rule(invalid.name); },
                                  message("remap rule", invalid.name, invalid.reason, invalid.index)));
  }
}

// ---------------------------------------------------------------- remap rules: applying

std::vector<RemapRule> rules_of(const std::vector<std::string>& texts) {
  std::vector<RemapRule> rules;
  for (const std::string& text : texts) rules.push_back(parse_remap_rule(text));
  return rules;
}

TEST(RemapTopicName, GlobalRuleMatchesOnlyItsName) {
  const auto rules = rules_of({"/bar/foo:=/foo/bar"});
  EXPECT_EQ("/foo/bar", remap_topic_name("/bar/foo", rules, "NodeName", "/"));
  EXPECT_EQ("/foo/bar", remap_topic_name("/bar/foo", rules, "other", "/ns"));
  EXPECT_EQ("/foo/bar", remap_topic_name("/foo/bar", rules, "NodeName", "/"));  // no rule: as given
  EXPECT_EQ("/bar/foo/x", remap_topic_name("/bar/foo/x", rules, "NodeName", "/"));
}

TEST(RemapTopicName, RelativeRuleIsExpandedForEachNode) {
  const auto rules = rules_of({"foo:=bar"});
  EXPECT_EQ("/ns/bar", remap_topic_name("/ns/foo", rules, "NodeName", "/ns"));
  EXPECT_EQ("/other/bar", remap_topic_name("/other/foo", rules, "NodeName", "/other"));
  // "foo" written relative means "/other/foo" for a node in /other, not "/ns/foo".
  EXPECT_EQ("/ns/foo", remap_topic_name("/ns/foo", rules, "NodeName", "/other"));
  EXPECT_EQ("/bar", remap_topic_name("/foo", rules, "NodeName", "/"));
}

TEST(RemapTopicName, AbsoluteRuleWithRelativeReplacement) {
  const auto rules = rules_of({"/foo:=bar"});
  EXPECT_EQ("/ns/bar", remap_topic_name("/foo", rules, "NodeName", "/ns"));
  EXPECT_EQ("/ns/foo", remap_topic_name("/ns/foo", rules, "NodeName", "/ns"));
}

TEST(RemapTopicName, NodePrefixedRuleAppliesToThatNodeOnly) {
  const auto rules = rules_of({"Node1:/foo:=/foo/bar", "Node2:/foo:=/this_one", "Node3:/foo:=/bar/foo"});
  EXPECT_EQ("/foo/bar", remap_topic_name("/foo", rules, "Node1", "/"));
  EXPECT_EQ("/this_one", remap_topic_name("/foo", rules, "Node2", "/"));
  EXPECT_EQ("/bar/foo", remap_topic_name("/foo", rules, "Node3", "/"));
  EXPECT_EQ("/foo", remap_topic_name("/foo", rules, "Node4", "/"));
}

TEST(RemapTopicName, FirstMatchingRuleWins) {
  const auto rules = rules_of({"/foo:=/first", "/foo:=/second", "talker:/foo:=/third"});
  EXPECT_EQ("/first", remap_topic_name("/foo", rules, "talker", "/"));
  // A prefixed rule written first wins for its node only.
  const auto prefixed_first = rules_of({"talker:/foo:=/mine", "/foo:=/everyone"});
  EXPECT_EQ("/mine", remap_topic_name("/foo", prefixed_first, "talker", "/"));
  EXPECT_EQ("/everyone", remap_topic_name("/foo", prefixed_first, "listener", "/"));
}

TEST(RemapTopicName, OtherKindsOfRuleAreIgnored) {
  const auto rules = rules_of({"__ns:=/namespace", "__node:=remap_name", "/foobar:=/foo/bar"});
  EXPECT_EQ("/foo/bar", remap_topic_name("/foobar", rules, "NodeName", "/"));
}

TEST(RemapTopicName, PrivateNamesInRules) {
  const auto rules = rules_of({"~/state:=/robot_state", "~/foo:=~/bar", "chatter:=~/out"});
  EXPECT_EQ("/robot_state", remap_topic_name("/ns/talker/state", rules, "talker", "/ns"));
  EXPECT_EQ("/ns/talker/bar", remap_topic_name("/ns/talker/foo", rules, "talker", "/ns"));
  EXPECT_EQ("/talker/out", remap_topic_name("/chatter", rules, "talker", "/"));
  // "~/state" of another node is another name.
  EXPECT_EQ("/ns/talker/state", remap_topic_name("/ns/talker/state", rules, "listener", "/ns"));
}

TEST(RemapTopicName, RulesMatchTheNodesFinalName) {
  // rcl passes rcl_node_get_name(), the name after __node, to the topic rules.
  const auto rules = rules_of({"__node:=speaker", "talker:chatter:=old", "speaker:chatter:=new"});
  const std::string final_name = remap_node_name("talker", rules);
  ASSERT_EQ("speaker", final_name);
  EXPECT_EQ("/new", remap_topic_name("/chatter", rules, final_name, "/"));
  EXPECT_EQ("/speaker/x", remap_topic_name("/x", rules_of({"x:=~/x"}), final_name, "/"));
}

TEST(RemapTopicName, BadNodeNameOrNamespaceIsAnError) {
  const auto rules = rules_of({"foo:=bar"});
  EXPECT_TRUE(throws_name_error([&] { remap_topic_name("/foo", rules, "bad-node", "/"); },
                                message("node name", "bad-node", kNodeNameChars, 3)));
  EXPECT_TRUE(throws_name_error([&] { remap_topic_name("/foo", rules, "node", "ns"); },
                                message("namespace", "ns", "must be absolute (start with '/')", 0)));
}

TEST(RemapNodeName, NodeNameRules) {
  EXPECT_EQ("globalname", remap_node_name("NodeName", rules_of({"__node:=globalname"})));
  EXPECT_EQ("NodeName", remap_node_name("NodeName", {}));
  EXPECT_EQ("firstname", remap_node_name("NodeName", rules_of({"__node:=firstname", "__node:=secondname"})));
  EXPECT_EQ(
      "remap_name",
      remap_node_name("NodeName", rules_of({"/foobar:=/foo", "__ns:=/namespace", "__node:=remap_name"})));
  EXPECT_EQ("alias", remap_node_name("NodeName", rules_of({"__name:=alias"})));
  const auto prefixed = rules_of({"Node1:__node:=renamed", "Node2:__node:=other"});
  EXPECT_EQ("renamed", remap_node_name("Node1", prefixed));
  EXPECT_EQ("other", remap_node_name("Node2", prefixed));
  EXPECT_EQ("Node3", remap_node_name("Node3", prefixed));
}

TEST(RemapNamespace, NamespaceRules) {
  EXPECT_EQ("/foo/bar", remap_namespace("/", "NodeName", rules_of({"__ns:=/foo/bar"})));
  EXPECT_EQ("/ns", remap_namespace("/ns", "NodeName", {}));
  EXPECT_EQ("/", remap_namespace("/ns", "NodeName", rules_of({"__ns:=/"})));
  EXPECT_EQ("/namespace",
            remap_namespace("/", "NodeName",
                            rules_of({"/foobar:=/foo/bar", "__ns:=/namespace", "__node:=new_name"})));
  const auto prefixed = rules_of({"Node1:__ns:=/foo/bar", "Node2:__ns:=/this_one", "Node3:__ns:=/bar/foo"});
  EXPECT_EQ("/foo/bar", remap_namespace("/", "Node1", prefixed));
  EXPECT_EQ("/this_one", remap_namespace("/", "Node2", prefixed));
  EXPECT_EQ("/bar/foo", remap_namespace("/", "Node3", prefixed));
  EXPECT_EQ("/start", remap_namespace("/start", "Node4", prefixed));
}

TEST(RemapNamespace, PrefixMatchesTheOriginalNodeName) {
  // rcl_node_init remaps the namespace with the name the node was created with.
  const auto rules = rules_of({"__node:=renamed", "talker:__ns:=/by_original", "renamed:__ns:=/by_new"});
  EXPECT_EQ("renamed", remap_node_name("talker", rules));
  EXPECT_EQ("/by_original", remap_namespace("/", "talker", rules));
}

TEST(RemapAll, NodeNamespaceAndTopicTogether) {
  const auto rules =
      rules_of({"__node:=rover_sim", "__ns:=/rover1", "cmd_vel:=nmpc/cmd_vel", "/clock:=/sim/clock"});
  const std::string node_name = remap_node_name("sim", rules);
  const std::string node_namespace = remap_namespace("/", "sim", rules);
  ASSERT_EQ("/rover1/rover_sim", fully_qualified_node_name(node_namespace, node_name));
  const std::string expanded = expand_topic_name("cmd_vel", node_name, node_namespace);
  EXPECT_EQ("/rover1/nmpc/cmd_vel", remap_topic_name(expanded, rules, node_name, node_namespace));
  EXPECT_EQ("/sim/clock", remap_topic_name(expand_topic_name("/clock", node_name, node_namespace), rules,
                                           node_name, node_namespace));
  EXPECT_EQ("rt/rover1/nmpc/cmd_vel",
            dds_topic_name(remap_topic_name(expanded, rules, node_name, node_namespace)));
}

// ---------------------------------------------------------------- DDS names

TEST(DdsTopicName, PrefixesRt) {
  EXPECT_EQ("rt/chatter", dds_topic_name("/chatter"));
  EXPECT_EQ("rt/a/b", dds_topic_name("/a/b"));
  EXPECT_EQ("rt/terrain/map", dds_topic_name("/terrain/map"));
  EXPECT_EQ("rt/ros_discovery_info", dds_topic_name("/ros_discovery_info"));
}

TEST(DdsTopicName, RejectsNamesThatAreNotFullyQualified) {
  EXPECT_TRUE(throws_name_error([] { dds_topic_name("chatter"); },
                                message("topic name", "chatter", "must be absolute (start with '/')", 0)));
  EXPECT_TRUE(throws_name_error([] { dds_topic_name("/a/"); },
                                message("topic name", "/a/", "must not end with '/'", 2)));
  EXPECT_TRUE(
      throws_name_error([] { dds_topic_name(""); }, message("topic name", "", "must not be empty", 0)));
}

}  // namespace
}  // namespace rtgnav

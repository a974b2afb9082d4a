// rtgnav: the project's command, one executable with subcommands (CLI11).
//   rtgnav plan SCENARIO.yaml [--planner energy|baseline|speedcap|all] [--solver lbfgs|ipopt] [--json] [--export FILE.csv]
//   rtgnav mission SCENARIO.yaml [--planner energy|baseline|speedcap|all] [--out DIR] [--json] [--real-time-factor F]
//                  [--dds] [--log-level L]
//   rtgnav evaluate SCENARIO.yaml [--planner NAME] [--out DIR] [--json] [--no-goal] [--graph-wait S]
//   rtgnav report DIR
//   rtgnav bench perception [--json] [--scans N]
//   rtgnav bench planner [--json] [--trials N] [--solver lbfgs|ipopt]
//   rtgnav bench nmpc [--json]
//   rtgnav bench endurance SCENARIO.yaml [--sim-hours H] [--json]
//   rtgnav topic list [-t] | info NAME [-v] | echo NAME [TYPE] [--once] [--field a.b] | hz NAME | bw NAME
//              | pub NAME TYPE 'yaml' [--rate R | --once]
//   rtgnav node list [-a] | info NAME
//   rtgnav launch FILE.launch.yaml [name:=value ...] [--print]
//   rtgnav security create_keystore DIR | create_enclave DIR /name | create_permission DIR /name POLICY.xml
//                   | generate_artifacts -k DIR [-p POLICY.xml] [-e /name] | list_enclaves DIR
#include <CLI/CLI.hpp>

#include "rtgnav_core/heap_policy.hpp"

#include "bench_endurance.hpp"
#include "bench_nmpc.hpp"
#include "mission_command.hpp"
#include "report_command.hpp"
#include "bench_perception.hpp"
#include "bench_planner.hpp"
#include "launch_command.hpp"
#include "node_command.hpp"
#include "plan_command.hpp"
#include "security_command.hpp"
#include "topic_command.hpp"

int main(int argc, char** argv) {
  // Missions, benchmarks and tools alike: a scan, a map or a plan a cycle reuses the
  // heap's memory instead of faulting fresh pages in (rtgnav_core/heap_policy.hpp).
  rtgnav::keep_freed_heap_memory();
  CLI::App app{"rtgnav: energy-aware navigation for planetary rovers"};
  app.require_subcommand(1);

  rtgnav_tools::PlanOptions plan;
  auto* plan_cmd = app.add_subcommand("plan", "plan on a scenario's true terrain and report the metrics");
  plan_cmd->add_option("scenario", plan.scenario, "scenario file (config/scenarios/*.yaml)")->required()->check(CLI::ExistingFile);
  plan_cmd->add_option("--planner", plan.planner, "energy | baseline | speedcap | all")
      ->check(CLI::IsMember({"energy", "baseline", "speedcap", "all"}));
  plan_cmd->add_option("--solver", plan.solver, "the back end's minimiser: lbfgs | ipopt")
      ->check(CLI::IsMember({"lbfgs", "ipopt"}));
  plan_cmd->add_flag("--json", plan.json, "one JSON array of results");
  plan_cmd->add_option("--export", plan.export_csv, "write the (first) plan's 100 Hz samples as CSV");

  rtgnav_tools::MissionCommandOptions mission;
  auto* mission_cmd = app.add_subcommand("mission", "run the composed loop on a scenario and report the paper's metrics");
  mission_cmd->add_option("scenario", mission.scenario, "scenario file (config/scenarios/*.yaml)")->required()->check(CLI::ExistingFile);
  mission_cmd->add_option("--planner", mission.planner, "energy | baseline | speedcap | all")
      ->check(CLI::IsMember({"energy", "baseline", "speedcap", "all"}));
  mission_cmd->add_option("--out", mission.out_dir, "write metrics.json and <planner>.csv time series here");
  mission_cmd->add_flag("--json", mission.json, "the metrics as JSON (a list for --planner all)");
  mission_cmd->add_option("--real-time-factor", mission.real_time_factor, "0: as fast as possible (default); 1: real time")
      ->check(CLI::NonNegativeNumber);
  mission_cmd->add_flag("--dds", mission.dds, "also on DDS (localhost) so ROS 2 tools can watch");
  mission_cmd->add_option("--log-level", mission.log_level, "the components' log level")
      ->check(CLI::IsMember({"debug", "info", "warn", "error", "fatal"}));

  rtgnav_tools::MissionCommandOptions evaluate;
  rtgnav_tools::WatchOptions watch;
  auto* evaluate_cmd = app.add_subcommand("evaluate", "watch a launched graph over DDS and report the mission's metrics");
  evaluate_cmd->add_option("scenario", evaluate.scenario, "the scenario the graph runs")->required()->check(CLI::ExistingFile);
  evaluate_cmd->add_option("--planner", evaluate.planner, "the planner's mode, to label the run (energy)");
  evaluate_cmd->add_option("--out", evaluate.out_dir, "write metrics.json, <planner>.csv and the plots here");
  evaluate_cmd->add_flag("--json", evaluate.json, "the metrics as JSON");
  evaluate_cmd->add_flag("--no-goal", [&](int64_t) { watch.send_goal = false; }, "do not send the scenario's goal");
  evaluate_cmd->add_option("--graph-wait", watch.graph_wait_s, "seconds to wait for the graph (60)")->check(CLI::PositiveNumber);

  std::string report_dir;
  auto* report = app.add_subcommand("report", "re-draw the plots of a `rtgnav mission --out DIR` directory");
  report->add_option("dir", report_dir, "the mission's --out directory")->required()->check(CLI::ExistingDirectory);

  auto* bench = app.add_subcommand("bench", "benchmarks");
  bench->require_subcommand(1);
  bool json = false;
  int scans = 40;
  auto* perception = bench->add_subcommand("perception", "time the perception pipeline per LiDAR scan");
  perception->add_flag("--json", json, "one JSON object");
  perception->add_option("--scans", scans, "scans to time")->check(CLI::PositiveNumber);

  int trials = 5;
  auto* planner = bench->add_subcommand("planner", "planning time against route length");
  planner->add_flag("--json", json, "one JSON object");
  planner->add_option("--trials", trials, "terrains per route length")->check(CLI::PositiveNumber);
  std::string solver = "lbfgs";
  planner->add_option("--solver", solver, "the back end's minimiser: lbfgs | ipopt")->check(CLI::IsMember({"lbfgs", "ipopt"}));

  auto* nmpc = bench->add_subcommand("nmpc", "NMPC solve times over a long closed loop (N_p = 20 and 40)");
  nmpc->add_flag("--json", json, "one JSON object");

  rtgnav_tools::EnduranceOptions endurance;
  auto* endurance_cmd = bench->add_subcommand(
      "endurance", "hours of simulated driving back and forth: resident memory and power_budget's books");
  endurance_cmd->add_option("scenario", endurance.scenario, "the scenario file")->required()->check(CLI::ExistingFile);
  endurance_cmd->add_option("--sim-hours", endurance.sim_hours, "simulated hours (2)")->check(CLI::PositiveNumber);
  endurance_cmd->add_option("--rss-period", endurance.rss_period_s, "simulated seconds between memory samples (600)")
      ->check(CLI::PositiveNumber);
  endurance_cmd->add_flag("--json", endurance.json, "one JSON object");

  // topic and node: a verb each, and the discovery wait before or after it.
  auto graph_command = [&](const char* name, const char* description, double& spin_time_s) {
    auto* command = app.add_subcommand(name, description);
    command->require_subcommand(1);
    command->fallthrough();  // --spin-time after the verb too
    command->add_option("--spin-time", spin_time_s, "seconds to wait for discovery first (default 1)")
        ->check(CLI::NonNegativeNumber);
    return command;
  };
  rtgnav_tools::TopicOptions topic;
  auto* topic_cmd = graph_command("topic", "topics on the ROS graph, as ros2 topic", topic.spin_time_s);
  auto* topic_list = topic_cmd->add_subcommand("list", "the topics");
  topic_list->add_flag("-t,--show-types", topic.show_types, "with their types");
  auto* topic_info = topic_cmd->add_subcommand("info", "a topic's type, publishers and subscriptions");
  topic_info->add_option("topic_name", topic.topic)->required();
  topic_info->add_flag("-v,--verbose", topic.verbose, "each endpoint: node, GID, QoS");
  auto* topic_echo = topic_cmd->add_subcommand("echo", "print a topic's messages as YAML");
  topic_echo->add_option("topic_name", topic.topic)->required();
  topic_echo->add_option("message_type", topic.type, "pkg/msg/Type (default: from the graph)");
  topic_echo->add_flag("--once", topic.once, "print one message and exit");
  topic_echo->add_option("--field", topic.field, "print only this field (a.b.c)");
  topic_echo->add_option("--truncate-length", topic.truncate_length, "cut arrays and strings longer than this (128)");
  topic_echo->add_flag("-f,--full-length", topic.full_length, "never cut arrays and strings");
  topic_echo->add_option("--timeout", topic.timeout_s, "exit 1 if no message came in this many seconds")
      ->check(CLI::NonNegativeNumber);
  auto* topic_hz = topic_cmd->add_subcommand("hz", "a topic's message rate");
  auto* topic_bw = topic_cmd->add_subcommand("bw", "a topic's bandwidth");
  for (auto* verb : {topic_hz, topic_bw}) {
    verb->add_option("topic_name", topic.topic)->required();
    verb->add_option("message_type", topic.type, "pkg/msg/Type (default: from the graph)");
    verb->add_option("--duration", topic.duration_s, "stop after this many seconds (default: Ctrl-C)")
        ->check(CLI::NonNegativeNumber);
    verb->add_option("--timeout", topic.timeout_s, "exit 1 if no message came in this many seconds")
        ->check(CLI::NonNegativeNumber);
  }
  topic_hz->add_option("-w,--window", topic.window, "arrival times kept (10000)")->check(CLI::PositiveNumber);
  auto* topic_pub = topic_cmd->add_subcommand("pub", "publish a message given as YAML");
  topic_pub->add_option("topic_name", topic.topic)->required();
  topic_pub->add_option("message_type", topic.type, "pkg/msg/Type")->required();
  topic_pub->add_option("values", topic.values, "the message as YAML, e.g. '{data: hi}' (default: all defaults)");
  topic_pub->add_option("-r,--rate", topic.rate_hz, "publishing rate in Hz (1)")->check(CLI::PositiveNumber);
  topic_pub->add_flag("--once", topic.once, "publish one message and exit");
  topic_pub->add_option("-t,--times", topic.times, "publish this many and exit");
  topic_pub->add_option("-w,--wait-matching-subscriptions", topic.wait_matching,
                        "wait for this many subscriptions first (--once: 1)");
  topic_pub->add_option("--wait-timeout", topic.wait_timeout_s, "longest wait for them (5 s)")
      ->check(CLI::NonNegativeNumber);
  for (auto* verb : {topic_echo, topic_hz, topic_bw, topic_pub}) {
    verb->add_option("--qos-reliability", topic.qos_reliability)->check(CLI::IsMember({"reliable", "best_effort"}));
    verb->add_option("--qos-durability", topic.qos_durability)->check(CLI::IsMember({"volatile", "transient_local"}));
    verb->add_option("--qos-depth", topic.qos_depth)->check(CLI::PositiveNumber);
  }

  rtgnav_tools::NodeCommandOptions node;
  auto* node_cmd = graph_command("node", "nodes on the ROS graph, as ros2 node", node.spin_time_s);
  auto* node_list = node_cmd->add_subcommand("list", "the nodes");
  node_list->add_flag("-a,--all", node.all, "hidden nodes too");
  auto* node_info = node_cmd->add_subcommand("info", "a node's publishers and subscriptions");
  node_info->add_option("node_name", node.node_name)->required();

  rtgnav_tools::LaunchCommandOptions launch;
  auto* launch_cmd = app.add_subcommand("launch", "start the processes of a ROS 2 YAML launch file");
  launch_cmd->add_option("file", launch.file, "FILE.launch.yaml")->required()->check(CLI::ExistingFile);
  launch_cmd->add_option("arguments", launch.arguments, "launch arguments, name:=value");
  launch_cmd->add_flag("--print", launch.print, "print each process's command line instead of running");

  rtgnav_tools::SecurityCommandOptions security;
  auto* security_cmd = app.add_subcommand("security", "DDS Security keystores, enclaves and permissions, as ros2 security");
  security_cmd->require_subcommand(1);
  auto* create_keystore = security_cmd->add_subcommand("create_keystore", "a new keystore: CA and signed governance");
  auto* create_enclave = security_cmd->add_subcommand("create_enclave", "an enclave's key, certificate and permissions");
  auto* create_permission = security_cmd->add_subcommand("create_permission", "an enclave's permissions from a policy");
  auto* list_enclaves = security_cmd->add_subcommand("list_enclaves", "the enclaves of a keystore");
  for (auto* verb : {create_keystore, create_enclave, create_permission, list_enclaves}) {
    verb->add_option("ROOT", security.keystore, "the keystore directory")->required();
  }
  for (auto* verb : {create_enclave, create_permission}) {
    verb->add_option("NAME", security.enclave, "the enclave, e.g. /rtgnav/planner")->required();
  }
  create_permission->add_option("POLICY_FILE_PATH", security.policy_file, "an SROS2 policy file")
      ->required()->check(CLI::ExistingFile);
  auto* generate = security_cmd->add_subcommand("generate_artifacts", "a keystore with the enclaves of policies");
  generate->add_option("-k,--keystore-root-path", security.keystore, "the keystore directory")->required();
  generate->add_option("-p,--policy-files", security.policy_files, "SROS2 policy files")->check(CLI::ExistingFile);
  generate->add_option("-e,--enclaves", security.enclaves, "enclaves allowed everything");

  CLI11_PARSE(app, argc, argv);
  if (*security_cmd) {
    for (auto* verb : security_cmd->get_subcommands()) security.verb = verb->get_name();
    return rtgnav_tools::security_command(security);
  }
  if (*launch_cmd) return rtgnav_tools::launch_command(launch);
  if (*evaluate_cmd) return rtgnav_tools::evaluate_command(evaluate, watch);
  if (*topic_cmd) {
    for (auto* verb : topic_cmd->get_subcommands()) topic.verb = verb->get_name();
    return rtgnav_tools::topic_command(topic);
  }
  if (*node_cmd) {
    for (auto* verb : node_cmd->get_subcommands()) node.verb = verb->get_name();
    return rtgnav_tools::node_command(node);
  }
  if (*nmpc) return rtgnav_tools::bench_nmpc(json);
  if (*endurance_cmd) return rtgnav_tools::bench_endurance(endurance);
  if (*mission_cmd) return rtgnav_tools::mission_command(mission);
  if (*report) return rtgnav_tools::report_command(report_dir);
  if (*planner) return rtgnav_tools::bench_planner(json, trials, solver);
  if (*plan_cmd) return rtgnav_tools::plan_command(plan);
  if (*perception) {
    std::vector<std::string> args;
    if (json) args.push_back("--json");
    args.push_back("--scans");
    args.push_back(std::to_string(scans));
    return rtgnav_tools::bench_perception(args);
  }
  return 0;
}

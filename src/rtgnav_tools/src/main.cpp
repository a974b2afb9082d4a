// rtgnav: the project's command, one executable with subcommands (CLI11).
//   rtgnav plan SCENARIO.yaml [--planner energy|baseline|speedcap|all] [--solver lbfgs|ipopt] [--json] [--export FILE.csv]
//   rtgnav mission SCENARIO.yaml [--planner energy|baseline|speedcap|all] [--out DIR] [--json] [--real-time-factor F]
//                  [--dds] [--log-level L]
//   rtgnav report DIR
//   rtgnav bench perception [--json] [--scans N]
//   rtgnav bench planner [--json] [--trials N] [--solver lbfgs|ipopt]
//   rtgnav bench nmpc [--json]
#include <CLI/CLI.hpp>

#include "bench_nmpc.hpp"
#include "mission_command.hpp"
#include "report_command.hpp"
#include "bench_perception.hpp"
#include "bench_planner.hpp"
#include "plan_command.hpp"

int main(int argc, char** argv) {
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

  CLI11_PARSE(app, argc, argv);
  if (*nmpc) return rtgnav_tools::bench_nmpc(json);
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

#pragma once
// Shared pieces of the flapsim subcommands: options every subcommand takes, progress reporting.

#include <CLI/CLI.hpp>
#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace flapsim::cli {

/// Options every subcommand takes (ARCHITECTURE.md §4).
struct CommonOptions {
  std::string out;
  std::vector<std::string> sets;
  bool quiet = false;
  void add_to(CLI::App& app, const std::string& out_help);
  /// The --set list as a key -> value map (throws ConfigError on a malformed item).
  std::map<std::string, std::string> overrides() const;
};

/// Prints "  42%  t = 0.0420 s" on stderr, for runs longer than a second, at most twice a second.
class Progress {
 public:
  Progress(double t_end, bool quiet, std::string label);
  void operator()(double t);
  void done();

 private:
  double t_end_;
  bool quiet_;
  std::string label_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

void register_wing(CLI::App& app);
void register_mav(CLI::App& app);
void register_sweep(CLI::App& app);
void register_plot(CLI::App& app);
void register_mesh(CLI::App& app);
void register_cfd(CLI::App& app);
void register_fsi(CLI::App& app);
void register_calibrate(CLI::App& app);
void register_optimize(CLI::App& app);

/// Runs the plotting script on a run or sweep directory; returns its exit status.
int run_plot_script(const std::string& run_dir, const std::string& out_dir, bool quiet);

}  // namespace flapsim::cli

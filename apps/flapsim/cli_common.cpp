#include "cli_common.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include <fcntl.h>

#include <cstdio>
#include <cstdlib>

#include "flapsim/config/node.hpp"

extern char** environ;

namespace flapsim::cli {

void CommonOptions::add_to(CLI::App& app, const std::string& out_help) {
  app.add_option("--out,-o", out, out_help);
  app.add_option("--set,-s", sets, "Override a case key: --set hinge.stiffness=\"3 uN*m/rad\"")
      ->type_name("KEY=VALUE");
  app.add_flag("--quiet,-q", quiet, "No progress or messages on stderr (errors still)");
}

std::map<std::string, std::string> CommonOptions::overrides() const {
  std::map<std::string, std::string> m;
  for (const auto& s : sets) m.insert_or_assign(config::split_override(s).first,
                                                config::split_override(s).second);
  return m;
}

Progress::Progress(double t_end, bool quiet, std::string label)
    : t_end_(t_end), quiet_(quiet), label_(std::move(label)),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::operator()(double t) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(500)) return;
  last_ = now;
  shown_ = true;
  std::fprintf(stderr, "\r%s %5.1f%%  t = %.4g s ", label_.c_str(), 100.0 * t / t_end_, t);
  std::fflush(stderr);
}

void Progress::done() {
  if (shown_ && !quiet_) std::fprintf(stderr, "\r%s 100.0%%%20s\n", label_.c_str(), "");
}

int run_plot_script(const std::string& run_dir, const std::string& out_dir, bool quiet) {
  const char* env_script = std::getenv("FLAPSIM_PLOT_SCRIPT");
  const std::string script = env_script != nullptr ? env_script : FLAPSIM_PLOT_SCRIPT;
  const std::string python = FLAPSIM_PYTHON;
  std::vector<std::string> args = {python, script, run_dir};
  if (!out_dir.empty()) {
    args.push_back("--out");
    args.push_back(out_dir);
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    std::fprintf(stderr, "flapsim plot: cannot start %s (install python3-matplotlib)\n",
                 python.c_str());
    return 1;
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace flapsim::cli

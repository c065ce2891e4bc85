// runChild(): posix_spawn with a pipe for stdout + stderr.
#include "child_process.h"

#include <cstring>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace gamecam::render::testing {

ChildResult runChild(const std::string& program, const std::vector<std::string>& args,
                     const std::map<std::string, std::string>& setEnv) {
  std::vector<std::string> env;
  std::string asanOptions;
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    const std::string name = entry.substr(0, entry.find('='));
    if (name == "ASAN_OPTIONS") {
      asanOptions = entry.substr(name.size() + 1);
    } else if (setEnv.count(name) == 0) {
      env.push_back(entry);
    }
  }
  // Under AddressSanitizer the child's leak report would fail it: Mesa dlclose()s
  // drivers that failed to start (and glvnd its vendors at exit), so their leaks
  // have no module name the suppressions could match. Leaks are checked in the
  // test process itself.
  if (setEnv.count("ASAN_OPTIONS") == 0) {
    env.push_back("ASAN_OPTIONS=" + asanOptions + (asanOptions.empty() ? "" : ":") +
                  "detect_leaks=0");
  }
  for (const auto& [name, value] : setEnv) {
    if (!value.empty()) env.push_back(name + "=" + value);
  }
  std::vector<char*> envp, argv;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::vector<std::string> argStrings{program};
  argStrings.insert(argStrings.end(), args.begin(), args.end());
  for (auto& a : argStrings) argv.push_back(a.data());
  argv.push_back(nullptr);

  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe() failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    throw std::runtime_error("posix_spawn " + program + ": " + std::strerror(rc));
  }
  ChildResult result;
  char buffer[4096];
  for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;) result.output.append(buffer, n);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  return result;
}

}  // namespace gamecam::render::testing

#include "lib/fleet/fleet_make.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "lib/core/error.h"
#include "lib/core/text.h"

extern char** environ;

namespace orc::fleet {
namespace {

namespace fs = std::filesystem;

// The first lines of a text, joined, without the log's indentation.
std::string FirstLines(const std::string& text, size_t lines) {
  std::string out;
  size_t n = 0;
  for (std::string_view line : SplitLines(text)) {
    line = Trim(line);
    if (line.empty()) continue;
    if (n++ == lines) break;
    if (!out.empty()) out += ' ';
    out.append(line);
  }
  return out;
}

}  // namespace

int MakeTargets(const FleetMake& run, const std::vector<std::string>& targets,
                const std::string& log_path) {
  std::vector<std::string> args = {"make",
                                   "-f",
                                   run.makefile,
                                   "-k",
                                   "-j",
                                   std::to_string(run.jobs),
                                   "FLEET=" + run.fleet,
                                   "OUT=" + run.out,
                                   "BIN=" + run.bin,
                                   "BUILD=" + fs::path(run.bin).parent_path().string()};
  if (!run.rules.empty()) args.push_back("RULES=" + run.rules);
  args.insert(args.end(), targets.begin(), targets.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int started = posix_spawnp(&pid, "make", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (started != 0) {
    throw InputError("make: cannot be started (" + std::string(std::strerror(started)) +
                     ") — expected GNU make on the PATH");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    // Not the input's fault: waitpid fails only on a child that is not ours.
    if (errno != EINTR) throw InternalError("make: waitpid: " + std::string(std::strerror(errno)));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

std::string FailureOf(const FleetMake& run, const std::string& boat, const std::string& log_path) {
  for (const char* stage : {"hull.pb", "lpp.pb", "rig.pb", "polar.pb", "rated.pb", "cert.pb"}) {
    const fs::path out = fs::path(run.out) / boat / stage;
    const fs::path log = out.string() + ".log";
    if (!fs::exists(out) && fs::exists(log))
      return std::string(stage) + ": " + FirstLines(ReadFileBytes(log), 3);
  }
  std::string tail;
  if (fs::exists(log_path)) {
    const std::string text = ReadFileBytes(log_path);
    const std::vector<std::string_view> lines = SplitLines(text);
    for (size_t i = lines.size() > 3 ? lines.size() - 3 : 0; i < lines.size(); ++i) {
      if (!tail.empty()) tail += ' ';
      tail.append(Trim(lines[i]));
    }
  }
  return "make failed: " + tail;
}

}  // namespace orc::fleet

#include "lib/fleet/fleet_run.h"

#include <algorithm>
#include <filesystem>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/io/stage_file.h"

namespace orc::fleet {
namespace {

namespace fs = std::filesystem;

// A certificate file, or nothing (with the reason in problem) when it is
// absent or unreadable.
std::optional<orc::v1::Certificate> ReadCertificate(const fs::path& path, std::string* problem) {
  if (!fs::exists(path)) return std::nullopt;
  try {
    return io::ReadStage<orc::v1::Certificate>(path.string());
  } catch (const InputError& e) {
    *problem = e.what();
    return std::nullopt;
  }
}

}  // namespace

FleetRun ReadFleetRun(const std::string& out_dir, const std::string& fleet_dir) {
  if (!fs::is_directory(out_dir)) {
    throw InputError(out_dir +
                     ": not a folder — expected the OUT folder of a fleet run (Makefile.fleet)");
  }
  FleetRun run;
  run.out_dir = out_dir;
  run.fleet_dir = fleet_dir;
  const fs::path recorded = fs::path(out_dir) / ".make" / "fleet";
  if (run.fleet_dir.empty() && fs::exists(recorded)) {
    run.fleet_dir = ReadFileBytes(recorded.string());
    while (!run.fleet_dir.empty() &&
           (run.fleet_dir.back() == '\n' || run.fleet_dir.back() == '\r')) {
      run.fleet_dir.pop_back();
    }
  }
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(out_dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_directory() && name[0] != '.') names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    BoatRun b;
    b.name = name;
    std::string problem;
    b.computed = ReadCertificate(fs::path(out_dir) / name / "cert.pb", &problem);
    if (!b.computed && problem.empty()) problem = "no cert.pb (see summary.txt)";
    std::string published_problem;
    if (!run.fleet_dir.empty()) {
      b.published =
          ReadCertificate(fs::path(run.fleet_dir) / name / "published.pb", &published_problem);
    }
    if (!b.published && published_problem.empty()) {
      b.published = ReadCertificate(fs::path(out_dir) / name / "published.pb", &published_problem);
    }
    b.problem = problem.empty()             ? published_problem
                : published_problem.empty() ? problem
                                            : problem + "; " + published_problem;
    run.boats.push_back(std::move(b));
  }
  return run;
}

}  // namespace orc::fleet

#pragma once

#include <string>
#include <vector>

namespace orc::fleet {

// A run of the fleet pipeline (Makefile.fleet) on a fleet folder.
struct FleetMake {
  std::string makefile;  // Makefile.fleet
  std::string fleet;     // FLEET: one folder per boat
  std::string out;       // OUT: the mirror of stage files
  std::string bin;       // BIN: the stage binaries
  std::string rules;     // RULES; empty: the Makefile's default
  int jobs = 1;          // make -j
};

// Makes the given targets (paths under out) with make -k, its output to
// log_path; returns make's exit code. InputError when make cannot be
// started, InternalError when it cannot be waited for.
int MakeTargets(const FleetMake& run, const std::vector<std::string>& targets,
                const std::string& log_path);

// Why a boat of the run has no target file: the first failed stage's log
// (pipeline order), its first lines; or the end of the make log.
std::string FailureOf(const FleetMake& run, const std::string& boat, const std::string& log_path);

}  // namespace orc::fleet

#pragma once

#include <CLI/CLI.hpp>

#include <chrono>
#include <functional>
#include <string>

#include "lib/rules/rules_read.h"

namespace orc::tools {

// What the usage text of a tool says: a one-line purpose, an example command
// and the related tools.
struct ToolInfo {
  const char* name;
  const char* purpose;
  const char* example;
  const char* related;
};

// The frame every executable shares: --help, --version, --quiet, --verbose,
// one summary line on success, and the exit codes of docs/conventions.md (0 done,
// 1 bad usage or input with nothing written, 2 done with warnings recorded in
// the output, 3 internal failure). main() is
//   Tool tool(info); ...bind options on tool.app()...; return tool.Run(argc, argv, body);
class Tool {
 public:
  explicit Tool(const ToolInfo& info);

  CLI::App& app() { return app_; }
  bool quiet() const { return quiet_; }
  bool verbose() const { return verbose_; }

  // Parses the command line, then runs body, which returns 0 or 2. Catches
  // everything: InputError gives 1, anything else 3.
  int Run(int argc, char** argv, const std::function<int()>& body);

  // The one line printed on success (to stderr, unless --quiet), with the time.
  void Summary(const std::string& line) const;
  // Printed only with --verbose (to stderr).
  void Detail(const std::string& line) const;
  // A warning, printed unless --quiet (to stderr).
  void Warn(const std::string& line) const;

  // Adds --rules-digest (lib/rules kRulesDigestHelp) to a stage that reads
  // rules: given it, the stage's inputs are not required, and the body
  // prints the digest of the parts it reads (rules_digest() true) instead.
  void AddRulesDigest();
  bool rules_digest() const { return rules_digest_; }
  // With --rules-digest, prints the line of read (rules::RulesReadLine) to
  // stdout and returns true: the body then returns 0.
  bool PrintRulesDigest(const rules::RulesRead& read) const;

 private:
  ToolInfo info_;
  CLI::App app_;
  bool quiet_ = false;
  bool verbose_ = false;
  bool rules_digest_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace orc::tools

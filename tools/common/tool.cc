#include "tools/common/tool.h"

#include <cstdio>
#include <exception>
#include <iostream>

#include "lib/core/error.h"
#include "lib/core/version.h"
#include "lib/rules/rules.h"
#include "lib/rules/rules_read.h"

namespace orc::tools {

extern const char* const kCommit;  // gen/commit.cc, from tools/common/commit.cmake

Tool::Tool(const ToolInfo& info) : info_(info), app_(info.purpose, info.name) {
  app_.set_version_flag("--version", std::string(info.name) + " " + kVersion);
  app_.add_flag("-q,--quiet", quiet_, "Print nothing on success");
  app_.add_flag("-v,--verbose", verbose_, "Print details of the computation");
  app_.footer(std::string("Example:\n  ") + info.example + "\n\nRelated tools: " + info.related +
              "\n\nExit codes: 0 done; 1 bad usage or input (nothing written); 2 done with "
              "warnings recorded in the output; 3 internal failure.");
}

int Tool::Run(int argc, char** argv, const std::function<int()>& body) {
  start_ = std::chrono::steady_clock::now();
  try {
    try {
      for (int i = 1; i < argc && app_.get_option_no_throw("--rules-digest"); ++i) {
        if (std::string(argv[i]) != "--rules-digest") continue;
        for (CLI::Option* option : app_.get_options()) option->required(false);
      }
      app_.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      std::cout << app_.help();
      return 0;
    } catch (const CLI::CallForAllHelp&) {
      std::cout << app_.help("", CLI::AppFormatMode::All);
      return 0;
    } catch (const CLI::CallForVersion&) {
      std::cout << info_.name << " " << kVersion << "\ncommit " << kCommit << "\nrules "
                << rules::DefaultRules().id << " (compiled in; --rules replaces them)\n";
      return 0;
    } catch (const CLI::ParseError& e) {
      std::cerr << info_.name << ": " << e.what() << "\nRun '" << info_.name
                << " --help' for usage.\n";
      return 1;
    }
    if (quiet_ && verbose_) {
      std::cerr << info_.name << ": --quiet and --verbose exclude each other\n";
      return 1;
    }
    return body();
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << info_.name << ": " << e.what() << "\n";
    return 3;
  } catch (...) {
    std::cerr << info_.name << ": unknown internal failure\n";
    return 3;
  }
}

void Tool::AddRulesDigest() {
  app_.add_flag("--rules-digest", rules_digest_, rules::kRulesDigestHelp);
}

bool Tool::PrintRulesDigest(const rules::RulesRead& read) const {
  if (rules_digest_) std::cout << rules::RulesReadLine(read) << "\n";
  return rules_digest_;
}

void Tool::Summary(const std::string& line) const {
  if (quiet_) return;
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  char time[32];
  std::snprintf(time, sizeof(time), " (%.3f s)", seconds);
  std::cerr << info_.name << ": " << line << time << "\n";
}

void Tool::Detail(const std::string& line) const {
  if (verbose_) std::cerr << info_.name << ": " << line << "\n";
}

void Tool::Warn(const std::string& line) const {
  if (!quiet_) std::cerr << info_.name << ": warning: " << line << "\n";
}

}  // namespace orc::tools

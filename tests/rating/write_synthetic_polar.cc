// Writes the synthetic polar of tests/rating/synthetic_polar.h as a stage
// file, for the end-to-end tests of da-nmp and certify (vpp-solve's output
// in shape, no VPP's numbers): write_synthetic_polar polar.pb. Built into
// build/test-bin, not beside the tools.
#include <exception>
#include <iostream>
#include <string>

#include "lib/io/stage_file.h"
#include "tests/rating/synthetic_polar.h"

int main(int argc, char** argv) {
  const std::string usage =
      "usage: write_synthetic_polar polar.pb (a test polar, not a velocity prediction)\n";
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::cout << usage;
    return 0;
  }
  if (argc != 2) {
    std::cerr << usage;
    return 1;
  }
  try {
    orc::v1::Polar polar = orc::testing::SyntheticPolar();
    polar.mutable_provenance()->set_tool("write_synthetic_polar");
    orc::io::WriteStage(argv[1], polar);
  } catch (const std::exception& e) {
    std::cerr << "write_synthetic_polar: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

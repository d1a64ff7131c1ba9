// The lpp executable end to end: off2hull then lpp on a written .OFF file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lib/io/stage_file.h"
#include "lib/offsets/off_writer.h"
#include "proto/lpp.pb.h"
#include "tests/hull/analytic_hulls.h"
#include "tests/support/test_data.h"

namespace {

// Exit code of a shell command, its stdout into out.
int Shell(const std::string& command, std::string* out = nullptr) {
  const std::string dir = orc::testing::TempDir("shell");
  const std::string capture = dir + "/stdout";
  const int status = std::system((command + " > " + capture + " 2>" + dir + "/stderr").c_str());
  if (out) {
    std::ifstream in(capture);
    std::stringstream s;
    s << in.rdbuf();
    *out = s.str();
  }
  return WEXITSTATUS(status);
}

std::string Bin(const char* name) { return std::string(ORC_BIN_DIR) + "/" + name; }

class LppTool : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = orc::testing::TempDir("lpp");
    orc::testing::BoxSpec b;
    b.keel_span = 1.5;
    b.rudder_span = 1.0;
    std::ofstream(dir_ + "/boat.off") << orc::offsets::WriteOffsetFile(orc::testing::BoxHull(b));
    ASSERT_EQ(Shell(Bin("off2hull") + " " + dir_ + "/boat.off -o " + dir_ + "/hull.pb"), 0);
  }
  std::string dir_;
};

TEST_F(LppTool, BareHullWritesLppWithTheDefaultsWarning) {
  std::string report;
  // Exit 2: computed, with the no-boat-file warning recorded.
  EXPECT_EQ(Shell(Bin("lpp") + " " + dir_ + "/hull.pb -o " + dir_ + "/lpp.pb --report", &report),
            2);
  const orc::v1::Lpp lpp = orc::io::ReadStage<orc::v1::Lpp>(dir_ + "/lpp.pb");
  ASSERT_GE(lpp.provenance().warnings_size(), 1);
  EXPECT_NE(lpp.provenance().warnings(0).find("no boat file"), std::string::npos);
  EXPECT_EQ(lpp.provenance().tool(), "lpp");
  EXPECT_EQ(lpp.provenance().inputs(0).role(), "hull");
  EXPECT_NE(report.find("HYDROSTATICS"), std::string::npos);
  EXPECT_EQ(lpp.appendages_size(), 2);
  // --show prints the same printout from the file.
  std::string shown;
  EXPECT_EQ(Shell(Bin("lpp") + " --show " + dir_ + "/lpp.pb", &shown), 0);
  EXPECT_EQ(shown, report);
}

TEST_F(LppTool, SameInputsGiveTheSameBytes) {
  ASSERT_EQ(Shell(Bin("lpp") + " -q " + dir_ + "/hull.pb -o " + dir_ + "/a.pb"), 2);
  ASSERT_EQ(Shell(Bin("lpp") + " -q " + dir_ + "/hull.pb -o " + dir_ + "/b.pb"), 2);
  std::ifstream a(dir_ + "/a.pb", std::ios::binary), b(dir_ + "/b.pb", std::ios::binary);
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  EXPECT_EQ(sa.str(), sb.str());
}

TEST_F(LppTool, BadUsageWritesNothing) {
  EXPECT_EQ(Shell(Bin("lpp") + " " + dir_ + "/hull.pb"), 1);  // no -o
  EXPECT_EQ(Shell(Bin("lpp") + " " + dir_ + "/missing.pb -o " + dir_ + "/x.pb"), 1);
  EXPECT_EQ(Shell(Bin("lpp") + " " + dir_ + "/hull.pb -o " + dir_ + "/x.pb --volume-rows 1"), 1);
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/x.pb"));
}

}  // namespace

#include "lib/io/stage_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/io/provenance.h"
#include "proto/hull.pb.h"
#include "proto/rules.pb.h"
#include "tests/support/test_data.h"

namespace orc::io {
namespace {

namespace fs = std::filesystem;

orc::v1::Hull SmallHull() {
  orc::v1::Hull hull;
  ProvenanceBuilder(*orc::v1::Hull::descriptor(), "test")
      .Input("offsets", "abc")
      .Options("--x 1")
      .StampInto(&hull);
  hull.mutable_header()->set_loa_m(10.5);
  auto* s = hull.add_stations();
  s->set_x_m(1.25);
  s->add_points()->set_y_m(0.5);
  return hull;
}

TEST(StageFile, FormatFromExtension) {
  EXPECT_EQ(FormatFromPath("a/hull.pb"), Format::kBinary);
  EXPECT_EQ(FormatFromPath("hull.txtpb"), Format::kText);
  EXPECT_EQ(FormatFromPath("hull.json"), Format::kJson);
  EXPECT_THROW(FormatFromPath("hull.xml"), InputError);
}

TEST(StageFile, RoundTripsInAllThreeFormats) {
  const std::string dir = orc::testing::TempDir("roundtrip");
  const orc::v1::Hull hull = SmallHull();
  for (const char* ext : {".pb", ".txtpb", ".json"}) {
    const std::string path = dir + "/hull" + ext;
    WriteStage(path, hull);
    auto back = ReadStage<orc::v1::Hull>(path);
    EXPECT_EQ(back.SerializeAsString(), hull.SerializeAsString()) << ext;
    auto any = ReadAnyStage(path);
    EXPECT_EQ(any->GetDescriptor()->full_name(), "orc.v1.Hull");
    EXPECT_EQ(any->SerializeAsString(), hull.SerializeAsString()) << ext;
  }
}

TEST(StageFile, SameMessageSameBytes) {
  const std::string dir = orc::testing::TempDir("determinism");
  WriteStage(dir + "/a.pb", SmallHull());
  WriteStage(dir + "/b.pb", SmallHull());
  EXPECT_EQ(ReadFileBytes(dir + "/a.pb"), ReadFileBytes(dir + "/b.pb"));
}

TEST(StageFile, RejectsAnotherSchemaWithAClearMessage) {
  const std::string dir = orc::testing::TempDir("schema");
  orc::v1::Rules rules;
  ProvenanceBuilder(*orc::v1::Rules::descriptor(), "test").StampInto(&rules);
  WriteStage(dir + "/rules.pb", rules);
  try {
    ReadStage<orc::v1::Hull>(dir + "/rules.pb");
    FAIL() << "no error";
  } catch (const InputError& e) {
    // Both the expected and the found stage, in a user's words.
    EXPECT_NE(std::string(e.what()).find("rules.pb: expected hull.pb (orc.v1.Hull), got a rules "
                                         "file (orc.v1.Rules), made by test"),
              std::string::npos)
        << e.what();
  }
}

TEST(StageFile, RejectsAnotherMajorVersion) {
  const std::string dir = orc::testing::TempDir("major");
  orc::v1::Hull hull = SmallHull();
  hull.mutable_provenance()->set_schema_major(2);
  WriteStage(dir + "/hull.txtpb", hull);
  EXPECT_THROW(ReadStage<orc::v1::Hull>(dir + "/hull.txtpb"), InputError);
  EXPECT_THROW(ReadAnyStage(dir + "/hull.txtpb"), InputError);
}

TEST(StageFile, RejectsJunkAndNamesTheFile) {
  const std::string dir = orc::testing::TempDir("junk");
  for (const char* ext : {".pb", ".txtpb", ".json"}) {
    const std::string path = dir + "/junk" + ext;
    std::ofstream(path) << "\x01\x02 this is not a stage file {";
    try {
      ReadAnyStage(path);
      FAIL() << ext;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
    }
  }
}

TEST(StageFile, TextParseErrorNamesTheLine) {
  const std::string dir = orc::testing::TempDir("textline");
  const std::string path = dir + "/hull.txtpb";
  std::ofstream(path) << "provenance { schema: \"orc.v1.Hull\" schema_major: 1 }\n"
                         "header {\n  loa_m: 10\n  no_such_field: 3\n}\n";
  try {
    ReadStage<orc::v1::Hull>(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":4:"), std::string::npos) << e.what();
  }
}

TEST(StageFile, RefusesToWriteNaNOrMissingProvenance) {
  const std::string dir = orc::testing::TempDir("nan");
  orc::v1::Hull hull = SmallHull();
  hull.mutable_stations(0)->mutable_points(0)->set_z_m(std::nan(""));
  try {
    WriteStage(dir + "/hull.pb", hull);
    FAIL();
  } catch (const InternalError& e) {
    EXPECT_NE(std::string(e.what()).find("stations[0].points[0].z_m"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(dir + "/hull.pb"));
  orc::v1::Hull bare;
  EXPECT_THROW(WriteStage(dir + "/bare.pb", bare), InternalError);
  EXPECT_TRUE(fs::is_empty(dir));  // no temporary file left behind
}

TEST(StageFile, WriteIntoMissingFolderFailsCleanly) {
  EXPECT_THROW(WriteStage("/nonexistent-folder/hull.pb", SmallHull()), InputError);
}

}  // namespace
}  // namespace orc::io

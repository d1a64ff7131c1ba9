#include "lib/io/output_paths.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "lib/core/error.h"
#include "lib/io/atomic_file.h"
#include "tests/support/test_data.h"

namespace orc::io {
namespace {

std::string Refusal(const std::vector<OutputPath>& outputs,
                    const std::vector<std::string>& inputs = {}) {
  try {
    CheckOutputs(outputs, inputs);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckOutputs, AcceptsNamesThatSayWhatTheyHold) {
  EXPECT_EQ(Refusal({{"-o", "cert.pb", OutputKind::kStage},
                     {"--html", "cert.HTML", OutputKind::kHtml},
                     {"--text", "cert.txt", OutputKind::kText},
                     {"--csv", "", OutputKind::kCsv},  // not asked for
                     {"-o", "boat.OFF", OutputKind::kOffsets},
                     {"-o", "r.jsonl", OutputKind::kJsonLines}}),
            "");
  EXPECT_EQ(Refusal({{"-o", "a/hull.txtpb", OutputKind::kStage}}), "");
  EXPECT_EQ(Refusal({{"-o", "a/hull.json", OutputKind::kStage}}), "");
}

// hullgen -o x.pb wrote offset text into a .pb; certify --html c.pb wrote
// HTML over the certificate.
TEST(CheckOutputs, RefusesANameOfAnotherFormat) {
  const std::string offsets = Refusal({{"-o", "x.pb", OutputKind::kOffsets}});
  EXPECT_NE(offsets.find(
                "-o x.pb: an ORC offset file is written here, so the file name must end in .off"),
            std::string::npos)
      << offsets;
  const std::string html = Refusal({{"--html", "c.pb", OutputKind::kHtml}});
  EXPECT_NE(html.find("must end in .html or .htm"), std::string::npos) << html;
  const std::string stage = Refusal({{"-o", "cert.html", OutputKind::kStage}});
  EXPECT_NE(stage.find("must end in .pb, .txtpb or .json"), std::string::npos) << stage;
  EXPECT_NE(Refusal({{"-o", "results", OutputKind::kText}}), "");
  EXPECT_NE(Refusal({{"-o", "out/.txt", OutputKind::kText}}), "");
}

TEST(CheckOutputs, RefusesTwoOutputsWithOnePath) {
  const std::string dir = orc::testing::TempDir("outputs_same");
  const std::string same = Refusal(
      {{"-o", dir + "/c.txt", OutputKind::kText}, {"--text", dir + "/./c.txt", OutputKind::kText}});
  EXPECT_NE(same.find("-o and --text both name"), std::string::npos) << same;
  // Also through a symbolic link to the folder.
  std::filesystem::create_directory_symlink(dir, dir + "/link");
  EXPECT_NE(Refusal({{"-o", dir + "/a.pb", OutputKind::kStage},
                     {"--copy", dir + "/link/a.pb", OutputKind::kStage}}),
            "");
}

TEST(CheckOutputs, RefusesToReplaceAnInput) {
  const std::string dir = orc::testing::TempDir("outputs_input");
  WriteFileAtomic(dir + "/boat.txtpb", "x");
  const std::string message = Refusal({{"-o", dir + "/boat.txtpb", OutputKind::kStage}},
                                      {dir + "/hull.pb", dir + "/boat.txtpb"});
  EXPECT_NE(message.find("is also an input"), std::string::npos) << message;
}

}  // namespace
}  // namespace orc::io

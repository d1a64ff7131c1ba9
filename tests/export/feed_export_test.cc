// Every published certificate of the shared 2026 feed exports to every
// format, and its semicolon grid reads back complete, with no row beating
// the optimum VMG. Skips without ../shared.
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "lib/core/units.h"
#include "lib/export/polar_export.h"
#include "lib/export/polar_grid.h"
#include "lib/feed/feed_reader.h"
#include "tests/export/polar_readers.h"
#include "tests/export/test_polars.h"
#include "tests/support/test_data.h"

namespace orc::polars {
namespace {

TEST(FeedExport, EveryPublishedCertificateExports) {
  SHARED_OR_SKIP(feed_dir, "data/orc-feed-2026");
  size_t certificates = 0;
  for (const auto& entry : std::filesystem::directory_iterator(feed_dir)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".json" && ext != ".csv") continue;
    const feed::FeedContents feed =
        feed::ReadFeedFile(io::LoadFile(entry.path().string()), testing::Rules());
    for (const feed::FeedCertificate& fc : feed.certificates) {
      const std::string ref = fc.certificate.identity().ref_no();
      SCOPED_TRACE(entry.path().filename().string() + " " + ref);
      const SailingPolar p = SailingPolarOf(fc.certificate, ref + ".pb");
      // The readers refuse anything but finite numbers.
      ExportOptions o;
      o.format = PolarFormat::kCsv;
      ASSERT_EQ(testing::ReadCsvGrid(ExportPolar(p, o)).tws.size(), p.winds.size());
      o.format = PolarFormat::kExpedition;
      ASSERT_EQ(testing::ReadExpedition(ExportPolar(p, o)).size(), p.winds.size());
      o.format = PolarFormat::kJson;
      google::protobuf::Struct json;
      ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(ExportPolar(p, o), &json).ok());
      o.format = PolarFormat::kGrid;
      const testing::ReadGrid grid = testing::ReadSemicolonGrid(ExportPolar(p, o));
      ASSERT_EQ(grid.tws.size(), p.winds.size());
      for (size_t r = 0; r < grid.twa.size(); ++r) {
        const double c = std::cos(units::Radians(grid.twa[r]));
        for (size_t k = 0; k < grid.tws.size(); ++k) {
          const VmgPoint& opt = c > 0 ? p.winds[k].beat() : p.winds[k].run();
          // Printed to 0.01 kt: 0.005 of speed.
          ASSERT_LE(*grid.speed[r][k] * std::abs(c), units::MsToKnots(opt.vmg_ms()) + 0.005)
              << grid.twa[r] << " deg, " << grid.tws[k] << " kt";
        }
      }
      ++certificates;
    }
  }
  EXPECT_GT(certificates, 100u);
  std::cerr << certificates << " published certificates exported\n";
}

}  // namespace
}  // namespace orc::polars

#include "tests/export/test_polars.h"

#include "lib/certificate/certify.h"
#include "lib/feed/feed_reader.h"
#include "lib/rating/da_nmp.h"
#include "lib/rules/rules.h"
#include "tests/rating/synthetic_boat.h"
#include "tests/rating/synthetic_polar.h"
#include "tests/support/test_data.h"

namespace orc::testing {

const orc::v1::RatingRules& Rules() { return rules::DefaultRules().rules.rating(); }

polars::SailingPolar SyntheticVpp() {
  return polars::SailingPolarOf(SyntheticPolar(), Rules(), "synthetic/polar.pb");
}

orc::v1::Certificate SyntheticCertificate() {
  std::vector<std::string> warnings;
  const orc::v1::Rated rated = rating::RunDaNmp({}, SyntheticCruiserRacer(), SyntheticPolar(),
                                                Rules(), "polar.pb", &warnings);
  certificate::CertifyInput in;
  in.yacht_name = "Synthetic \"Test\"";
  in.sail_no = "GER 4711";
  in.age_year = 2010;
  in.loa_m = 10.5;
  in.imsl_m = 9.0;
  return certificate::RunCertify({}, in, rated, Rules(), "rated.pb");
}

orc::v1::Certificate PublishedCertificate() {
  const feed::FeedContents feed =
      feed::ReadJsonFeed(io::LoadFile(FixturePath("feed/fin-excerpt.json")), Rules());
  return feed.certificates.at(0).certificate;
}

std::vector<polars::SailingPolar> EverySource() {
  return {SyntheticVpp(), polars::SailingPolarOf(SyntheticCertificate(), "cert.pb"),
          polars::SailingPolarOf(PublishedCertificate(), "feed.pb")};
}

}  // namespace orc::testing

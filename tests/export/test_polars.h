#pragma once

#include <vector>

#include "lib/export/sailing_polar.h"
#include "proto/certificate.pb.h"
#include "proto/rules_rating.pb.h"

namespace orc::testing {

const orc::v1::RatingRules& Rules();

// tests/rating/synthetic_polar.h as read by polar-export (polar.pb).
polars::SailingPolar SyntheticVpp();
// That polar through da-nmp and certify: a certificate with its curves.
orc::v1::Certificate SyntheticCertificate();
// The first certificate of tests/data/feed/fin-excerpt.json, as orcfeed
// import reads it (ORC's published allowances, no curves).
orc::v1::Certificate PublishedCertificate();
// One polar of each kind the formats tell apart, in this order: SyntheticVpp,
// SyntheticCertificate ("cert.pb"), PublishedCertificate ("feed.pb").
std::vector<polars::SailingPolar> EverySource();

}  // namespace orc::testing

#pragma once

#include <vector>

#include "proto/certificate.pb.h"
#include "proto/rules_rating.pb.h"

namespace orc::rating {

// A Time-on-Distance number with its Time-on-Time, 600 / ToD (8.2.2),
// computed from the unrounded ToD.
orc::v1::SingleNumber MakeSingleNumber(const orc::v1::RatingRules& rules, double tod_s_per_nm);

// Class Division Length (8.2.4, eq 8.5): (IMSL + RL)/2 with RL = VMG^2 /
// (Fn^2 g) and VMG the beat VMG at 12 kt in m/s.
double ClassDivisionLength(const orc::v1::RatingRules& rules, const orc::v1::TimeAllowances& table,
                           double imsl_m);

// Every single and triple number derivable from the table alone, and CDL:
// All Purpose (on CR), Windward/Leeward (on WL), Coastal (OSN, on OC),
// predominantly upwind and downwind, triple numbers offshore (CR) and
// inshore (WL). GPH, which needs winds the table lacks, is left 0.
orc::v1::Scoring ScoringFromAllowances(const orc::v1::RatingRules& rules,
                                       const orc::v1::TimeAllowances& table, double imsl_m);

// CR at one wind speed of a polar, for GPH.
struct WindAllowance {
  double tws_kt = 0;
  double s_per_nm = 0;
};

// General Purpose Handicap (8.2, 8.1.2): the average over the GPH winds of
// 3600 / (wind-averaged CR speed). cr must hold every wind the averaging
// reaches except 0 kt (where the speed is the rule's speed_at_zero_wind).
// InputError naming the missing wind otherwise.
double GeneralPurposeHandicap(const orc::v1::GphRule& rule, const std::vector<WindAllowance>& cr);

// The winds GPH needs (positive ones), in increasing order.
std::vector<double> GphWinds(const orc::v1::GphRule& rule);

}  // namespace orc::rating

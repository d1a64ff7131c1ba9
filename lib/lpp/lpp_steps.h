#pragma once

#include <string>
#include <vector>

#include "lib/hull/waterplane.h"
#include "lib/lpp/dimensioned_appendages.h"
#include "lib/lpp/flotation.h"
#include "lib/lpp/freeboards.h"
#include "lib/lpp/hydrostatics.h"
#include "lib/lpp/inputs.h"
#include "lib/lpp/stability.h"
#include "proto/hull.pb.h"
#include "proto/lpp.pb.h"
#include "proto/rules_lpp.pb.h"

// The steps of RunLpp (lpp.h), in the order it takes them. Each fills its
// part of lpp.pb and returns what the later steps need; each can be run and
// tested on its own, given the results of the steps before it.

namespace orc::lpp {

// 4.1: the hull with its appendages stripped, meshed for the wetted surface.
// InputError naming hull_file when no canoe body is left.
HullModel StrippedHull(const orc::v1::Hull& hull, const std::string& hull_file,
                       const LppOptions& options, const orc::v1::LppRules& rules,
                       std::vector<std::string>* warnings);

// 4.2.1: the hull floating at the measured freeboards (or at the offsets'
// Z = 0), LSM0, and the hydrostatics of the measurement trim.
struct MeasurementTrim {
  FreeboardStations freeboards;
  hull::Waterplane plane;
  double loa_m = 0;
  double lsm0_m = 0;
  DescribeContext context;  // Describe at the measurement water's density
};
// Fills lpp.inputs (the echo of the measurement inputs), lsm0_m and
// measurement_trim. InputError when the freeboards sink the sheer or lift
// the hull out of the water.
MeasurementTrim FloatMeasurementTrim(const HullModel& model, const orc::v1::Hull& hull,
                                     const std::string& hull_file, const LppInputs& inputs,
                                     const orc::v1::LppRules& rules, orc::v1::Lpp* out,
                                     std::vector<std::string>* warnings);

// 4.1: the light ship's centre of gravity, its VCG from the inclining test
// (or a measured RM@1); without one, provisional until the sailing trim
// gives the default RM's VCG.
struct LightShipCg {
  bool inclined = false;
  double km_m = 0;  // metacentre above the measurement-trim origin
  hull::Point3 g;
};
// Fills the VCG source and inclining echo of lpp.inputs. InputError for a
// GM that is not positive.
LightShipCg FindLightShipCg(const HullModel& model, const MeasurementTrim& measurement,
                            const LppInputs& inputs, orc::v1::Lpp* out);

// 4.2.2: the sailing trim, whose sail weights need RM25 and, without an
// inclining test, whose default RM (eq 4.33) sets the light ship's VCG:
// both iterated to a fixed point.
struct SailingTrim {
  hull::Waterplane plane;
  Loading loading;
  orc::v1::SailingTrim weights;
  orc::v1::DefaultRm default_rm;  // the default RM's trim (no inclining test)
  double x_mast_m = 0;            // 0: no mast position
  double x_hbi_m = 0;             // where HBI is taken: the mast, else the sails' centre
  double sail_area_m2 = 0;        // upwind sail area of the heeling arm
  DescribeContext context;        // Describe in sea water
};
// Fills sailing_trim_weights and sailing_trim; updates light->g when the VCG
// comes from the default RM. InputError when the sailing displacement needs
// more than the hull's volume.
SailingTrim FloatSailingTrim(const HullModel& model, const orc::v1::Hull& hull,
                             const MeasurementTrim& measurement, const LppInputs& inputs,
                             const orc::v1::LppRules& rules, LightShipCg* light, orc::v1::Lpp* out);

// 4.2.6, 4.2.7: the effective draft (MHSD of hull and keel, of the boards,
// bulb and wing effects). Returns the dimensioned appendages (.DXT data,
// and a double rudder's second blade) placed on the hull.
std::vector<PlacedAppendage> DescribeDraft(const HullModel& model, const orc::v1::Hull& hull,
                                           const SailingTrim& sailing, const LppInputs& inputs,
                                           const orc::v1::LppRules& rules, orc::v1::Lpp* out);

// The transom, the stripped appendages (strips, and their state in both
// trims) and the dimensioned ones. Returns the stripped appendages as
// described upright in sailing trim.
std::vector<orc::v1::Appendage> DescribeAppendagesAndTransom(
    const HullModel& model, const MeasurementTrim& measurement, const SailingTrim& sailing,
    const std::vector<PlacedAppendage>& placed, const orc::v1::LppRules& rules, orc::v1::Lpp* out);

// 4.4: the righting moment curve, RM1, RM25, LPS, crew righting moment,
// RMV terms, and the default RM (for comparison when inclined).
void DescribeStability(const HullModel& model, const MeasurementTrim& measurement,
                       const LightShipCg& light, const SailingTrim& sailing,
                       const LppInputs& inputs, const LppOptions& options,
                       const orc::v1::LppRules& rules, orc::v1::Lpp* out,
                       std::vector<std::string>* warnings);

// 4.4.1: the asymmetric curve with the movable ballast to windward (water
// ballast, canting keel), when the boat has any.
void DescribeMovableBallast(const HullModel& model, const MeasurementTrim& measurement,
                            const SailingTrim& sailing, const LppInputs& inputs,
                            const LppOptions& options, const orc::v1::LppRules& rules,
                            orc::v1::Lpp* out, std::vector<std::string>* warnings);

// The VPP's tables: the heel table (sailing displacement, free trim) with
// the wetting of the dimensioned appendages, the volume table, and for
// yachts with foils the heel table at every volume (3.5.2).
void BuildVppTables(const HullModel& model, const SailingTrim& sailing,
                    const std::vector<orc::v1::Appendage>& appendages,
                    const std::vector<PlacedAppendage>& placed, const LppOptions& options,
                    const orc::v1::LppRules& rules, orc::v1::Lpp* out);

// 3.4.4: the sailing trim with one side's water ballast tanks filled (the
// heavier displacement of the runs with the tanks full): its hydrostatics
// upright and at every heel of the heel table, its righting arm curve with
// the water to windward and, for fresh water ballast, on the centreline,
// and RMV; nothing without tanks.
void DescribeWaterBallast(const HullModel& model, const MeasurementTrim& measurement,
                          const SailingTrim& sailing,
                          const std::vector<orc::v1::Appendage>& appendages,
                          const std::vector<PlacedAppendage>& placed, const LppInputs& inputs,
                          const LppOptions& options, const orc::v1::LppRules& rules,
                          orc::v1::Lpp* out, std::vector<std::string>* warnings);

// Dimensions, the sheer profile and freeboards at the ends.
void DescribeDimensions(const HullModel& model, const MeasurementTrim& measurement,
                        const SailingTrim& sailing, orc::v1::Lpp* out);

}  // namespace orc::lpp

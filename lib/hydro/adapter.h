#pragma once

#include <vector>

#include "lib/hydro/parameters.h"
#include "proto/boat.pb.h"
#include "proto/lpp.pb.h"
#include "proto/rig.pb.h"
#include "proto/rules_hydro.pb.h"

// The hydrodynamic parameters from the stage files: lpp.pb (the hull
// conditions at heel and submerged volume, appendages, transom), the boat
// file (propeller, boards, centreboard, trim tab, construction) and
// riganal's rig.pb (rig weights and rated areas for the gyradius).

namespace orc::hydro {

// The VPP run of 3.4-3.5 a model is built for: canting keel on the
// centreline or fully canted, lifting boards up or down, the windward water
// ballast tank full, semi- or full foiling.
struct HydroRun {
  bool keel_canted = false;
  bool boards_down = false;
  // 3.4.4: the hull at the heavier displacement of lpp's
  // stability.water_ballast (its heel table and appendage wetting).
  bool water_ballast = false;
  // 3.5.3: the foils' lift coefficient fixed by eq 3.19, the hull out of
  // the water when they carry the weight.
  bool full_foiling = false;
};

// Fills from the boat file and rig.pb: propeller, centreboard, hull
// material, trim tab, the induced-drag configuration and canard of the run,
// and the gyradius inputs that do not come from the hull (all but lcg_x_m).
// InputError naming the boat-file field when a value cannot be used.
void ApplyBoat(const orc::v1::Boat& boat, const orc::v1::RigAnalysis& rig, const HydroRun& run,
               HydroParameters* p);

// A row of lpp.pb's volume table the semi-foiling model sails on (3.5.2)
// and its volume over the sailing volume (row 0): after row 0 every row of
// positive volume below the last one taken, volume decreasing.
struct VolumeRow {
  int row = 0;
  double fraction = 1;
};
std::vector<VolumeRow> VolumeRowsOf(const orc::v1::Lpp& lpp);

// The parameters of one VPP run: ApplyBoat, then the conditions from
// lpp.pb's heel table (stability.water_ballast's with the tank full) (and, for yachts with foils,
// its volume table, the two combined as heel row + volume row - upright row), its appendages
// (strips of the stripped ones, one strip per dimensioned one, boards up or
// down as the run says, each cut to its wetted portion where the foils lift
// the hull, 3.5.1), the canoe body's lift line, MHSD at every heel, its
// transom and, for the full-foiling run, the flying conditions (3.5.3).
// InputError naming the lpp.pb field when the file cannot give a usable
// model.
HydroParameters HydroParametersFrom(const orc::v1::Lpp& lpp, const orc::v1::Boat& boat,
                                    const orc::v1::RigAnalysis& rig, const HydroRun& run);

}  // namespace orc::hydro

#include "lib/certificate/certify_input.h"

#include "lib/certificate/measurements.h"

namespace orc::certificate {
namespace {

// The feed's letters.
std::string Division(orc::v1::Division d) {
  switch (d) {
    case orc::v1::DIVISION_CRUISER_RACER: return "C";
    case orc::v1::DIVISION_RACER: return "R";
    case orc::v1::DIVISION_SPORTBOAT: return "S";
    default: return "";
  }
}

std::string CertificateType(orc::v1::CertificateType t) {
  return t == orc::v1::CERTIFICATE_TYPE_CLUB ? std::string("CLUB") : std::string("INTL");
}

}  // namespace

CertifyInput CertifyInputOf(const orc::v1::Boat& boat, const orc::v1::RigAnalysis& rig,
                            const rating::RatingHull& hull, const orc::v1::Lpp* lpp) {
  CertifyInput in;
  const auto& id = boat.identity();
  in.yacht_name = id.name();
  in.sail_no = id.sail_number();
  in.nat_auth = id.nation();
  in.class_name = id.class_name();
  in.designer = id.designer();
  in.builder = id.builder();
  in.owner = id.owner();
  in.club = id.club();
  in.cert_type = CertificateType(id.certificate_type());
  in.division = Division(id.division());
  in.age_year = id.age_date().year();
  in.age_month = id.age_date().month();
  in.series_date = id.series_date();
  in.measurement_date = id.measurement_date();
  in.offset_file = id.offset_file();
  in.measurer = id.measurer();
  in.loa_m = hull.loa_m;
  in.imsl_m = hull.imsl_m;
  in.draft_m = hull.draft_m;
  in.max_beam_m = hull.max_beam_m;
  in.displacement_kg = hull.displacement_kg;
  in.sailing_displacement_kg = hull.sailing_displacement_kg;
  in.crew_weight_declared = boat.crew().has_crew_weight_kg();
  in.default_crew_weight_kg = hull.default_crew_weight_kg;
  in.crew_weight_kg =
      in.crew_weight_declared ? boat.crew().crew_weight_kg() : hull.default_crew_weight_kg;
  in.wetted_surface_m2 = hull.wetted_surface_m2;
  in.stability_index = hull.stability_index;
  const auto& areas = rig.rated_areas();
  in.area_main_m2 = areas.main_measured_m2() > 0 ? areas.main_measured_m2() : areas.main_m2();
  in.area_jib_m2 = areas.jib_m2();
  in.area_symmetric_m2 = areas.symmetric_m2();
  in.area_asymmetric_m2 = areas.asymmetric_m2();
  in.measurements = MeasurementsOf(boat, rig, lpp);
  in.hull_from_lpp = lpp != nullptr;
  if (lpp != nullptr) {
    for (const std::string& w : lpp->provenance().warnings())
      in.input_warnings.push_back("lpp.pb: " + w);
  }
  for (const std::string& w : rig.provenance().warnings())
    in.input_warnings.push_back("rig.pb: " + w);
  return in;
}

}  // namespace orc::certificate

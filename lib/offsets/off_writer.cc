#include "lib/offsets/off_writer.h"

#include <cstdio>
#include <string>

#include "lib/core/units.h"

namespace orc::offsets {
namespace {

template <class... Args>
void Line(std::string* out, const char* format, Args... args) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), format, args...);
  *out += buf;
  *out += "\n";
}

}  // namespace

std::string WriteOffsetFile(const orc::v1::Hull& hull) {
  const auto& h = hull.header();
  const bool metric = h.units() != orc::v1::OFFSET_UNITS_FEET_HUNDREDTHS;
  const double header_scale = metric ? 1.0 : 1.0 / units::kFoot;     // m -> m or ft
  const double body_scale = metric ? 1000.0 : 100.0 / units::kFoot;  // m -> mm or ft*100
  std::string out;
  Line(&out, "%9.9s,%10.10s,%5.5s,%4d,%-7.7s,%-24.24s,%5.5s", h.time().c_str(), h.date().c_str(),
       h.measurer().c_str(), h.machine_code(), h.file_name().c_str(), h.class_name().c_str(),
       h.age_date().c_str());
  if (h.has_us()) {
    const double f = 1.0 / units::kFoot;
    Line(&out, "%8.3f,%7.3f,%7.3f,%7.3f", -99.0, h.us().fflap_m() * f, h.us().falap_m() * f,
         h.us().fgolap_m() * f);
    Line(&out, "%8.3f,%7.3f,%7.3f,%7.3f", h.us().lbglap_m() * f, h.us().klepfg(), 0.0, 0.0);
  } else {
    const auto& m = h.metric();
    const double k = header_scale;
    Line(&out, "%8.3f,%7.3f,%7.3f,%7.3f", m.sffp_starboard_m() * k, m.ffpv_starboard_m() * k,
         m.sffp_port_m() * k, m.ffpv_port_m() * k);
    Line(&out, "%8.3f,%7.3f,%7.3f,%7.3f", m.safp_starboard_m() * k, m.fapv_starboard_m() * k,
         m.safp_port_m() * k, m.fapv_port_m() * k);
  }
  Line(&out, "%8d,%7.3f,%7.3f,%7.3f", hull.stations_size(), h.loa_m() * header_scale,
       h.sfj_m() * header_scale, h.sfbi_m() * header_scale);
  for (int i = 0; i < hull.stations_size(); ++i) {
    const auto& s = hull.stations(i);
    Line(&out, "%10.2f,%3d,%3d,%3d,%4d", s.x_m() * body_scale, s.points_size(), int(s.side()),
         int(s.code()), s.number() > 0 ? s.number() : i + 1);
    for (const auto& p : s.points()) {
      Line(&out, "%10.2f,%10.2f,%3d", p.z_m() * body_scale, p.y_m() * body_scale, p.code());
    }
  }
  if (hull.has_double_rudder_line()) {
    const auto& r = hull.double_rudder();
    const double k = header_scale;
    Line(&out, "%7.3f,%7.3f,%7.3f,%7.3f,%7.3f,%7.3f,%7.3f,%7.3f", r.y_offset_m() * k,
         r.x_offset_m() * k, r.span_m() * k, r.chord_root_m() * k, r.chord_tip_m() * k,
         r.thickness_root_m() * k, r.thickness_tip_m() * k, units::Degrees(r.angle_rad()));
  }
  for (const auto& t : hull.trailer_lines()) out += t + "\n";
  return out;
}

}  // namespace orc::offsets

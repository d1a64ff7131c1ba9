#pragma once

#include <vector>

#include "lib/hull/immersion.h"
#include "lib/hull/sections.h"
#include "lib/hull/surface.h"
#include "lib/hull/waterplane.h"

namespace orc::lpp {

// The stripped hull and a surface mesh of each of its bodies.
class HullModel {
 public:
  HullModel(hull::HullGeometry geometry, int mesh_samples);

  const hull::HullGeometry& geometry() const { return geometry_; }
  int bodies() const { return int(geometry_.bodies.size()); }
  const hull::SurfaceMesh& mesh(int body) const { return meshes_[size_t(body)]; }
  // The geometry's contour sums, for ImmerseBody.
  const hull::GeometrySums* sums() const { return &sums_; }
  // Bounds of the plane function cos(heel) z - sin(heel) y - slope x over
  // the hull (its extremes over each station's bounding rectangle): below
  // the first the hull is dry, above the second it is under water.
  void HeightRange(double heel, double slope, double* low, double* high) const;

 private:
  struct StationBox {
    double x, y_low, y_high, z_low, z_high;
  };
  hull::HullGeometry geometry_;
  std::vector<hull::SurfaceMesh> meshes_;
  hull::GeometrySums sums_;
  std::vector<StationBox> boxes_;
};

// Every body below one waterplane.
struct Flotation {
  hull::Waterplane plane;
  hull::Immersion canoe;                    // body 0
  std::vector<hull::Immersion> appendages;  // body b at index b - 1
  double volume = 0;                        // all bodies, m3
  hull::Point3 centre;                      // centre of buoyancy, all bodies
  double waterplane_area = 0;               // all bodies
  double waterplane_x = 0;
  double waterplane_xx = 0;
};

// The canoe body with the options (attenuated integrals), the appendages
// without.
Flotation Float(const HullModel& model, const hull::Waterplane& plane,
                const hull::ImmersionOptions& canoe_options = {});

// The righting arm of a centre of gravity g at a flotation: the horizontal
// distance of the centre of buoyancy from g, across the boat, positive when
// the buoyancy rights the boat (eta_B - eta_G).
double RightingArm(const Flotation& f, const hull::Point3& g);

// The free-trim condition: the centre of buoyancy is on the vertical
// through g along the boat, (B - G) parallel to the plane's normal
// (-slope, -sin heel, cos heel). Its residual in m.
double TrimResidual(const Flotation& f, const hull::Point3& g);

// A start for a solve at another heel: the plane of f turned to heel about
// the centre of the canoe body's waterplane (at the LCF, on the waterline),
// which keeps the immersed volume to first order in the change of heel.
hull::Waterplane TurnedTo(const Flotation& f, double heel);

struct Equilibrium {
  Flotation flotation;
  bool converged = false;
  int evaluations = 0;
};

// The plane at the heel and slope of start whose height floats volume.
Equilibrium SolveSinkage(const HullModel& model, const hull::Waterplane& start, double volume);

// The plane at the heel of start floating volume at free trim about g.
Equilibrium SolveFreeTrim(const HullModel& model, const hull::Waterplane& start, double volume,
                          const hull::Point3& g);

}  // namespace orc::lpp

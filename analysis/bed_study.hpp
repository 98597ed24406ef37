// Measures of a confined bed in one frame and the study of a heating run built from them (the paper's
// Figs. 4-8): <F> over particle-particle contacts, <Z> with and without rattlers, the solid fraction
// between the plane walls, <T>, the top wall's height in mean diameters, <r^(3/2)> (the Hertz scaling
// F ~ sqrt(R) d^(3/2) of Fig. 8); then P(f), f = F/<F>, at chosen times, the line <F> = a + b <r^(3/2)>
// with R^2, and the two-sample KS distance of P(f) between the first and the last frame.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "analysis/force_statistics.hpp"
#include "analysis/packing_measures.hpp"
#include "mechanics/vec3.hpp"

namespace tpd::analysis {

struct BedSnapshot {
  double time = 0.0;  // [s]
  int dimension = 3;
  std::vector<mechanics::Vec3> position;  // [m]
  std::vector<double> radius;             // [m]
  std::vector<std::pair<std::int64_t, std::int64_t>> contact_pair;  // (i, j), j < 0: a wall
  std::vector<double> contact_force;      // [N] elastic normal force per contact
  std::vector<mechanics::Vec3> wall_point, wall_normal;  // [m], [-] per plane wall
  std::vector<double> temperature;        // [K]; empty without conduction
  std::vector<mechanics::Vec3> cylinder;  // [m] per cylinder wall: (axis x, axis y, radius)
  double grain_weight = 0.0;  // [N] the mean grain's weight m g; 0 when unknown (older frames, no gravity)
};

struct BedMeasures {
  double mean_force = 0.0;      // [N] over particle-particle contacts
  Coordination coordination;    // [-]
  double solid_fraction = 0.0;  // [-] area (2D) or volume (3D) fraction of the box between the plane walls
  double mean_temperature = 0.0;  // [K]; NaN without conduction
  double top_height = 0.0;      // [d_p] box height (y in 2D, z in 3D) over the mean diameter
  double mean_r_3_2 = 0.0;      // [m^1.5] mean of r^(3/2)
  // [-] 2 C / N over the contacts that carry load: f = F / <F> > 1e-2 and F above the mean grain's weight
  // (the second test only when the weight is known)
  double coordination_loaded = 0.0;
};

// The normal forces of the particle-particle contacts [N].
std::vector<double> pair_forces(const BedSnapshot& s);
BedMeasures measure_bed(const BedSnapshot& s);

struct ForceDistribution {
  double requested_time = 0.0, time = 0.0;  // [s] from the origin; time is the nearest frame's
  Histogram linear, log;
};

struct StudyResult {
  std::size_t frames = 0;
  std::vector<ForceDistribution> distributions;
  LinearFit force_vs_r_3_2;            // <F> [N] against <r^(3/2)> [m^1.5]
  double ks_first_last = 0.0;          // [-]
  double mean_force_ratio_end = 0.0;   // [-] <F>/<F>(0) at the last frame
};

// Fed frame by frame, in time order. Frames before the origin are not counted; set_origin starts
// the study over and counts the last frame given if it was taken at the origin (the frame that
// ended the previous stage is the heat stage's first). A later frame at the origin's time (the packing
// relaxed before the heating) replaces it.
class HeatingStudy {
 public:
  HeatingStudy(std::vector<double> times, int bins);
  void set_origin(double origin);  // [s]
  void add(const BedSnapshot& s, const BedMeasures& m);
  std::optional<double> origin() const { return origin_; }
  // <F> at the origin [N]; nullopt before the first counted frame.
  std::optional<double> initial_mean_force() const { return f0_; }
  StudyResult result() const;

 private:
  struct Kept {
    double time = 0.0;
    std::vector<double> forces;
    double mean_force = 0.0, mean_r_3_2 = 0.0;
  };
  void count(const Kept& k);
  void set_origin_without_last(double origin);
  std::vector<double> times_;
  int bins_;
  std::optional<double> origin_;
  std::optional<Kept> last_given_;
  std::optional<double> f0_;
  std::vector<double> first_forces_, last_forces_;
  double last_mean_force_ = 0.0;
  std::vector<double> mean_force_, mean_r32_;
  std::vector<std::optional<Kept>> nearest_;  // per requested time: the nearest counted frame so far
};

}  // namespace tpd::analysis

// Bed measures per frame and the streaming heating study; see bed_study.hpp.
#include "analysis/bed_study.hpp"

#include <cmath>
#include <limits>

namespace tpd::analysis {

std::vector<double> pair_forces(const BedSnapshot& s) {
  std::vector<double> forces;
  forces.reserve(s.contact_force.size());
  for (std::size_t c = 0; c < s.contact_pair.size(); ++c)
    if (s.contact_pair[c].second >= 0) forces.push_back(s.contact_force[c]);
  return forces;
}

BedMeasures measure_bed(const BedSnapshot& s) {
  BedMeasures m;
  m.mean_force = mean(pair_forces(s));
  m.coordination = coordination(s.position.size(), s.contact_pair, s.dimension);
  std::size_t loaded = 0;
  for (std::size_t c = 0; c < s.contact_pair.size(); ++c)
    if (s.contact_pair[c].second >= 0 && s.contact_force[c] > 1e-2 * m.mean_force && s.contact_force[c] > s.grain_weight) ++loaded;
  m.coordination_loaded = s.position.empty() ? 0.0 : 2.0 * static_cast<double>(loaded) / static_cast<double>(s.position.size());
  const Box box = box_from_walls(s.wall_point, s.wall_normal, s.position, s.radius, s.dimension);
  m.solid_fraction = solid_fraction(box, s.radius, s.dimension);
  m.mean_temperature = s.temperature.empty() ? std::numeric_limits<double>::quiet_NaN() : mean(s.temperature);
  double d_mean = 0.0;
  for (double r : s.radius) m.mean_r_3_2 += r * std::sqrt(r), d_mean += 2.0 * r;
  if (!s.radius.empty()) {
    m.mean_r_3_2 /= static_cast<double>(s.radius.size());
    d_mean /= static_cast<double>(s.radius.size());
    m.top_height = (s.dimension == 2 ? box.hi.y - box.lo.y : box.hi.z - box.lo.z) / d_mean;
  }
  return m;
}

HeatingStudy::HeatingStudy(std::vector<double> times, int bins)
    : times_(std::move(times)), bins_(bins), nearest_(times_.size()) {}

void HeatingStudy::set_origin(double origin) {
  set_origin_without_last(origin);
  if (last_given_ && last_given_->time == origin) count(*last_given_);
}

void HeatingStudy::set_origin_without_last(double origin) {
  origin_ = origin;
  f0_.reset();
  first_forces_.clear();
  last_forces_.clear();
  mean_force_.clear();
  mean_r32_.clear();
  nearest_.assign(times_.size(), std::nullopt);
}

void HeatingStudy::add(const BedSnapshot& s, const BedMeasures& m) {
  Kept k{s.time, pair_forces(s), m.mean_force, m.mean_r_3_2};
  if (origin_ && s.time == *origin_) set_origin_without_last(*origin_);  // a later state of the origin's instant
  if (origin_ && s.time >= *origin_) count(k);
  last_given_ = std::move(k);
}

void HeatingStudy::count(const Kept& k) {
  if (!f0_) {
    f0_ = k.mean_force;
    first_forces_ = k.forces;
  }
  last_forces_ = k.forces;
  last_mean_force_ = k.mean_force;
  mean_force_.push_back(k.mean_force);
  mean_r32_.push_back(k.mean_r_3_2);
  const double t = k.time - *origin_;
  for (std::size_t w = 0; w < times_.size(); ++w)
    if (!nearest_[w] || std::abs(t - times_[w]) < std::abs(nearest_[w]->time - *origin_ - times_[w])) nearest_[w] = k;
}

StudyResult HeatingStudy::result() const {
  StudyResult r;
  r.frames = mean_force_.size();
  for (std::size_t w = 0; w < times_.size(); ++w) {
    if (!nearest_[w]) continue;
    ForceDistribution d;
    d.requested_time = times_[w];
    d.time = nearest_[w]->time - *origin_;
    d.linear = force_distribution_linear(nearest_[w]->forces, bins_, 5.0);
    d.log = force_distribution_log(nearest_[w]->forces, bins_);
    r.distributions.push_back(std::move(d));
  }
  if (mean_force_.size() >= 2) r.force_vs_r_3_2 = fit_line(mean_r32_, mean_force_);
  if (!first_forces_.empty() && !last_forces_.empty()) r.ks_first_last = ks_distance(first_forces_, last_forces_);
  r.mean_force_ratio_end = f0_ && *f0_ > 0.0 ? last_mean_force_ / *f0_ : 0.0;
  return r;
}

}  // namespace tpd::analysis

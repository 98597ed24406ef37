// Snapshots, columns and JSON of the bed study; see bed_study_output.hpp.
#include "app/bed_study_output.hpp"

#include <cmath>
#include <limits>

#include "mechanics/grain_ids.hpp"

namespace tpd::app {
namespace {

// [N] the mean weight m g of the first `mobile` grains (the moving ones); 0 without their masses.
double mean_weight(const std::vector<double>& mass, std::size_t mobile, const mechanics::Vec3& gravity) {
  if (mobile == 0 || mass.size() < mobile) return 0.0;
  double sum = 0.0;  // [kg]
  for (std::size_t i = 0; i < mobile; ++i) sum += mass[i];
  return sum * norm(gravity) / static_cast<double>(mobile);
}

}  // namespace

analysis::BedSnapshot snapshot_of(const mechanics::MechanicsSystem& s,
                                  const mechanics::ContactGraph& contacts, const double* temperature) {
  analysis::BedSnapshot b;
  b.time = s.time;
  b.dimension = s.model.dimension;
  // The bed is the moving grains (the contact graph lists a glued grain's contacts as its wall's), in id
  // order as frames.h5 holds them (mechanics/grain_ids.hpp), so that a measure of this state and of its
  // frame read back sum in the same order.
  const mechanics::Particles& p = s.particles;
  const std::size_t mobile = p.mobile;
  mechanics::to_id_order(p, p.position.data(), mobile, b.position);
  mechanics::to_id_order(p, p.radius.data(), mobile, b.radius);
  mechanics::contacts_by_id(p, contacts, b.contact_pair, b.contact_force);
  for (const auto& w : s.walls.planes) {
    b.wall_point.push_back(w.point);
    b.wall_normal.push_back(w.normal);
  }
  if (temperature) mechanics::to_id_order(p, temperature, mobile, b.temperature);
  for (const auto& w : s.walls.cylinders) b.cylinder.push_back({w.axis_x, w.axis_y, w.radius});
  std::vector<double> mass;
  mechanics::to_id_order(p, p.mass.data(), mobile, mass);
  b.grain_weight = mean_weight(mass, mobile, s.gravity);
  return b;
}

analysis::BedSnapshot snapshot_of(io::Frame&& f) {
  analysis::BedSnapshot b;
  b.time = f.time;
  b.dimension = f.dimension;
  // The bed is the moving grains: drop the rough walls' glued grains, the last of the frame.
  const std::size_t mobile = f.position.size() - f.glued_wall.size();
  b.grain_weight = mean_weight(f.mass, mobile, f.gravity);
  f.position.resize(mobile);
  f.radius.resize(mobile);
  if (f.temperature.size() > mobile) f.temperature.resize(mobile);
  b.position = std::move(f.position);
  b.radius = std::move(f.radius);
  b.contact_pair = std::move(f.contact_pair);
  b.contact_force = std::move(f.contact_force);
  b.wall_point = std::move(f.wall_point);
  b.wall_normal = std::move(f.wall_normal);
  b.wall_point.resize(b.wall_normal.size());  // files keep one placeholder point when there are no planes
  b.temperature = std::move(f.temperature);
  b.cylinder = std::move(f.cylinder);
  return b;
}

ColumnTable<BedRow> bed_columns(bool with_temperature) {
  ColumnTable<BedRow> t;
  t.add("mean_force", "N", [](const BedRow& r) { return r.measures->mean_force; });
  t.add("mean_force_ratio", "-", [](const BedRow& r) {
    return r.ratio_origin && *r.ratio_origin > 0.0 ? r.measures->mean_force / *r.ratio_origin
                                                   : std::numeric_limits<double>::quiet_NaN();
  });
  t.add("coordination", "-", [](const BedRow& r) { return r.measures->coordination.all; });
  t.add("coordination_without_rattlers", "-", [](const BedRow& r) { return r.measures->coordination.without_rattlers; });
  t.add("rattlers", "-", [](const BedRow& r) { return static_cast<double>(r.measures->coordination.rattlers); });
  t.add("solid_fraction", "-", [](const BedRow& r) { return r.measures->solid_fraction; });
  if (with_temperature) t.add("mean_temperature", "K", [](const BedRow& r) { return r.measures->mean_temperature; });
  t.add("top_height", "d_p", [](const BedRow& r) { return r.measures->top_height; });
  t.add("mean_r_3_2", "m^1.5", [](const BedRow& r) { return r.measures->mean_r_3_2; });
  t.add("coordination_loaded", "-", [](const BedRow& r) { return r.measures->coordination_loaded; });
  return t;
}

namespace {
nlohmann::json histogram_json(const analysis::Histogram& h) { return {{"edges", h.edges}, {"density", h.density}}; }
}  // namespace

nlohmann::json study_json(const analysis::StudyResult& r, double origin) {
  nlohmann::json distributions = nlohmann::json::array();
  for (const auto& d : r.distributions)
    distributions.push_back({{"requested_time", d.requested_time}, {"time", d.time},
                             {"linear", histogram_json(d.linear)}, {"log", histogram_json(d.log)}});
  return {{"from", origin},
          {"frames", r.frames},
          {"force_distributions", distributions},
          {"mean_force_vs_r_3_2",
           {{"slope", r.force_vs_r_3_2.slope}, {"intercept", r.force_vs_r_3_2.intercept},
            {"r_squared", r.force_vs_r_3_2.r_squared}}},
          {"force_distribution_ks_first_last", r.ks_first_last},
          {"mean_force_ratio_end", r.mean_force_ratio_end}};
}

}  // namespace tpd::app

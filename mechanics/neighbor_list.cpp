// Cell list -> Verlet half list. Cells have edge >= 2 r_max + skin, so every pair in reach lies in
// the same or an adjacent cell; rows are sorted so the history merge on rebuild is one linear pass.
#include "mechanics/neighbor_list.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

namespace tpd::mechanics {

std::uint64_t NeighborList::next_stamp() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

bool NeighborList::update(const Particles& p) {
  if (valid(p)) return false;
  rebuild(p);
  return true;
}

bool NeighborList::valid(const Particles& p) const { return holds(drift(p, p.size())); }

NeighborList::Drift NeighborList::drift(const Particles& p, std::size_t count) const {
  const std::size_t n = p.size();
  if (position_at_build_.size() != n || count > n) return {std::numeric_limits<double>::infinity(), 0.0};
  Drift d;
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3 x = p.position[i] - position_at_build_[i];
    d.dx2 = std::max(d.dx2, dot(x, x));
    d.dr = std::max(d.dr, p.radius[i] - radius_at_build_[i]);
  }
  return d;
}

// A box around every finite grain in cells of edge >= 2 r_max + skin (at most 8 N + 64 of them).
struct NeighborList::CellGrid {
  Vec3 lo;                // [m] the box's lower corner
  double ex, ey, ez;      // [m] cell edges
  long nx, ny, nz;        // cells along x, y, z

  CellGrid(const Particles& p, double skin) {
    const std::size_t n = p.size();
    lo = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    Vec3 hi = -lo;
    double r_max = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& x = p.position[i];
      // A diverged grain (not finite) is binned into cell 0 and left to the run's health check.
      if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z)) continue;
      lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
      hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
      r_max = std::max(r_max, p.radius[i]);
    }
    double h = 2.0 * r_max + skin;  // [m] cell edge
    if (lo.x > hi.x) lo = hi = Vec3{};  // no finite position at all
    auto cells_along = [&](double extent) { return std::max<long>(1, static_cast<long>(std::min(extent / h, 1e9))); };
    nx = cells_along(hi.x - lo.x), ny = cells_along(hi.y - lo.y), nz = cells_along(hi.z - lo.z);
    // A scattered few particles must not allocate a huge grid: cap the cell count at 8 N.
    while (static_cast<double>(nx) * ny * nz > 8.0 * static_cast<double>(n) + 64.0) {
      h *= 1.5;
      nx = cells_along(hi.x - lo.x), ny = cells_along(hi.y - lo.y), nz = cells_along(hi.z - lo.z);
    }
    ex = (hi.x - lo.x) / nx, ey = (hi.y - lo.y) / ny, ez = (hi.z - lo.z) / nz;
  }
  std::size_t cells() const { return static_cast<std::size_t>(nx * ny * nz); }
  long cell_of(const Vec3& x) const {
    auto along = [](double v, double lo_v, double edge, long count) {
      if (!(edge > 0.0) || !std::isfinite(v)) return 0L;
      return std::clamp(static_cast<long>(std::clamp((v - lo_v) / edge, 0.0, 1e12)), 0L, count - 1);
    };
    return (along(x.z, lo.z, ez, nz) * ny + along(x.y, lo.y, ey, ny)) * nx + along(x.x, lo.x, ex, nx);
  }
};

void NeighborList::rebuild(const Particles& p) {
  ++rebuilds_;
  stamp_ = next_stamp();
  const std::size_t n = p.size();
  position_at_build_ = p.position;
  radius_at_build_ = p.radius;
  if (n == 0) {
    offset.assign(1, 0);
    partner.clear();
    history.clear();
    return;
  }
  const CellGrid grid(p, skin_);
  bin(p, grid);
  find_partners(p, grid);
  if (keep_history_) carry_history();
  offset.swap(new_offset_);
  partner.swap(new_partner_);
}

void NeighborList::bin(const Particles& p, const CellGrid& g) {
  const std::size_t n = p.size(), cells = g.cells();
  cell_start_.assign(cells + 1, 0);
  particle_cell_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const long c = g.cell_of(p.position[i]);
    particle_cell_[i] = static_cast<std::uint32_t>(c);
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_particles_.resize(n);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) cell_particles_[fill[particle_cell_[i]]++] = static_cast<std::uint32_t>(i);
}

void NeighborList::find_partners(const Particles& p, const CellGrid& g) {
  const std::size_t n = p.size();
  const long nx = g.nx, ny = g.ny, nz = g.nz;
  new_offset_.assign(n + 1, 0);
  new_partner_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (i >= p.mobile) {  // rows of glued grains: their partners j > i are glued too, and never touch them
      new_offset_[i + 1] = static_cast<std::uint32_t>(new_partner_.size());
      continue;
    }
    const std::uint32_t c = particle_cell_[i];
    const long cx = c % nx, cy = (c / nx) % ny, cz = c / (nx * ny);
    const std::size_t row_begin = new_partner_.size();
    for (long dz = -1; dz <= 1; ++dz) {
      const long z = cz + dz;
      if (z < 0 || z >= nz) continue;
      for (long dy = -1; dy <= 1; ++dy) {
        const long y = cy + dy;
        if (y < 0 || y >= ny) continue;
        for (long dx = -1; dx <= 1; ++dx) {
          const long x = cx + dx;
          if (x < 0 || x >= nx) continue;
          const std::size_t cell = static_cast<std::size_t>((z * ny + y) * nx + x);
          for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
            const std::uint32_t j = cell_particles_[k];
            if (j <= i) continue;
            const Vec3 d = p.position[j] - p.position[i];
            const double reach = p.radius[i] + p.radius[j] + skin_;
            if (dot(d, d) < reach * reach) new_partner_.push_back(j);
          }
        }
      }
    }
    std::sort(new_partner_.begin() + static_cast<long>(row_begin), new_partner_.end());
    new_offset_[i + 1] = static_cast<std::uint32_t>(new_partner_.size());
  }
}

// Both lists' rows are sorted: one merge per row finds the pairs in both.
void NeighborList::carry_history() {
  const std::size_t n = new_offset_.size() - 1;
  new_history_.assign(new_partner_.size(), Vec3{});
  if (offset.size() == n + 1) {
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t a = offset[i], b = new_offset_[i];
      const std::uint32_t a_end = offset[i + 1], b_end = new_offset_[i + 1];
      while (a < a_end && b < b_end) {
        if (partner[a] < new_partner_[b]) {
          ++a;
        } else if (partner[a] > new_partner_[b]) {
          ++b;
        } else {
          new_history_[b++] = history[a++];
        }
      }
    }
  }
  history.swap(new_history_);
}

void NeighborList::renumber(const std::vector<std::uint32_t>& order) {
  stamp_ = next_stamp();
  const std::size_t n = order.size();
  if (offset.size() != n + 1) return;  // no list yet: the next update builds one
  std::vector<std::uint32_t> slot(n);  // slot[old] = new
  for (std::size_t k = 0; k < n; ++k) slot[order[k]] = static_cast<std::uint32_t>(k);
  // Each pair under its new numbers, lower one first, collected by row.
  new_offset_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = offset[i]; k < offset[i + 1]; ++k) ++new_offset_[std::min(slot[i], slot[partner[k]]) + 1];
  for (std::size_t i = 0; i < n; ++i) new_offset_[i + 1] += new_offset_[i];
  new_partner_.resize(partner.size());
  new_history_.resize(history.size());
  std::vector<std::uint32_t> fill(new_offset_.begin(), new_offset_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = offset[i]; k < offset[i + 1]; ++k) {
      const std::uint32_t a = slot[i], b = slot[partner[k]];
      const std::uint32_t at = fill[std::min(a, b)]++;
      new_partner_[at] = std::max(a, b);
      // The spring is the partner's tangential displacement relative to the row's grain: a pair whose
      // two grains swap roles has its spring reversed.
      if (!history.empty()) new_history_[at] = a < b ? history[k] : -history[k];
    }
  // Rows sorted by partner, the springs with them (rows are short: insertion sort).
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = new_offset_[i] + 1; k < new_offset_[i + 1]; ++k)
      for (std::uint32_t m = k; m > new_offset_[i] && new_partner_[m - 1] > new_partner_[m]; --m) {
        std::swap(new_partner_[m - 1], new_partner_[m]);
        if (!history.empty()) std::swap(new_history_[m - 1], new_history_[m]);
      }
  offset.swap(new_offset_);
  partner.swap(new_partner_);
  history.swap(new_history_);
  auto permute = [&](auto& v) {
    if (v.size() != n) return;
    auto out = v;
    for (std::size_t k = 0; k < n; ++k) out[k] = v[order[k]];
    v.swap(out);
  };
  permute(position_at_build_);
  permute(radius_at_build_);
}

std::size_t NeighborList::bytes() const {
  return (offset.capacity() + partner.capacity() + cell_start_.capacity() + cell_particles_.capacity() +
          particle_cell_.capacity() + new_offset_.capacity() + new_partner_.capacity()) *
             sizeof(std::uint32_t) +
         (history.capacity() + new_history_.capacity() + position_at_build_.capacity()) * sizeof(Vec3) +
         radius_at_build_.capacity() * sizeof(double);
}

}  // namespace tpd::mechanics

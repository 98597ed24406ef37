// Assembly of L and b from the network: the pattern from triplets once, the values in place after that;
// products by L read its column arrays as rows (L is symmetric).
#include "thermal/heat_operator.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <stdexcept>

namespace tpd::thermal {
namespace {

std::uint64_t next_pattern_id() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

using RowMap = Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor>>;

RowMap rows_of(const Eigen::SparseMatrix<double>& L) {
  return RowMap(L.rows(), L.cols(), L.nonZeros(), L.outerIndexPtr(), L.innerIndexPtr(), L.valuePtr());
}

}  // namespace

HeatOperator::HeatOperator(ConductanceNetwork network, Eigen::VectorXd capacity, std::vector<double> wall_temperature)
    : network_(std::move(network)), capacity_(std::move(capacity)) {
  inv_capacity_ = capacity_.cwiseInverse();
  build_pattern();
  wall_temperature_ = std::move(wall_temperature);
  wall_temperature_.resize(network_.walls, 0.0);
  fill_source();
}

void HeatOperator::build_pattern() {
  const auto n = static_cast<Eigen::Index>(network_.nodes);
  const std::vector<Edge>& edges = network_.edges;
  bool sorted = true;
  for (std::size_t k = 0; k < edges.size() && sorted; ++k)
    sorted = edges[k].i < edges[k].j && (k == 0 || edges[k - 1].i < edges[k].i ||
                                         (edges[k - 1].i == edges[k].i && edges[k - 1].j < edges[k].j));
  if (!sorted) {
    build_pattern_from_triplets();
    return;
  }
  // Compressed columns straight from the edges (ascending (i, j)): column c holds the rows r < c (edges
  // (r, c)), then c, then the rows r > c (edges (c, r)); the same pattern the triplet assembly makes.
  // Written straight into L's compressed arrays (no second copy).
  laplacian_.resize(n, n);  // compressed, every column empty
  int* outer = laplacian_.outerIndexPtr();
  for (Eigen::Index c = 0; c < n; ++c) outer[c + 1] = 1;
  for (const Edge& e : edges) ++outer[e.i + 1], ++outer[e.j + 1];
  for (Eigen::Index c = 0; c < n; ++c) outer[c + 1] += outer[c];
  laplacian_.resizeNonZeros(outer[n]);
  int* inner = laplacian_.innerIndexPtr();
  std::vector<int> at(outer, outer + n);
  diagonal_.resize(static_cast<std::size_t>(n));
  slot_.resize(4 * edges.size() + network_.wall_links.size());
  std::size_t k = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto c = static_cast<std::size_t>(i);
    inner[at[c]] = static_cast<int>(i);
    diagonal_[c] = at[c]++;
    for (; k < edges.size() && edges[k].i == i; ++k) {
      const std::size_t j = edges[k].j;
      inner[at[c]] = static_cast<int>(j);  // row j of column i
      slot_[4 * k + 3] = at[c]++;
      inner[at[j]] = static_cast<int>(i);  // row i of column j
      slot_[4 * k + 2] = at[j]++;
    }
  }
  for (std::size_t e = 0; e < edges.size(); ++e) {
    slot_[4 * e] = diagonal_[edges[e].i];
    slot_[4 * e + 1] = diagonal_[edges[e].j];
  }
  for (std::size_t w = 0; w < network_.wall_links.size(); ++w)
    slot_[4 * edges.size() + w] = diagonal_[network_.wall_links[w].i];
  pattern_id_ = next_pattern_id();
  fill_values();
}

// The general assembly, for networks whose edges are not in ascending (i, j) order (hand-made ones).
void HeatOperator::build_pattern_from_triplets() {
  const auto n = static_cast<Eigen::Index>(network_.nodes);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(4 * network_.edges.size() + network_.wall_links.size() + n);
  for (const Edge& e : network_.edges) {
    t.emplace_back(e.i, e.i, e.conductance);
    t.emplace_back(e.j, e.j, e.conductance);
    t.emplace_back(e.i, e.j, -e.conductance);
    t.emplace_back(e.j, e.i, -e.conductance);
  }
  for (const WallLink& w : network_.wall_links) t.emplace_back(w.i, w.i, w.conductance);
  for (Eigen::Index i = 0; i < n; ++i) t.emplace_back(i, i, 0.0);  // a full diagonal: C + gamma L keeps one pattern
  laplacian_.resize(n, n);
  laplacian_.setFromTriplets(t.begin(), t.end());
  laplacian_.makeCompressed();
  const int* outer = laplacian_.outerIndexPtr();
  const int* rows = laplacian_.innerIndexPtr();
  slot_.resize(4 * network_.edges.size() + network_.wall_links.size());
  for (std::size_t k = 0; k < slot_.size(); ++k) {
    const auto r = t[k].row(), c = t[k].col();
    slot_[k] = std::lower_bound(rows + outer[c], rows + outer[c + 1], static_cast<int>(r)) - rows;
  }
  diagonal_.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i)
    diagonal_[static_cast<std::size_t>(i)] = std::lower_bound(rows + outer[i], rows + outer[i + 1], static_cast<int>(i)) - rows;
  pattern_id_ = next_pattern_id();
}

bool HeatOperator::find_slots() {
  const auto n = static_cast<Eigen::Index>(network_.nodes);
  // The pattern is the edges' exactly: as many off-diagonal entries as edge ends, and each found below.
  if (laplacian_.rows() != n || static_cast<Eigen::Index>(diagonal_.size()) != n ||
      laplacian_.nonZeros() - n != static_cast<Eigen::Index>(2 * network_.edges.size()))
    return false;
  const int* outer = laplacian_.outerIndexPtr();
  const int* rows = laplacian_.innerIndexPtr();
  // Edges come by ascending i, then j (i < j): column i is read downwards from its diagonal and column j
  // from its top, each with a cursor, so finding every slot is one pass over the pattern.
  cursor_.assign(outer, outer + n);
  slot_.resize(4 * network_.edges.size() + network_.wall_links.size());
  std::size_t k = 0;
  for (const Edge& e : network_.edges) {
    if (e.i >= e.j) return false;
    const auto find = [&](Eigen::Index column, int row) -> Eigen::Index {
      Eigen::Index& c = cursor_[static_cast<std::size_t>(column)];
      const int* at = std::lower_bound(rows + c, rows + outer[column + 1], row);
      if (at == rows + outer[column + 1] || *at != row) return -1;
      c = at - rows;
      return c;
    };
    const Eigen::Index ij = find(e.j, static_cast<int>(e.i));  // row i of column j
    const Eigen::Index ji = find(e.i, static_cast<int>(e.j));  // row j of column i
    if (ij < 0 || ji < 0) return false;
    slot_[k++] = diagonal_[e.i];
    slot_[k++] = diagonal_[e.j];
    slot_[k++] = ij;
    slot_[k++] = ji;
  }
  for (const WallLink& w : network_.wall_links) slot_[k++] = diagonal_[w.i];
  return true;
}

void HeatOperator::fill_values() {
  double* v = laplacian_.valuePtr();
  std::fill(v, v + laplacian_.nonZeros(), 0.0);
  std::size_t k = 0;
  for (const Edge& e : network_.edges) {
    v[slot_[k++]] += e.conductance;
    v[slot_[k++]] += e.conductance;
    v[slot_[k++]] += -e.conductance;
    v[slot_[k++]] += -e.conductance;
  }
  for (const WallLink& w : network_.wall_links) v[slot_[k++]] += w.conductance;
}

void HeatOperator::fill_source() {
  source_.setZero(static_cast<Eigen::Index>(network_.nodes));
  for (const WallLink& w : network_.wall_links) source_[w.i] += w.conductance * wall_temperature_[w.wall];
}

Change HeatOperator::set_network(const ConductanceNetwork& network) {
  network_.nodes = network.nodes;
  network_.walls = network.walls;
  network_.edges = network.edges;  // copies into the existing capacity
  network_.wall_links = network.wall_links;
  wall_temperature_.resize(network_.walls, 0.0);
  const bool same = find_slots();
  if (same) {
    fill_values();
    ++value_updates_;
  } else {
    build_pattern();
    ++pattern_rebuilds_;
  }
  fill_source();
  return same ? Change::values : Change::pattern;
}

void HeatOperator::set_capacity(const Eigen::VectorXd& capacity) {
  if (capacity.size() != capacity_.size()) throw std::logic_error("HeatOperator::set_capacity: another node count");
  capacity_ = capacity;
  inv_capacity_ = capacity_.cwiseInverse();
}

Change HeatOperator::set_wall_temperatures(const std::vector<double>& wall_temperature) {
  // Walls beyond the given list are at 0 K (no links reach them); compared in place, no copy.
  bool same = true;
  for (std::size_t w = 0; w < network_.walls && same; ++w)
    same = (w < wall_temperature.size() ? wall_temperature[w] : 0.0) == wall_temperature_[w];
  if (same) return Change::none;
  for (std::size_t w = 0; w < network_.walls; ++w) wall_temperature_[w] = w < wall_temperature.size() ? wall_temperature[w] : 0.0;
  fill_source();
  return Change::wall_temperatures;
}

void HeatOperator::rhs(const double* T, double* dTdt) const {
  const auto n = static_cast<Eigen::Index>(network_.nodes);
  Eigen::Map<const Eigen::VectorXd> t(T, n);
  Eigen::Map<Eigen::VectorXd> out(dTdt, n);
  out.noalias() = rows_of(laplacian_) * t;
  out = (source_ - out).cwiseProduct(inv_capacity_);
}

void HeatOperator::rhs_rows(const double* T, std::size_t lo, std::size_t hi, double* dTdt) const {
  const int* outer = laplacian_.outerIndexPtr();
  const int* inner = laplacian_.innerIndexPtr();
  const double* value = laplacian_.valuePtr();
  for (std::size_t i = lo; i < hi; ++i) {
    double lt = 0.0;  // (L T)_i [W]: L is symmetric, so column i's entries are row i's
    for (int k = outer[i]; k < outer[i + 1]; ++k) lt += value[k] * T[inner[k]];
    dTdt[i - lo] = (source_[static_cast<Eigen::Index>(i)] - lt) * inv_capacity_[static_cast<Eigen::Index>(i)];
  }
}

void HeatOperator::wall_heat_rows(const double* T_rows, std::size_t lo, std::size_t hi, double* Q) const {
  for (std::size_t w = 0; w < network_.walls; ++w) Q[w] = 0.0;
  for (const WallLink& l : network_.wall_links)
    if (l.i >= lo && l.i < hi) Q[l.wall] += l.conductance * (wall_temperature_[l.wall] - T_rows[l.i - lo]);
}

void HeatOperator::apply_jacobian(const double* v, double* Jv) const {
  const auto n = static_cast<Eigen::Index>(network_.nodes);
  Eigen::Map<const Eigen::VectorXd> x(v, n);
  Eigen::Map<Eigen::VectorXd> out(Jv, n);
  out.noalias() = rows_of(laplacian_) * x;
  out = -out.cwiseProduct(inv_capacity_);
}

void HeatOperator::wall_heat(const double* T, double* Q) const { thermal::wall_heat(network_, T, wall_temperature_, Q); }

double HeatOperator::energy(const double* T) const {
  const auto n = static_cast<Eigen::Index>(network_.nodes);
  return capacity_.dot(Eigen::Map<const Eigen::VectorXd>(T, n));
}

Eigen::SparseMatrix<double> HeatOperator::jacobian() const {
  Eigen::SparseMatrix<double> j = -(inv_capacity_.asDiagonal() * laplacian_);
  return j;
}

double HeatOperator::stability_limit() const {
  double limit = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < laplacian_.rows(); ++i) {
    const double d = laplacian_.coeff(i, i);
    if (d > 0.0) limit = std::min(limit, capacity_[i] / d);
  }
  return limit;
}

double HeatOperator::stiffness_ratio() const {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (Eigen::Index i = 0; i < laplacian_.rows(); ++i) {
    const double d = laplacian_.coeff(i, i);
    if (d <= 0.0) continue;
    lo = std::min(lo, d / capacity_[i]);
    hi = std::max(hi, d / capacity_[i]);
  }
  return hi > 0.0 ? hi / lo : 1.0;
}

}  // namespace tpd::thermal

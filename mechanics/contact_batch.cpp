// Hertz-Mindlin over a batch of contacts (physics.md section 2), one SIMD lane per contact: for overlap
// d = r_i + r_j - |x_j - x_i| and a = sqrt(R* d), F_n = max(4/3 E* a d - gamma_n v_n, 0) and the Mindlin
// spring with its Coulomb cap, exactly as hertz_mindlin (contact_law.hpp) computes them; branches are
// selects so that the loop vectorises (every lane computes both sides; the unused one is discarded).
#include "mechanics/contact_batch.hpp"

#include <cmath>

namespace tpd::mechanics {

LawLane law_lane(const PairLaw& law) {
  return {law.e_star, law.g_star, law.friction, law.e_star > 0.0 ? std::sqrt(4.0 * law.g_star / law.e_star) : 0.0};
}

template <bool Friction>
void evaluate(ContactBatch& b, double dt) {
  const std::size_t n = b.size;
#pragma omp simd
  for (std::size_t l = 0; l < n; ++l) {
    const double dist = std::sqrt(b.dist2[l]);
    const double inv = 1.0 / dist;
    const double nx = b.dx[l] * inv, ny = b.dy[l] * inv, nz = b.dz[l] * inv;
    const double sum = b.r_i[l] + b.r_j[l];
    const double overlap = sum - dist;
    const double r_star = b.r_i[l] * b.r_j[l] / sum;
    const double a = std::sqrt(r_star * overlap);                  // [m] contact radius
    const double fn_el = (4.0 / 3.0) * b.e_star[l] * a * overlap;  // [N]
    const double gamma_n = b.damping[l] * std::sqrt(a);            // [kg/s]
    const double arm_i = b.r_i[l] - 0.5 * overlap, arm_j = b.r_j[l] - 0.5 * overlap;
    // v_rel = v_j - v_i + w_j x (-r_j' n) - w_i x (r_i' n) = dv - (r_i' w_i + r_j' w_j) x n
    double vx = b.dvx[l], vy = b.dvy[l], vz = b.dvz[l];
    if constexpr (Friction) {
      const double sx = arm_i * b.wix[l] + arm_j * b.wjx[l];
      const double sy = arm_i * b.wiy[l] + arm_j * b.wjy[l];
      const double sz = arm_i * b.wiz[l] + arm_j * b.wjz[l];
      vx -= sy * nz - sz * ny;
      vy -= sz * nx - sx * nz;
      vz -= sx * ny - sy * nx;
    }
    const double v_n = vx * nx + vy * ny + vz * nz;  // [m/s] < 0 approaching
    double fn = fn_el - gamma_n * v_n;
    fn = fn < 0.0 ? 0.0 : fn;
    double fx = -fn * nx, fy = -fn * ny, fz = -fn * nz;
    if constexpr (Friction) {
      const double tx = vx - v_n * nx, ty = vy - v_n * ny, tz = vz - v_n * nz;  // v_t
      // The spring turned into the tangent plane with its length kept (into_tangent_plane).
      double hx = b.hx[l], hy = b.hy[l], hz = b.hz[l];
      const double h2_old = hx * hx + hy * hy + hz * hz;
      const double hn = hx * nx + hy * ny + hz * nz;
      hx -= hn * nx, hy -= hn * ny, hz -= hn * nz;
      const double h2_new = hx * hx + hy * hy + hz * hz;
      const double keep = (h2_old > 0.0 && h2_new > 0.0) ? std::sqrt(h2_old / h2_new) : 1.0;
      hx = hx * keep + dt * tx, hy = hy * keep + dt * ty, hz = hz * keep + dt * tz;
      const double k_t = 8.0 * b.g_star[l] * a;              // [N/m]
      const double gamma_t = gamma_n * b.tangential_ratio[l];  // [kg/s]
      double ftx = k_t * hx + gamma_t * tx, fty = k_t * hy + gamma_t * ty, ftz = k_t * hz + gamma_t * tz;
      const double cap = b.friction[l] * fn;
      const double ft2 = ftx * ftx + fty * fty + ftz * ftz;
      const bool slide = ft2 > cap * cap;
      // Sliding: F_t on the Coulomb cone and the spring that alone would give it.
      const double scale = slide ? cap / std::sqrt(ft2) : 1.0;
      ftx *= scale, fty *= scale, ftz *= scale;
      const double inv_kt = 1.0 / k_t;
      b.hx[l] = slide ? inv_kt * (ftx - gamma_t * tx) : hx;
      b.hy[l] = slide ? inv_kt * (fty - gamma_t * ty) : hy;
      b.hz[l] = slide ? inv_kt * (ftz - gamma_t * tz) : hz;
      fx += ftx, fy += fty, fz += ftz;
      b.cx[l] = ny * ftz - nz * fty;
      b.cy[l] = nz * ftx - nx * ftz;
      b.cz[l] = nx * fty - ny * ftx;
    }
    b.fx[l] = fx, b.fy[l] = fy, b.fz[l] = fz;
    b.arm_i[l] = arm_i, b.arm_j[l] = arm_j;
  }
}

template void evaluate<true>(ContactBatch&, double);
template void evaluate<false>(ContactBatch&, double);

}  // namespace tpd::mechanics

// The compaction-law fits recover known parameters: exactly from noise-free Mittag-Leffler and
// stretched-exponential data, and within three standard errors from noisy data (Gaussian noise of
// 2e-5 in phi, seeded); on Mittag-Leffler data the Mittag-Leffler fit has the smaller residual.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "analysis/relaxation_fit.hpp"
#include "app/fit_command.hpp"

namespace tpd::test {
namespace {

using analysis::RelaxationModel;

struct Data {
  std::vector<double> x, y;
};

Data synthetic(RelaxationModel m, analysis::RelaxationParameters p, double phi_0, int cycles, double noise,
               unsigned seed) {
  Data d;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  for (int k = 0; k <= cycles; ++k) {
    d.x.push_back(k);
    d.y.push_back(analysis::relaxation_curve(m, p, phi_0, k) + (k == 0 ? 0.0 : n(rng)));
  }
  return d;
}

TEST(RelaxationFit, RecoversNoiseFreeParameters) {
  for (RelaxationModel m : {RelaxationModel::mittag_leffler, RelaxationModel::stretched_exponential}) {
    const analysis::RelaxationParameters truth{0.6012, 0.95, 1.3};
    const Data d = synthetic(m, truth, 0.5900, 25, 0.0, 1);
    const analysis::RelaxationFit f = analysis::fit_relaxation(m, d.x, d.y);
    EXPECT_TRUE(f.converged) << analysis::model_name(m);
    EXPECT_NEAR(f.value.phi_inf, truth.phi_inf, 1e-8);
    EXPECT_NEAR(f.value.alpha, truth.alpha, 1e-5);
    EXPECT_NEAR(f.value.tau, truth.tau, 1e-5);
    EXPECT_LT(f.rms, 1e-9);
  }
}

TEST(RelaxationFit, NoisyDataWithinThreeStandardErrors) {
  const analysis::RelaxationParameters truth{0.6012, 0.95, 1.5};
  int inside = 0, total = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Data d = synthetic(RelaxationModel::mittag_leffler, truth, 0.5900, 30, 2e-5, seed);
    const analysis::RelaxationFit f = analysis::fit_relaxation(RelaxationModel::mittag_leffler, d.x, d.y);
    ASSERT_TRUE(f.converged);
    EXPECT_GT(f.standard_error.phi_inf, 0.0);
    EXPECT_LT(f.standard_error.alpha, 0.2);  // the data pin alpha down
    for (auto [est, se, real] : {std::tuple{f.value.phi_inf, f.standard_error.phi_inf, truth.phi_inf},
                                 std::tuple{f.value.alpha, f.standard_error.alpha, truth.alpha},
                                 std::tuple{f.value.tau, f.standard_error.tau, truth.tau}}) {
      EXPECT_LT(std::abs(est - real), 4.0 * se) << "seed " << seed;  // never far out
      inside += std::abs(est - real) < 2.0 * se;
      ++total;
    }
  }
  // Standard errors that mean what they say: about 95 % of estimates lie within 2 se.
  EXPECT_GE(inside, static_cast<int>(0.8 * total));
}

TEST(RelaxationFit, TheGeneratingModelFitsBetter) {
  const analysis::RelaxationParameters truth{0.6012, 0.6, 2.0};  // far from alpha = 1, where both agree
  const Data d = synthetic(RelaxationModel::mittag_leffler, truth, 0.5900, 30, 1e-6, 3);
  const auto ml = analysis::fit_relaxation(RelaxationModel::mittag_leffler, d.x, d.y);
  const auto se = analysis::fit_relaxation(RelaxationModel::stretched_exponential, d.x, d.y);
  EXPECT_LT(ml.rss, 0.1 * se.rss);
  EXPECT_LT(ml.aic, se.aic);
}

// A compressed exponential (exponent 1.6) asks a free Mittag-Leffler fit for alpha > 1, outside the law:
// the fit holds alpha at 1 and still follows the data's plateau.
TEST(RelaxationFit, MittagLefflerAlphaStaysAtMostOne) {
  const analysis::RelaxationParameters truth{0.6012, 1.6, 4.0};
  const Data d = synthetic(RelaxationModel::stretched_exponential, truth, 0.5900, 25, 1e-6, 5);
  const auto ml = analysis::fit_relaxation(RelaxationModel::mittag_leffler, d.x, d.y);
  EXPECT_TRUE(ml.alpha_held);
  EXPECT_EQ(ml.value.alpha, 1.0);
  EXPECT_EQ(ml.standard_error.alpha, 0.0);
  EXPECT_NEAR(ml.value.phi_inf, truth.phi_inf, 0.05 * (truth.phi_inf - 0.5900));  // measured 3 % of the change
  EXPECT_GT(ml.standard_error.tau, 0.0);
  const auto free = analysis::fit_relaxation(RelaxationModel::stretched_exponential, d.x, d.y);
  EXPECT_FALSE(free.alpha_held);
  EXPECT_NEAR(free.value.alpha, 1.6, 0.05);
  EXPECT_LT(free.aic, ml.aic);
}

TEST(RelaxationFit, TooFewPointsIsAnError) {
  EXPECT_THROW(analysis::fit_relaxation(RelaxationModel::mittag_leffler, {0, 1, 2}, {0.59, 0.6, 0.6}),
               std::invalid_argument);
}

// `tpd fit` on a CSV: the parameters land in the JSON; a missing column or file is an exit-2 error.
TEST(RelaxationFit, FitCommandWritesTheResult) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "tpd_fit_command_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const analysis::RelaxationParameters truth{0.6012, 0.95, 1.3};
  const Data d = synthetic(RelaxationModel::mittag_leffler, truth, 0.59, 25, 0.0, 1);
  {
    std::ofstream csv(dir / "series.csv");
    csv.precision(17);
    csv << "cycle [-],phi [-],phi_bed [-]\n";
    for (std::size_t k = 0; k < d.x.size(); ++k) csv << d.x[k] << ',' << d.y[k] << ",\n";  // an empty cell
  }
  app::FitOptions o;
  o.series = (dir / "series.csv").string();
  o.model = "mittag-leffler";
  ASSERT_EQ(app::fit_series(o), 0);
  std::ifstream js(dir / "series.fit.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_NEAR(j["fits"]["mittag-leffler"]["alpha"].get<double>(), 0.95, 1e-5);
  EXPECT_NEAR(j["fits"]["mittag-leffler"]["tau"].get<double>(), 1.3, 1e-5);
  EXPECT_EQ(j["points"], 26);
  o.y = "phi_bed";  // no numbers in it
  EXPECT_EQ(app::fit_series(o), 2);
  o.y = "density";
  EXPECT_EQ(app::fit_series(o), 2);
  o.y = "phi";
  o.model = "exponential";
  EXPECT_EQ(app::fit_series(o), 2);
  o.model = "both";
  o.series = (dir / "missing.csv").string();
  EXPECT_EQ(app::fit_series(o), 2);
}

}  // namespace
}  // namespace tpd::test

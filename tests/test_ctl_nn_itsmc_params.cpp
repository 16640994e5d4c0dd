// The proposed controller's own parameters that the paper makes self-defeating (issue 10):
// each test measures the problem on the paper's values (NnItsmcGains::paper(), `preset: paper`)
// in the paper's scenarios on the project's plant, and pins the engineered default that removes
// it (docs/controllers.md, "Engineered defaults"). Putting a default back to the paper's value
// turns the test of that default red (tried for alpha1, xi_f, the p layout, leakage and the
// projection bounds).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "mrm/controllers/nn_itsmc.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/simulator.hpp"
#include "test_ctl_support.hpp"

using namespace mrm;

namespace {

// What one run of the proposed controller shows, per joint.
struct JointMeasure {
  double rmse_after_1s = 0.0;  // rad, over t in [1 s, end]: the start-up transient excluded
  double rmse = 0.0;           // rad, whole run (RunSummary)
  double saturated_fraction = 0.0;
  double max_f_torque = 0.0;  // N m, max |F_hat| / B: the F network's share of u
  double max_p_hat = 0.0, max_eps_hat = 0.0, max_gamma_hat = 0.0, max_abs_u = 0.0;
  double p_hat_at_5s = 0.0, p_hat_at_end = 0.0;
  int p_rank = 0;  // effective rank of the p network's activations on the visited |s|
};

struct Config {
  NnItsmcGains gains;
  NnItsmcOptions options;
};

// Records, at every control instant, the diagnostics the tests look at.
class Recorder final : public TrajectorySink {
 public:
  Recorder(const NnItsmcGains& g, int dof)
      : g_(g),
        basis_(RbfBasis<1>::diagonal(g.p_centre_min, g.p_centre_max, g.p_width)),
        joints_(static_cast<std::size_t>(dof)),
        sum_sq_(static_cast<std::size_t>(dof), 0.0),
        gram_(static_cast<std::size_t>(dof), Eigen::Matrix<double, kRbfNodes, kRbfNodes>::Zero()) {}

  void begin(const Simulator& sim) override {
    const auto& c = sim.controller();
    f_ = ctl_test::diagnostic_index(c, "f_hat");
    p_ = ctl_test::diagnostic_index(c, "p_hat");
    eps_ = ctl_test::diagnostic_index(c, "eps_hat");
    gamma_ = ctl_test::diagnostic_index(c, "gamma_hat");
    s_ = ctl_test::diagnostic_index(c, "s");
  }
  void row(const Simulator& sim) override {
    const auto& c = sim.controller();
    const double B = 1.0 / (g_.rotor_inertia * g_.gear_ratio);
    const bool settled = sim.time() >= 1.0;
    if (settled) ++n_settled_;
    for (std::size_t j = 0; j < joints_.size(); ++j) {
      const int i = static_cast<int>(j);
      JointMeasure& m = joints_[j];
      const double e = sim.state().q[i] - sim.q_ref()[i];
      if (settled) sum_sq_[j] += e * e;
      m.max_f_torque = std::max(m.max_f_torque, std::abs(c.diagnostic(f_, i)) / B);
      const double p = c.diagnostic(p_, i);
      m.max_p_hat = std::max(m.max_p_hat, p);
      m.max_eps_hat = std::max(m.max_eps_hat, c.diagnostic(eps_, i));
      m.max_gamma_hat = std::max(m.max_gamma_hat, std::abs(c.diagnostic(gamma_, i)));
      m.max_abs_u = std::max(m.max_abs_u, std::abs(sim.command()[i]));
      if (sim.step_index() == 50000) m.p_hat_at_5s = p;
      m.p_hat_at_end = p;
      const auto phi = basis_.activations(Eigen::Matrix<double, 1, 1>(std::abs(c.diagnostic(s_, i))));
      gram_[j] += phi * phi.transpose();
    }
  }
  void end(const Simulator&) override {
    for (std::size_t j = 0; j < joints_.size(); ++j) {
      joints_[j].rmse_after_1s = std::sqrt(sum_sq_[j] / static_cast<double>(std::max(1L, n_settled_)));
      // Singular values of the activation matrix = square roots of the Gram matrix's eigenvalues;
      // count those above 1 % of the largest.
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kRbfNodes, kRbfNodes>> es(gram_[j]);
      const auto ev = es.eigenvalues();
      const double top = ev.maxCoeff();
      for (int k = 0; k < kRbfNodes; ++k)
        if (ev[k] > 1e-4 * top) ++joints_[j].p_rank;
    }
  }
  std::vector<JointMeasure> joints() const { return joints_; }

 private:
  NnItsmcGains g_;
  RbfBasis<1> basis_;
  std::vector<JointMeasure> joints_;
  std::vector<double> sum_sq_;
  std::vector<Eigen::Matrix<double, kRbfNodes, kRbfNodes>> gram_;
  long n_settled_ = 0;
  int f_ = -1, p_ = -1, eps_ = -1, gamma_ = -1, s_ = -1;
};

// Runs the paper scenario `file` (for `duration` s) with the proposed controller at `config` on
// every joint (the shipped mrm3's modules all have the struct's I_m and gamma).
std::vector<JointMeasure> measure(const std::string& file, const Config& config, double duration = 20.0) {
  Scenario sc = load_scenario_file(std::string(MRM_SOURCE_DIR) + "/scenarios/" + file);
  sc.simulation.duration = duration;
  sc.output.every = 1;
  for (const JointModule& m : sc.model.modules) {
    EXPECT_EQ(m.rotor_inertia, config.gains.rotor_inertia);
    EXPECT_EQ(m.gear_ratio, config.gains.gear_ratio);
  }
  std::vector<std::unique_ptr<JointController>> joints;
  for (int i = 0; i < sc.model.dof(); ++i)
    joints.push_back(std::make_unique<NnItsmcJointController>(config.gains, config.options));
  Simulator sim(sc, std::make_unique<DecentralizedController>(std::move(joints)));
  Recorder rec(config.gains, sc.model.dof());
  const RunSummary summary = sim.run(&rec);
  EXPECT_FALSE(summary.diverged) << summary.diverged_reason();
  std::vector<JointMeasure> out = rec.joints();
  for (std::size_t j = 0; j < out.size(); ++j) {
    out[j].rmse = summary.joints[j].rmse;
    out[j].saturated_fraction = summary.joints[j].saturated_fraction;
  }
  return out;
}

const Config kPaper{NnItsmcGains::paper(), {}};
const Config kDefault{NnItsmcGains{}, {}};

Config without_f_network(Config c) {
  c.options.f_network = false;
  return c;
}

// max over x of sum_j Phi_j(x) for a network's layout (x along its diagonal, sampled finely):
// with |W_j| <= bound, |W^T Phi| <= bound times this.
template <int Inputs>
double max_activation_sum(double lo, double hi, double width) {
  const auto basis = RbfBasis<Inputs>::diagonal(lo, hi, width);
  double best = 0.0;
  for (int k = 0; k <= 4000; ++k) {
    const double x = lo - width + (hi - lo + 2 * width) * k / 4000.0;
    best = std::max(best, basis.activations(Eigen::Matrix<double, Inputs, 1>::Constant(x)).sum());
  }
  return best;
}

}  // namespace

// (a) With alpha1 = 3 the surface's own dynamics on s = 0, chi_dot + nu sig^a2(chi_dot) =
// -mu sig^a1(chi), have a local decay rate |chi_dot / chi| ~ mu chi^2 near chi = 0: 1e-5 1/s at
// the 1e-3 rad/s the runs see, so the surface keeps whatever error a transient left. alpha1 < 1
// makes it terminal (rate ~ mu |chi|^(a1-1), growing as chi -> 0).
TEST(NnItsmcParams, A_Alpha1OfThePaperMakesTheSurfaceInertNearZero) {
  auto rate = [](const NnItsmcGains& g, double chi) {
    return std::abs(itsmc::solve_chi_dot_command(-g.mu * sig(chi, g.alpha1), g.nu, g.alpha2) / chi);
  };
  EXPECT_LT(rate(NnItsmcGains::paper(), 1e-3), 1e-4);                   // 1/s: a time constant of 1e4 s
  EXPECT_GT(rate(NnItsmcGains{}, 1e-3), 10.0 * NnItsmcGains{}.lambda);  // faster than chi = de + lambda e
  // Closed loop (paper_no_fault, 5 s): after the start-up transient the paper's surface leaves
  // joints 2 and 3 at ~1e-3 rad; the default reaches ~1e-5 rad.
  const auto paper = measure("paper_no_fault.yaml", kPaper, 5.0);
  const auto dflt = measure("paper_no_fault.yaml", kDefault, 5.0);
  for (int j : {1, 2}) EXPECT_GT(paper[j].rmse_after_1s, 5e-4) << "joint " << j + 1;
  for (int j = 0; j < 3; ++j) EXPECT_LT(dflt[j].rmse_after_1s, 1e-4) << "joint " << j + 1;
}

// (b) xi_f = 0.003 gives the F network a learning rate xi_f |Phi|^2 in s_dot that is B^2 = 8.2e4
// times lower than the Gamma network's xi_gamma B^2 |Phi|^2 (same 0.003): its share of u stays
// below 1e-5 N m and the run is the same without it. At xi_f = xi_gamma B^2 it is measurable.
TEST(NnItsmcParams, B_FNetworkHasNoEffectAtThePapersRate) {
  const auto paper = measure("paper_no_fault.yaml", kPaper, 5.0);
  const auto paper_off = measure("paper_no_fault.yaml", without_f_network(kPaper), 5.0);
  const auto dflt = measure("paper_no_fault.yaml", kDefault, 5.0);
  const auto dflt_off = measure("paper_no_fault.yaml", without_f_network(kDefault), 5.0);
  for (int j = 0; j < 3; ++j) {
    SCOPED_TRACE("joint " + std::to_string(j + 1));
    EXPECT_LT(paper[j].max_f_torque, 1e-5);  // N m, against a 0.5 N m rated torque
    EXPECT_NEAR(paper[j].rmse, paper_off[j].rmse, 1e-3 * paper_off[j].rmse);
    EXPECT_GT(dflt[j].max_f_torque, 2.5e-3);  // >= 0.5 % of the rated torque
  }
  // With it, joints 2 and 3 (the larger friction and coupling) track measurably better.
  for (int j : {1, 2}) EXPECT_LT(dflt[j].rmse, 0.95 * dflt_off[j].rmse) << "joint " << j + 1;
}

// (c) The p network's input |s| is never negative and, on these runs, never above 0.7 rad/s:
// with the paper's centres [-2, 2] and width 3 two centres are unreachable and every activation
// is constant to 1e-3 over the visited |s|, so the "network" is one adaptive number (rank 1).
TEST(NnItsmcParams, C_PNetworkCentresCoverTheReachableInput) {
  auto negative_centres = [](const NnItsmcGains& g) {
    const auto b = RbfBasis<1>::diagonal(g.p_centre_min, g.p_centre_max, g.p_width);
    int n = 0;
    for (int j = 0; j < kRbfNodes; ++j) n += b.centres()(0, j) < 0.0;
    return n;
  };
  EXPECT_EQ(negative_centres(NnItsmcGains::paper()), 2);
  EXPECT_EQ(negative_centres(NnItsmcGains{}), 0);
  const auto paper = measure("paper_no_fault.yaml", kPaper, 5.0);
  const auto dflt = measure("paper_no_fault.yaml", kDefault, 5.0);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(paper[j].p_rank, 1) << "joint " << j + 1;
  // Joint 1's |s| stays below 0.02 rad/s (one node's worth); joints 2 and 3 use several nodes.
  for (int j : {1, 2}) EXPECT_GE(dflt[j].p_rank, 3) << "joint " << j + 1;
}

// (d) Eq. 29-32 have no leakage and no bound: without a fault p_hat drifts up (it only grows), the
// switching amplitude exceeds the actuator's authority and the command chatters between the
// limits; with the physical fault (joint 2 cannot deliver what the disturbance needs) eps_hat,
// Gamma_hat and the command wind up without bound.
TEST(NnItsmcParams, D_AdaptiveLawsWindUpWithoutLeakageOrProjection) {
  const auto paper = measure("paper_no_fault.yaml", kPaper);
  const auto dflt = measure("paper_no_fault.yaml", kDefault);
  for (int j = 0; j < 3; ++j) {
    SCOPED_TRACE("joint " + std::to_string(j + 1));
    EXPECT_GT(paper[j].p_hat_at_end, 2.0 * paper[j].p_hat_at_5s);
    EXPECT_LT(dflt[j].saturated_fraction, 0.01);
  }
  for (int j : {1, 2}) EXPECT_GT(paper[j].saturated_fraction, 0.2) << "joint " << j + 1;

  const NnItsmcGains g;
  const double p_bound = g.w_p_max * max_activation_sum<1>(g.p_centre_min, g.p_centre_max, g.p_width);
  const double gamma_bound = g.w_gamma_max * max_activation_sum<2>(g.rbf_centre_min, g.rbf_centre_max, g.rbf_width);
  const double f_bound = g.w_f_max * max_activation_sum<2>(g.rbf_centre_min, g.rbf_centre_max, g.rbf_width);
  const double authority = 0.5 / (g.rotor_inertia * g.gear_ratio);  // rad/s^2 at the rated 0.5 N m
  EXPECT_LE(p_bound + g.eps_max, authority);
  EXPECT_LE(f_bound, authority);
  EXPECT_LE(gamma_bound, 0.5);

  const auto paper_f = measure("paper_fault_physical.yaml", kPaper);
  const auto dflt_f = measure("paper_fault_physical.yaml", kDefault);
  EXPECT_GT(paper_f[1].max_eps_hat, 1e6);    // rad/s^2 (measured 1.6e9)
  EXPECT_GT(paper_f[1].max_gamma_hat, 1e5);  // N m (measured 2.7e7)
  EXPECT_GT(paper_f[1].max_abs_u, 1e6);      // N m (measured 1.1e8)
  for (int j = 0; j < 3; ++j) {
    SCOPED_TRACE("fault_physical, joint " + std::to_string(j + 1));
    EXPECT_LE(dflt_f[j].max_eps_hat, g.eps_max);
    EXPECT_LE(dflt_f[j].max_p_hat, p_bound);
    EXPECT_LE(dflt_f[j].max_gamma_hat, gamma_bound);
    EXPECT_LE(dflt_f[j].max_f_torque, f_bound / (1.0 / (g.rotor_inertia * g.gear_ratio)));
    // The command is not bounded by these projections (the observer, fed the command, still
    // follows the deficit the actuator cannot deliver: docs/controllers.md, decision (d)):
    // measured 140 N m on joint 2 against 1.1e8 with the paper's laws.
    EXPECT_LT(dflt_f[j].max_abs_u, 1e3);
  }
}

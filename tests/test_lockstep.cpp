// Episodes in lockstep (docs/performance.md, "Episodes in lockstep"): the batched articulated-body
// algorithm, the batched plant and the lockstep runs give each lane the bytes of the scalar path,
// whatever the lane, the batch size and the instruction set; and a deliberate lane mix-up is seen.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <tuple>

#include "mrm/campaign/campaign.hpp"
#include "mrm/io/campaign_file.hpp"
#include "mrm/io/robot_file.hpp"
#include "mrm/multibody/batched_dynamics.hpp"
#include "mrm/plant/batched_plant.hpp"
#include "mrm/simulation/lockstep.hpp"
#include "mrm/simulation/run.hpp"
#include "temp_dir.hpp"
#include "test_support.hpp"

using namespace mrm;
using test_support::TempDir;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The instruction sets this processor has (the dispatch's choice last).
std::vector<std::string> isas() {
  std::vector<std::string> out;
  for (const char* isa : {"sse2", "avx2", "avx512"})
    if (force_lane_isa_for_tests(isa)) out.push_back(isa);
  force_lane_isa_for_tests("best");
  out.push_back("best");
  return out;
}

struct IsaGuard {
  ~IsaGuard() { force_lane_isa_for_tests("best"); }
};

// Lane l's model: the chain with its link masses scaled (the same structure, other values).
Model lane_model(const Model& base, int l) {
  Model m = base;
  for (auto& mod : m.modules) mod.mass *= 1.0 + 0.07 * l;
  return m;
}

// BatchedAba's inputs: a pointer to each lane's model, armature and kappa.
struct LaneInputs {
  std::vector<const Model*> models;
  std::vector<const Eigen::VectorXd*> arm, kappa;
};
LaneInputs lane_inputs(const std::vector<Model>& models, const std::vector<Eigen::VectorXd>& arm,
                       const std::vector<Eigen::VectorXd>& kappa) {
  LaneInputs in;
  for (std::size_t l = 0; l < models.size(); ++l) {
    in.models.push_back(&models[l]);
    in.arm.push_back(&arm[l]);
    in.kappa.push_back(&kappa[l]);
  }
  return in;
}

}  // namespace

TEST(BatchedAba, EveryLaneIsBitwiseTheScalarAlgorithm) {
  IsaGuard guard;
  const std::vector<Model> chains = {test_support::viscous_fixture(), test_support::mrm3(),
                                     test_support::skewed_chain(7, false), test_support::skewed_chain(7, true),
                                     load_robot_file(std::string(MRM_SOURCE_DIR) + "/models/ur5.yaml")};
  for (const std::string& isa : isas()) {
    ASSERT_TRUE(force_lane_isa_for_tests(isa.c_str()));
    const int w = lane_width();
    for (const Model& base : chains) {
      const int n = base.dof();
      for (int K : {1, 2, 3, w, w + 1}) {
        std::vector<Model> models;
        for (int l = 0; l < K; ++l) models.push_back(lane_model(base, l));
        std::vector<Eigen::VectorXd> arm, kappa;
        for (int l = 0; l < K; ++l) {
          arm.push_back(test_support::random_vector(n, 0.5, 7u + static_cast<unsigned>(l)).cwiseAbs());
          kappa.push_back(test_support::random_vector(n, 0.01, 9u + static_cast<unsigned>(l)));
        }
        const LaneInputs in = lane_inputs(models, arm, kappa);
        BatchedAba batch(in.models, in.arm, in.kappa);
        std::vector<DynamicsData> data;
        for (int l = 0; l < K; ++l) data.emplace_back(models[static_cast<std::size_t>(l)]);
        std::vector<unsigned char> active(static_cast<std::size_t>(K), 1);
        for (int step = 0; step < 3; ++step) {
          std::vector<Eigen::VectorXd> q, dq, Q;
          for (int l = 0; l < K; ++l) {
            const auto seed = static_cast<unsigned>(100 * step + l);
            q.push_back(test_support::random_vector(n, 3.0, seed));
            dq.push_back(test_support::random_vector(n, 2.0, seed + 1000));
            Q.push_back(test_support::random_vector(n, 5.0, seed + 2000));
          }
          if (K > 1 && step == 2) q[1][0] = std::nan("");  // a lane whose pivot is not finite
          for (int l = 0; l < K; ++l)
            batch.set_state(l, q[static_cast<std::size_t>(l)].data(), dq[static_cast<std::size_t>(l)].data());
          batch.factor(active.data());
          for (int l = 0; l < K; ++l)
            for (int i = 0; i < n; ++i) batch.set_joint_force(l, i, Q[static_cast<std::size_t>(l)][i]);
          batch.solve();
          for (int l = 0; l < K; ++l) {
            const auto ul = static_cast<std::size_t>(l);
            const Model& m = models[ul];
            Eigen::VectorXd ddq(n), tau(n);
            const bool ok = m.rotor_coupling ? aba_factor_coupled(m, data[ul], q[ul], dq[ul], arm[ul], kappa[ul])
                                             : aba_factor(m, data[ul], q[ul], dq[ul], arm[ul]);
            ASSERT_EQ(batch.ok(l), ok) << isa << " " << m.name << " K " << K << " lane " << l;
            if (!ok) continue;
            if (m.rotor_coupling)
              aba_solve_coupled(m, data[ul], Q[ul], arm[ul], kappa[ul], ddq, tau);
            else
              aba_solve(m, data[ul], Q[ul], arm[ul], ddq, tau);
            for (int i = 0; i < n; ++i) {
              ASSERT_TRUE(same_bits(batch.ddq(l, i), ddq[i]))
                  << isa << " " << m.name << " K " << K << " lane " << l << " joint " << i << ": " << batch.ddq(l, i)
                  << " vs " << ddq[i];
              ASSERT_TRUE(same_bits(batch.tau_link(l, i), tau[i])) << isa << " lane " << l << " joint " << i;
            }
          }
        }
      }
    }
  }
}

TEST(BatchedAba, TheDispatchPicksTheWidestInstructionSet) {
  const char* isa = lane_isa();
  const int w = lane_width();
  EXPECT_TRUE((std::strcmp(isa, "avx512") == 0 && w == 8) || (std::strcmp(isa, "avx2") == 0 && w == 4) ||
              (std::strcmp(isa, "sse2") == 0 && w == 2))
      << isa << " " << w;
  if (__builtin_cpu_supports("avx512f")) {
    EXPECT_STREQ(isa, "avx512");
  } else if (__builtin_cpu_supports("avx2")) {
    EXPECT_STREQ(isa, "avx2");
  }
  EXPECT_FALSE(force_lane_isa_for_tests("avx1024"));
}

namespace {

// A plant with every batched-path stage busy: disturbance expressions, loss of effectiveness,
// bias (ramped), failure, an additive fault reading the state, and torque limits; per lane other
// onsets and sizes.
PlantModel faulty_plant(const Model& model, int l) {
  DisturbanceSpec dist{
      true, DisturbanceSide::motor, {"0.3*sin(t)", "0.3*sin(t)-0.2*cos(t)^2", "0.3*sin(t)^2-0.2*cos(t)"}, {}};
  std::vector<FaultSpec> faults;
  faults.push_back({1, 0.01 + 0.002 * l, LossOfEffectiveness{.fraction = 0.3 + 0.05 * l, .ramp = 0.0}, {}});
  faults.push_back({2, 0.02, BiasFault{.torque = 0.05 * (l + 1), .ramp = 0.01}, {}});
  faults.push_back({0, 0.15 + 0.01 * l, ActuatorFailure{}, {}});
  faults.push_back({2, 0.05, AdditiveFault{.domain = FaultDomain::acceleration, .expr = "1.5*sin(theta)"}, {}});
  return PlantModel{lane_model(model, l), dist, faults};
}

// The outputs plant_forward and plant_step leave in a PlantData, bitwise the same in both.
void expect_same_outputs(const PlantData& b, const PlantData& a, const std::string& where) {
  for (const auto& [name, x, y] :
       {std::tuple{"friction", &b.friction, &a.friction}, std::tuple{"joint_force", &b.joint_force, &a.joint_force},
        std::tuple{"ddq", &b.ddq, &a.ddq}, std::tuple{"tau_s", &b.tau_s, &a.tau_s}})
    for (Eigen::Index i = 0; i < x->size(); ++i)
      ASSERT_TRUE(same_bits((*x)[i], (*y)[i]))
          << where << ": " << name << "[" << i << "] " << (*x)[i] << " vs " << (*y)[i];
}

}  // namespace

TEST(BatchedPlant, EveryLaneStepsBitwiseAsPlantStep) {
  IsaGuard guard;
  for (const std::string& isa : isas()) {
    ASSERT_TRUE(force_lane_isa_for_tests(isa.c_str()));
    for (bool coupling : {false, true})
      for (Integrator integrator : {Integrator::rk4, Integrator::semi_implicit_euler})
        for (int K : {1, 3, lane_width()}) {
          Model model = test_support::mrm3();
          model.rotor_coupling = coupling;
          std::vector<std::unique_ptr<PlantModel>> pms;
          std::vector<std::unique_ptr<PlantData>> batched, alone;
          std::vector<PlantState> xb, xa;
          std::vector<Eigen::VectorXd> u;
          for (int l = 0; l < K; ++l) {
            pms.push_back(std::make_unique<PlantModel>(faulty_plant(model, l)));
            batched.push_back(std::make_unique<PlantData>(*pms.back()));
            alone.push_back(std::make_unique<PlantData>(*pms.back()));
            xb.push_back({Eigen::Vector3d(0.1 * l, -0.2, 0.3), Eigen::Vector3d(0.0, 0.1 * l, 0.0)});
            u.push_back(Eigen::Vector3d(0.01 * (l + 1), 0.05, -0.02));
          }
          xa = xb;
          std::vector<const PlantModel*> mp;
          std::vector<PlantData*> dp;
          std::vector<PlantState*> xp;
          std::vector<const Eigen::VectorXd*> up;
          for (int l = 0; l < K; ++l) {
            mp.push_back(pms[static_cast<std::size_t>(l)].get());
            dp.push_back(batched[static_cast<std::size_t>(l)].get());
            xp.push_back(&xb[static_cast<std::size_t>(l)]);
            up.push_back(&u[static_cast<std::size_t>(l)]);
          }
          BatchedPlant plant(mp, dp);
          std::vector<unsigned char> active(static_cast<std::size_t>(K), 1);
          std::vector<PlantStatus> st(static_cast<std::size_t>(K));
          const double h = 1e-3;
          for (int k = 0; k < 300; ++k) {
            const double t = k * h;
            for (int l = 0; l < K; ++l) u[static_cast<std::size_t>(l)][1] = 0.05 * std::sin(0.1 * k + l);
            // As the simulator does: the sensor sample, the control instant's actuation, the step.
            plant.forward(t, xp.data(), up.data(), active.data(), st.data());
            for (int l = 0; l < K; ++l) {
              const auto ul = static_cast<std::size_t>(l);
              const PlantStatus s = plant_forward(*pms[ul], *alone[ul], t, xa[ul].q, xa[ul].dq, u[ul]);
              ASSERT_EQ(st[ul], s);
              expect_same_outputs(*batched[ul], *alone[ul],
                                  isa + " forward K " + std::to_string(K) + " lane " + std::to_string(l));
              plant_actuate(*pms[ul], *batched[ul], t, xb[ul].q, xb[ul].dq, u[ul], true);
              plant_actuate(*pms[ul], *alone[ul], t, xa[ul].q, xa[ul].dq, u[ul], true);
            }
            plant.step(xp.data(), t, h, up.data(), integrator, active.data(), st.data());
            for (int l = 0; l < K; ++l) {
              const auto ul = static_cast<std::size_t>(l);
              const PlantStatus s = plant_step(*pms[ul], *alone[ul], xa[ul], t, h, u[ul], integrator);
              ASSERT_EQ(st[ul], s) << isa << " lane " << l << " step " << k;
              expect_same_outputs(*batched[ul], *alone[ul],
                                  isa + " step K " + std::to_string(K) + " lane " + std::to_string(l));
              for (int i = 0; i < 3; ++i) {
                ASSERT_TRUE(same_bits(xb[ul].q[i], xa[ul].q[i])) << isa << " coupling " << coupling << " K " << K
                                                                 << " lane " << l << " step " << k << " joint " << i;
                ASSERT_TRUE(same_bits(xb[ul].dq[i], xa[ul].dq[i])) << isa << " lane " << l << " step " << k;
              }
            }
          }
        }
  }
}

TEST(BatchedPlant, LanesThatFailLeaveWhatPlantStepLeaves) {
  // Lanes that fail, at the first RK4 stage or a later one, singular or not finite, beside lanes
  // that do not: each lane's status, state and PlantData outputs are plant_forward's and
  // plant_step's (where the scalar path stops, what it leaves), and a failed lane, masked from
  // then on, does not disturb the others.
  IsaGuard guard;
  const double inf = std::numeric_limits<double>::infinity();
  const int K = 6;
  for (const std::string& isa : isas()) {
    ASSERT_TRUE(force_lane_isa_for_tests(isa.c_str()));
    for (bool coupling : {false, true})
      for (Integrator integrator : {Integrator::rk4, Integrator::semi_implicit_euler}) {
        Model model = test_support::mrm3();
        model.rotor_coupling = coupling;
        std::vector<std::unique_ptr<PlantModel>> pms;
        std::vector<std::unique_ptr<PlantData>> batched, alone;
        std::vector<PlantState> xb;
        std::vector<Eigen::VectorXd> u(K, Eigen::Vector3d(0.01, 0.05, -0.02));
        for (int l = 0; l < K; ++l) {
          PlantModel pm = faulty_plant(model, l);
          // Lane 2: a disturbance that turns infinite between a period's first and second stage.
          if (l == 2) pm.disturbance.torque[1] = "t > 0.0035 ? 1e308 * 10 : 0";
          pms.push_back(std::make_unique<PlantModel>(pm));
          batched.push_back(std::make_unique<PlantData>(*pms.back()));
          alone.push_back(std::make_unique<PlantData>(*pms.back()));
          xb.push_back({Eigen::Vector3d(0.1 * l, -0.2, 0.3), Eigen::Vector3d(0.0, 0.1 * l, 0.0)});
        }
        xb[1].q[1] = std::nan("");  // singular at once
        xb[3].dq[0] = 1e154;        // velocity products beyond the doubles
        xb[4].q[2] = 1e300;         // an angle far outside any range (libm directly), finite dynamics
        xb[5].dq[2] = -inf;
        std::vector<PlantState> xa = xb;
        std::vector<const PlantModel*> mp;
        std::vector<PlantData*> dp;
        std::vector<PlantState*> xp;
        std::vector<const Eigen::VectorXd*> up;
        for (int l = 0; l < K; ++l) {
          const auto ul = static_cast<std::size_t>(l);
          mp.push_back(pms[ul].get());
          dp.push_back(batched[ul].get());
          xp.push_back(&xb[ul]);
          up.push_back(&u[ul]);
        }
        BatchedPlant plant(mp, dp);
        std::vector<unsigned char> active(K, 1);
        std::vector<PlantStatus> st(K);
        int singular = 0, non_finite = 0, lane2_failed_at = -1;
        const double h = 1e-3;
        for (int k = 0; k < 8; ++k) {
          const double t = k * h;
          const std::string at = isa + " coupling " + std::to_string(coupling) + " step " + std::to_string(k);
          plant.forward(t, xp.data(), up.data(), active.data(), st.data());
          for (int l = 0; l < K; ++l) {
            const auto ul = static_cast<std::size_t>(l);
            if (!active[ul]) continue;
            const PlantStatus s = plant_forward(*pms[ul], *alone[ul], t, xa[ul].q, xa[ul].dq, u[ul]);
            ASSERT_EQ(st[ul], s) << at << " forward lane " << l;
            expect_same_outputs(*batched[ul], *alone[ul], at + " forward lane " + std::to_string(l));
            plant_actuate(*pms[ul], *batched[ul], t, xb[ul].q, xb[ul].dq, u[ul], true);
            plant_actuate(*pms[ul], *alone[ul], t, xa[ul].q, xa[ul].dq, u[ul], true);
          }
          plant.step(xp.data(), t, h, up.data(), integrator, active.data(), st.data());
          for (int l = 0; l < K; ++l) {
            const auto ul = static_cast<std::size_t>(l);
            if (!active[ul]) continue;
            const PlantStatus s = plant_step(*pms[ul], *alone[ul], xa[ul], t, h, u[ul], integrator);
            ASSERT_EQ(st[ul], s) << at << " lane " << l;
            expect_same_outputs(*batched[ul], *alone[ul], at + " lane " + std::to_string(l));
            for (int i = 0; i < 3; ++i) {
              ASSERT_TRUE(same_bits(xb[ul].q[i], xa[ul].q[i])) << at << " lane " << l << " joint " << i;
              ASSERT_TRUE(same_bits(xb[ul].dq[i], xa[ul].dq[i])) << at << " lane " << l << " joint " << i;
            }
            if (s != PlantStatus::ok) {
              active[ul] = 0;  // masked from then on, as the simulator does
              singular += s == PlantStatus::singular;
              non_finite += s == PlantStatus::non_finite;
              if (l == 2) lane2_failed_at = k;
            }
          }
        }
        EXPECT_GT(singular, 0) << isa;
        EXPECT_GT(non_finite, 0) << isa;
        if (integrator == Integrator::rk4) {
          EXPECT_EQ(lane2_failed_at, 3) << "at its second stage";
        }
        EXPECT_TRUE(active[0] && active[4]) << "lanes 0 and 4 step on";
      }
  }
}

TEST(BatchedPlant, ASingularLaterStageLeavesWhatPlantStepLeaves) {
  // A lane whose RK4 stage state stops being finite after the first stage: no gravity, a tiny
  // velocity, and a huge step (h = 1e300), so that the second stage's velocity is large but its
  // accelerations finite, and the third stage's angle overflows (sin of inf: a singular pivot).
  // plant_step stops there with that stage's friction and the second stage's joint force and
  // solve outputs in the PlantData; the batched plant must leave the same.
  IsaGuard guard;
  for (const std::string& isa : isas()) {
    ASSERT_TRUE(force_lane_isa_for_tests(isa.c_str()));
    for (bool coupling : {false, true}) {
      Model model = test_support::mrm3();
      model.rotor_coupling = coupling;
      model.gravity.setZero();
      const PlantModel pm{model, {}, {}};
      PlantData b0(pm), b1(pm), a0(pm), a1(pm);
      PlantState x0{Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d::Zero()};
      PlantState x1{Eigen::Vector3d(0.3, 0.2, -0.1), Eigen::Vector3d(1e-200, 0.0, 0.0)};
      PlantState y0 = x0, y1 = x1;
      const Eigen::VectorXd u0 = Eigen::Vector3d(0.01, 0.0, 0.0), u1 = Eigen::Vector3d::Zero();
      BatchedPlant plant({&pm, &pm}, {&b0, &b1});
      PlantState* xp[2] = {&x0, &x1};
      const Eigen::VectorXd* up[2] = {&u0, &u1};
      const unsigned char active[2] = {1, 1};
      PlantStatus st[2];
      const double h = 1e300;
      plant.forward(0.0, xp, up, active, st);
      ASSERT_EQ(plant_forward(pm, a0, 0.0, y0.q, y0.dq, u0), st[0]);
      ASSERT_EQ(plant_forward(pm, a1, 0.0, y1.q, y1.dq, u1), st[1]);
      const double first_friction = a1.friction[0];  // the first stage's (the same state)
      plant.step(xp, 0.0, h, up, Integrator::rk4, active, st);
      EXPECT_EQ(plant_step(pm, a0, y0, 0.0, h, u0, Integrator::rk4), st[0]);
      const PlantStatus s1 = plant_step(pm, a1, y1, 0.0, h, u1, Integrator::rk4);
      ASSERT_EQ(s1, PlantStatus::singular) << "the case this test is for";
      EXPECT_EQ(st[1], s1);
      EXPECT_NE(a1.friction[0], first_friction) << "it stopped at a later stage";
      expect_same_outputs(b0, a0, isa + " lane 0");
      expect_same_outputs(b1, a1, isa + " lane 1");
      for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(same_bits(x0.q[i], y0.q[i]) && same_bits(x0.dq[i], y0.dq[i])) << isa << " lane 0 joint " << i;
        EXPECT_TRUE(same_bits(x1.q[i], y1.q[i]) && same_bits(x1.dq[i], y1.dq[i])) << isa << " lane 1 joint " << i;
      }
    }
  }
}

namespace {

// The acceptance base scenario shortened to 0.15 s, and a campaign on it with faults drawn per
// episode, a payload, sensor noise, and max_speed drawn so that some episodes diverge.
CampaignSpec faulty_campaign(const TempDir& dir, int episodes) {
  dir.write_short_campaign_base("0.15");
  return load_campaign_file(dir.write("c.yaml",
                                      "base: base.yaml\n"
                                      "controllers: [nn_itsmc, pid_smc]\n"
                                      "episodes: " +
                                          std::to_string(episodes) +
                                          "\n"
                                          "seed: 7\n"
                                          "vary:\n"
                                          "  faults[0].joint: { choice: [1, 2, 3] }\n"
                                          "  faults[0].at: { uniform: [0.02, 0.1] }\n"
                                          "  faults[0].fraction: { uniform: [0.0, 0.9] }\n"
                                          "  parameters.A: { uniform: [0.1, 0.4] }\n"
                                          "  robot.modules[2].link.mass: { uniform: [0.6, 1.2] }\n"
                                          "  sensors.noise.q: { log_uniform: [1.0e-6, 1.0e-4] }\n"
                                          "  simulation.max_speed: { choice: [1000, 1000, 0.5] }\n"));
}

std::string csv_of(const CampaignSpec& spec, std::vector<EpisodeRow> rows) {
  return episodes_csv(spec, assemble_result(spec, 3, std::move(rows)));
}

// Episodes 0 .. n - 1.
std::vector<long> first_episodes(long n) {
  std::vector<long> all;
  for (long e = 0; e < n; ++e) all.push_back(e);
  return all;
}

// The rows of `episodes`, each run alone, in that order.
std::vector<EpisodeRow> rows_alone(const CampaignSpec& spec, const std::vector<long>& episodes) {
  std::vector<EpisodeRow> rows;
  for (long e : episodes)
    for (auto& r : run_episode(spec, e)) rows.push_back(std::move(r));
  return rows;
}

// The rows of `episodes` run in lockstep batches of up to K, in that order.
std::vector<EpisodeRow> rows_batched(const CampaignSpec& spec, const std::vector<long>& episodes, int K) {
  std::vector<EpisodeRow> rows;
  for (auto& ep : run_episode_batch(spec, episodes, K))
    for (auto& r : ep) rows.push_back(std::move(r));
  return rows;
}

}  // namespace

TEST(Lockstep, EveryEpisodesRowIsBitwiseItsOneAtATimeRow) {
  IsaGuard guard;
  TempDir dir("lockstep");
  const CampaignSpec spec = faulty_campaign(dir, 9);
  const std::vector<long> all = first_episodes(spec.episode_count());
  const std::vector<EpisodeRow> alone = rows_alone(spec, all);
  long diverged = 0;
  for (const auto& r : alone) diverged += r.metrics.diverged;
  ASSERT_GT(diverged, 0) << "the campaign must have a diverging episode";
  ASSERT_LT(diverged, static_cast<long>(alone.size()));
  const std::string expected = csv_of(spec, alone);
  for (const std::string& isa : isas()) {
    ASSERT_TRUE(force_lane_isa_for_tests(isa.c_str()));
    for (int K : {1, 2, 3, 4, lane_width(), 9})
      EXPECT_EQ(csv_of(spec, rows_batched(spec, all, K)), expected) << isa << ", lanes " << K;
  }
  // Another order of the episodes puts each in another lane: the same rows.
  const std::vector<long> permuted = {4, 0, 8, 2, 6, 1, 7, 3, 5};
  EXPECT_EQ(csv_of(spec, rows_batched(spec, permuted, 4)), expected);
}

// A part-filled batch runs on the narrowest instruction set the processor has that holds it
// (lane_width_for: 3 or 4 lanes on AVX2's 4, 2 on SSE2's, on an AVX-512 processor), unless a test
// pins one; and a run whose batches take different widths gives the one-at-a-time rows.
TEST(Lockstep, APartFilledBatchRunsOnTheNarrowestInstructionSetThatHoldsIt) {
  IsaGuard guard;
  std::vector<int> widths;  // of the instruction sets this processor has, narrowest first
  for (const std::string& isa : isas()) {
    ASSERT_TRUE(force_lane_isa_for_tests(isa.c_str()));
    if (isa != "best") widths.push_back(lane_width());
  }
  const int widest = lane_width();
  ASSERT_EQ(widest, widths.back());
  const Model base = test_support::mrm3();
  auto batch_width = [&](int K) {
    std::vector<Model> models;
    std::vector<Eigen::VectorXd> arm, kappa;
    for (int l = 0; l < K; ++l) {
      models.push_back(lane_model(base, l));
      arm.push_back(Eigen::VectorXd::Constant(base.dof(), 0.01));
      kappa.push_back(Eigen::VectorXd::Zero(base.dof()));
    }
    const LaneInputs in = lane_inputs(models, arm, kappa);
    return BatchedAba(in.models, in.arm, in.kappa).width();
  };
  for (int K = 1; K <= widest + 1; ++K) {
    int expected = widest;
    for (int w : widths)
      if (w >= K) {
        expected = w;
        break;
      }
    EXPECT_EQ(lane_width_for(K), expected) << "K " << K;
    EXPECT_EQ(batch_width(K), expected) << "K " << K;
  }
  if (widths.size() > 1) {  // a pinned instruction set is used for every batch
    ASSERT_TRUE(force_lane_isa_for_tests(widest == 8 ? "avx512" : "avx2"));
    EXPECT_EQ(lane_width_for(2), widest);
    EXPECT_EQ(batch_width(2), widest);
    ASSERT_TRUE(force_lane_isa_for_tests("best"));
  }
  // 11 episodes at 8 lanes: a batch of 8 (AVX-512 on such a processor) and one of 3 (AVX2); on
  // 2 workers at 8 lanes 11 = 6 + 5 (both AVX-512) and, at 4, 4 4 then 2 1 (AVX2, SSE2, alone).
  TempDir dir("lockstep");
  const CampaignSpec spec = faulty_campaign(dir, 11);
  const std::vector<long> all = first_episodes(spec.episode_count());
  EXPECT_EQ(csv_of(spec, rows_batched(spec, all, 8)), csv_of(spec, rows_alone(spec, all)));
  CampaignOptions one;
  one.workers = 1;
  one.lanes = 1;
  const CampaignResult r1 = run_campaign(spec, one);
  for (int lanes : {4, 8}) {
    CampaignOptions two;
    two.workers = 2;
    two.lanes = lanes;
    EXPECT_EQ(episodes_csv(spec, run_campaign(spec, two)), episodes_csv(spec, r1)) << "lanes " << lanes;
  }
}

TEST(Lockstep, ALaneMixUpIsSeen) {
  // The check above compares whole rows: exchanging two lanes' joint forces inside the batched
  // plant (a test-only hook) must change the rows it compares.
  TempDir dir("lockstep");
  const CampaignSpec spec = faulty_campaign(dir, 9);
  std::vector<std::unique_ptr<Simulator>> sims, alone;
  std::vector<Simulator*> ptrs;
  for (long e = 0; e < 9 && sims.size() < 3; ++e) {  // three episodes that run to the end
    if (make_simulator(episode_scenario(spec, e, 0))->run().diverged) continue;
    sims.push_back(make_simulator(episode_scenario(spec, e, 0)));
    alone.push_back(make_simulator(episode_scenario(spec, e, 0)));
    ptrs.push_back(sims.back().get());
  }
  ASSERT_EQ(sims.size(), 3u);
  Lockstep clean(ptrs);
  const std::vector<RunSummary> good = clean.run();
  Lockstep mixed(ptrs);
  mixed.mix_up_lanes_for_tests(0, 2);
  const std::vector<RunSummary> bad = mixed.run();
  for (std::size_t l = 0; l < 3; ++l) {
    const RunSummary ref = alone[l]->run();
    EXPECT_TRUE(same_bits(good[l].rmse_total, ref.rmse_total)) << l;
    if (l != 1) {
      EXPECT_FALSE(same_bits(bad[l].rmse_total, ref.rmse_total)) << "lane " << l << " was mixed up";
    }
  }
  EXPECT_TRUE(same_bits(bad[1].rmse_total, good[1].rmse_total));  // the lane left alone
}

TEST(Lockstep, WorkersAndResumeGiveTheSameBytesWithLanes) {
  TempDir dir("lockstep");
  const CampaignSpec spec = faulty_campaign(dir, 10);
  CampaignOptions one;
  one.workers = 1;
  const CampaignResult r1 = run_campaign(spec, one);
  for (int workers : {1, 2})
    for (int lanes : {2, 4, 8}) {
      CampaignOptions o;
      o.workers = workers;
      o.lanes = lanes;
      long calls = 0;
      o.on_episode = [&](const std::vector<EpisodeRow>& rows) {
        ++calls;
        EXPECT_EQ(rows.size(), 2u);
      };
      EXPECT_EQ(episodes_csv(spec, run_campaign(spec, o)), episodes_csv(spec, r1)) << workers << " " << lanes;
      EXPECT_EQ(calls, 10);
      // Resumed from a journal's rows: the rest in batches, the same table.
      CampaignOptions resumed = o;
      resumed.finished.assign(r1.rows.begin() + 6, r1.rows.end());
      calls = 0;
      EXPECT_EQ(episodes_csv(spec, run_campaign(spec, resumed)), episodes_csv(spec, r1)) << workers << " " << lanes;
      EXPECT_EQ(calls, 3);
    }
}

TEST(Lockstep, EpisodesOfOtherTimeGridsAreBatchedApartWithTheirOwnBytes) {
  // Substeps and integrators differ between grid points: run_all batches only the episodes that
  // share them (and runs a lone one alone); every row is still the one-at-a-time row.
  TempDir dir("lockstep");
  dir.write_short_campaign_base("0.1");
  const CampaignSpec spec = load_campaign_file(dir.write("c.yaml",
                                                         "base: base.yaml\n"
                                                         "controllers: [pid_smc]\n"
                                                         "episodes: 3\n"
                                                         "seed: 3\n"
                                                         "grid:\n"
                                                         "  simulation.substeps: [1, 3]\n"
                                                         "  simulation.integrator: [rk4, semi_implicit_euler]\n"
                                                         "vary:\n"
                                                         "  faults[0].at: { uniform: [0.02, 0.08] }\n"
                                                         "  faults[0].fraction: { uniform: [0.0, 0.9] }\n"));
  ASSERT_EQ(spec.episode_count(), 12);
  const std::vector<long> all = first_episodes(12);
  const std::string alone = csv_of(spec, rows_alone(spec, all));
  for (int K : {2, 5, 12}) EXPECT_EQ(csv_of(spec, rows_batched(spec, all, K)), alone) << "lanes " << K;
}

// lockstep_batch_size: the batch whose last worker finishes first (its model: a batch of k runs
// costs k + kLockstepBatchCost), ties to the larger. The cases are worked out by hand in the
// model: 40 on 2 at 8 is 7 (28.5 against 31.5 for 8); 9 on 2 is 5 (a candidate's episodes in a
// tuning); 17 on 2 stays 8 (14 against 15 for 7); 3 on 4 is one each; many rounds take the width.
TEST(Lockstep, BatchSizeBalancesTheWorkers) {
  EXPECT_EQ(lockstep_batch_size(40, 2, 8), 7);
  EXPECT_EQ(lockstep_batch_size(40, 1, 8), 8);
  EXPECT_EQ(lockstep_batch_size(9, 2, 8), 5);
  EXPECT_EQ(lockstep_batch_size(17, 2, 8), 8);
  EXPECT_EQ(lockstep_batch_size(3, 4, 8), 1);
  EXPECT_EQ(lockstep_batch_size(1000, 2, 8), 8);
  EXPECT_EQ(lockstep_batch_size(40, 2, 1), 1);
  EXPECT_EQ(lockstep_batch_size(0, 2, 8), 1);
  EXPECT_EQ(lockstep_batch_size(5, 0, 8), 8);  // no workers counts as one: one batch of all 5
}

// Campaigns hand out batches of the full width with the last round split (lockstep_batch_at,
// run_campaign and MPI): in lockstep_batch_size's model (a batch of k costs k +
// kLockstepBatchCost, each to the first worker free) no narrower width ends sooner, for any
// count of runs and workers; at 40 on 2 the widths 7 and 8 tie (3 batches, 20 runs each).
TEST(Lockstep, TheFullWidthIsBestUnderTheSplit) {
  auto end_of = [](long n, long workers, int width) {
    std::vector<double> free_at(static_cast<std::size_t>(workers), 0.0);
    for (long at = 0; at < n;) {
      const int s = lockstep_batch_at(n, at, workers, width);
      *std::min_element(free_at.begin(), free_at.end()) += s + kLockstepBatchCost;
      at += s;
    }
    return *std::max_element(free_at.begin(), free_at.end());
  };
  for (long workers = 1; workers <= 5; ++workers)
    for (long n = 1; n <= 300; ++n)
      for (int lanes : {2, 4, 8})
        for (int b = 1; b < lanes; ++b)
          ASSERT_LE(end_of(n, workers, lanes), end_of(n, workers, b)) << n << " on " << workers << " at " << b;
  EXPECT_DOUBLE_EQ(end_of(40, 2, 8), end_of(40, 2, 7));
  EXPECT_DOUBLE_EQ(end_of(40, 2, 8), 27.5);
  EXPECT_DOUBLE_EQ(end_of(40, 2, 6), 30.0);
}

namespace {

// Every field of a summary, bitwise (the rows of episodes.csv come from these).
void expect_same_summary(const RunSummary& a, const RunSummary& b, const std::string& what) {
  EXPECT_EQ(a.steps, b.steps) << what;
  EXPECT_EQ(a.diverged, b.diverged) << what;
  EXPECT_TRUE(same_bits(a.diverged_at, b.diverged_at)) << what;
  EXPECT_EQ(a.diverged_cause, b.diverged_cause) << what;
  EXPECT_EQ(a.diverged_joint, b.diverged_joint) << what;
  EXPECT_TRUE(same_bits(a.rmse_total, b.rmse_total)) << what;
  ASSERT_EQ(a.joints.size(), b.joints.size()) << what;
  for (std::size_t i = 0; i < a.joints.size(); ++i) {
    const JointStats &x = a.joints[i], &y = b.joints[i];
    for (auto [u, v] : {std::pair{x.rmse, y.rmse},
                        {x.max_abs_error, y.max_abs_error},
                        {x.max_abs_tau, y.max_abs_tau},
                        {x.control_effort, y.control_effort},
                        {x.u_total_variation, y.u_total_variation},
                        {x.saturated_fraction, y.saturated_fraction},
                        {x.rmse_after_fault, y.rmse_after_fault},
                        {x.peak_error_after_fault, y.peak_error_after_fault},
                        {x.recovery_time, y.recovery_time}})
      EXPECT_TRUE(same_bits(u, v)) << what << " joint " << i << ": " << u << " vs " << v;
  }
}

// A campaign whose reference reads a swept parameter W (joint 1's frequency), on a base whose
// disturbance reads A (drawn per episode, not read by the reference): lanes share the reference
// only when they have the same W.
CampaignSpec swept_reference_campaign(const TempDir& dir) {
  dir.write_short_campaign_base("0.1");
  std::string base = test_support::read_file((dir.path() / "base.yaml").string());
  const std::string from = "0.6*sin(1.5*t)", to = "0.6*sin(W*t)";
  const std::size_t at = base.find(from);
  EXPECT_NE(at, std::string::npos);
  base.replace(at, from.size(), to);
  const std::string params = "parameters: { A: 0.3, B: 0.2 }";
  const std::size_t pat = base.find(params);
  EXPECT_NE(pat, std::string::npos);
  base.replace(pat, params.size(), "parameters: { A: 0.3, B: 0.2, W: 1.5 }");
  dir.write("base.yaml", base);
  return load_campaign_file(dir.write("c.yaml",
                                      "base: base.yaml\n"
                                      "controllers: [pid_smc]\n"
                                      "episodes: 3\n"
                                      "seed: 11\n"
                                      "grid:\n"
                                      "  parameters.W: [1.5, 4.0]\n"
                                      "vary:\n"
                                      "  parameters.A: { uniform: [0.1, 0.4] }\n"
                                      "  faults[0].at: { uniform: [0.02, 0.08] }\n"
                                      "  faults[0].fraction: { uniform: [0.0, 0.9] }\n"));
}

}  // namespace

TEST(Lockstep, LanesShareTheReferenceOnlyWhenItsValuesAreTheSame) {
  TempDir dir("lockstep");
  const CampaignSpec spec = swept_reference_campaign(dir);
  ASSERT_EQ(spec.episode_count(), 6);
  std::vector<std::unique_ptr<Simulator>> sims, alone;
  std::vector<Simulator*> ptrs;
  for (long e = 0; e < 6; ++e) {
    sims.push_back(make_simulator(episode_scenario(spec, e, 0)));
    alone.push_back(make_simulator(episode_scenario(spec, e, 0)));
    ptrs.push_back(sims.back().get());
  }
  // Two values of W: two classes, though A differs in every lane.
  EXPECT_EQ(Lockstep(ptrs).reference_classes(), 2);
  std::vector<RunSummary> expected;
  for (auto& s : alone) expected.push_back(s->run());
  const std::vector<RunSummary> got = Lockstep(ptrs).run();
  for (std::size_t l = 0; l < 6; ++l) expect_same_summary(got[l], expected[l], "lane " + std::to_string(l));
  // The campaign's rows at every batch size, in another order too.
  const std::vector<long> six = first_episodes(6);
  const std::string alone_rows = csv_of(spec, rows_alone(spec, six));
  for (int K : {2, 3, 6}) EXPECT_EQ(csv_of(spec, rows_batched(spec, six, K)), alone_rows) << "lanes " << K;
  // A deliberately wrong sharing (every lane takes lane 0's reference) is seen: the lanes of the
  // other W get other summaries, the lanes of lane 0's W the same.
  Lockstep wrong(ptrs);
  wrong.share_references_regardless_for_tests();
  EXPECT_EQ(wrong.reference_classes(), 1);
  const std::vector<RunSummary> bad = wrong.run();
  const auto w_of = [](const Simulator& s) {
    for (const NamedConstant& c : s.scenario().parameters)
      if (c.name == "W") return c.value;
    ADD_FAILURE() << "no W";
    return 0.0;
  };
  int other_w = 0;
  for (std::size_t l = 0; l < 6; ++l) {
    const bool same_w = w_of(*sims[l]) == w_of(*sims[0]);
    other_w += !same_w;
    EXPECT_EQ(same_bits(bad[l].rmse_total, expected[l].rmse_total), same_w) << "lane " << l;
  }
  EXPECT_EQ(other_w, 3);
}

TEST(Lockstep, TheSharedReferenceSurvivesItsEvaluatingLaneBeingMasked) {
  // One class (the reference reads no parameter the campaign draws); lane 0, which evaluates
  // the reference first, diverges at once (max_speed below the reference's initial speed), and
  // lane 1, which evaluates next, ends at half the duration: lane 2 evaluates from there on
  // (its grid cache stale), and every summary is its run()'s.
  TempDir dir("lockstep");
  const CampaignSpec spec = faulty_campaign(dir, 9);
  std::vector<std::unique_ptr<Simulator>> sims, alone;
  std::vector<Simulator*> ptrs;
  for (long e = 0; e < 4; ++e) {
    Scenario sc = episode_scenario(spec, e, 0);
    sc.simulation.max_speed = e == 0 ? 0.5 : 1000.0;
    if (e == 1) sc.simulation.duration = 0.07;
    sims.push_back(make_simulator(sc));
    alone.push_back(make_simulator(sc));
    ptrs.push_back(sims.back().get());
  }
  Lockstep batch(ptrs);
  EXPECT_EQ(batch.reference_classes(), 1);
  const std::vector<RunSummary> got = batch.run();
  std::vector<RunSummary> expected;
  for (auto& s : alone) expected.push_back(s->run());
  ASSERT_TRUE(expected[0].diverged);
  ASSERT_LT(expected[0].steps, 5);
  ASSERT_FALSE(expected[1].diverged);
  ASSERT_EQ(expected[1].steps, 700);
  ASSERT_FALSE(expected[2].diverged);
  ASSERT_EQ(expected[2].steps, 1500);
  for (std::size_t l = 0; l < 4; ++l) expect_same_summary(got[l], expected[l], "lane " + std::to_string(l));
  // The lanes' simulators run again alone afterwards (their reference caches filled by others or
  // stale): still their own run()'s.
  for (std::size_t l = 0; l < 4; ++l)
    expect_same_summary(sims[l]->run(), expected[l], "again, lane " + std::to_string(l));
}

// lockstep_batch_at: full batches of the width, the last round split evenly (larger first) so
// that the workers end together; the batches tile 0..n.
TEST(Lockstep, TheLastRoundIsSplitSoThatTheWorkersEndTogether) {
  auto plan = [](long n, long workers, int width) {
    std::vector<int> sizes;
    for (long at = 0; at < n;) {
      const int s = lockstep_batch_at(n, at, workers, width);
      if (s <= 0) break;
      sizes.push_back(s);
      at += s;
    }
    return sizes;
  };
  EXPECT_EQ(plan(40, 2, 7), (std::vector<int>{7, 7, 7, 7, 6, 6}));
  EXPECT_EQ(plan(40, 2, 8), (std::vector<int>{8, 8, 8, 8, 4, 4}));
  EXPECT_EQ(plan(40, 1, 8), (std::vector<int>{8, 8, 8, 8, 8}));
  EXPECT_EQ(plan(9, 2, 5), (std::vector<int>{5, 4}));
  EXPECT_EQ(plan(17, 2, 8), (std::vector<int>{8, 8, 1}));
  EXPECT_EQ(plan(3, 4, 1), (std::vector<int>{1, 1, 1}));
  EXPECT_EQ(plan(23, 3, 4), (std::vector<int>{4, 4, 4, 4, 4, 3}));  // the last round: 11 = 4 4 3
  EXPECT_EQ(plan(5, 0, 8), (std::vector<int>{5}));
  EXPECT_EQ(lockstep_batch_at(40, 40, 2, 7), 0);
  EXPECT_EQ(lockstep_batch_at(40, 41, 2, 7), 0);
  EXPECT_EQ(lockstep_batch_at(0, 0, 2, 7), 0);
  // Each worker's share in the model (batches to the first worker free, all of equal speed):
  // 40 on 2 at 7 gives both 20 runs in 3 batches, the model's 27.5 for each.
  std::vector<double> free_at(2, 0.0);
  for (int s : plan(40, 2, 7)) *std::min_element(free_at.begin(), free_at.end()) += s + kLockstepBatchCost;
  EXPECT_DOUBLE_EQ(free_at[0], 27.5);
  EXPECT_DOUBLE_EQ(free_at[1], 27.5);
}

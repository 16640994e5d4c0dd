// Sensor noise and encoder quantization: off by default, seeded, and of the stated size.
#include <gtest/gtest.h>

#include <cmath>

#include "mrm/simulation/sensors.hpp"

using namespace mrm;

TEST(Sensors, DefaultIsExact) {
  Sensors s(SensorSpec{}, 2);
  Eigen::VectorXd q(2), dq(2), ts(2), qm(2), dqm(2), tsm(2);
  q << 0.1, -0.2;
  dq << 1.0, 2.0;
  ts << 3.0, -4.0;
  s.measure(q, dq, ts, qm, dqm, tsm);
  EXPECT_EQ(qm, q);
  EXPECT_EQ(dqm, dq);
  EXPECT_EQ(tsm, ts);
}

TEST(Sensors, NoiseIsSeededAndHasTheStatedDeviation) {
  SensorSpec spec;
  spec.q_noise_std = 1e-3;
  spec.dq_noise_std = 1e-2;
  spec.tau_s_noise_std = 0.1;
  spec.seed = 11;
  Sensors a(spec, 1), b(spec, 1);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(1), qa(1), dqa(1), ta(1), qb(1), dqb(1), tb(1);
  double sq = 0, sdq = 0, st = 0;
  const int N = 20000;
  for (int k = 0; k < N; ++k) {
    a.measure(z, z, z, qa, dqa, ta);
    b.measure(z, z, z, qb, dqb, tb);
    ASSERT_EQ(qa[0], qb[0]);  // same seed, same sequence
    sq += qa[0] * qa[0];
    sdq += dqa[0] * dqa[0];
    st += ta[0] * ta[0];
  }
  EXPECT_NEAR(std::sqrt(sq / N), 1e-3, 3e-5);
  EXPECT_NEAR(std::sqrt(sdq / N), 1e-2, 3e-4);
  EXPECT_NEAR(std::sqrt(st / N), 0.1, 3e-3);
}

TEST(Sensors, EncoderQuantizationRoundsToCounts) {
  SensorSpec spec;
  spec.encoder_counts_per_rev = 4096;
  Sensors s(spec, 1);
  const double step = 2 * M_PI / 4096;
  Eigen::VectorXd q(1), z = Eigen::VectorXd::Zero(1), qm(1), dqm(1), tsm(1);
  for (double v : {0.0, 0.3 * step, 0.7 * step, 1.0, -2.5}) {
    q[0] = v;
    s.measure(q, z, z, qm, dqm, tsm);
    EXPECT_NEAR(qm[0], std::round(v / step) * step, 1e-15);
    EXPECT_LE(std::abs(qm[0] - v), 0.5 * step + 1e-15);
  }
}

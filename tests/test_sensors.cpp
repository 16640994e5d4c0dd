// Sensor noise, encoder quantization and the sensor faults: off by default, seeded, of the stated size.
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
  s.measure(0.0, q, dq, ts, qm, dqm, tsm);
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
    a.measure(0.0, z, z, z, qa, dqa, ta);
    b.measure(0.0, z, z, z, qb, dqb, tb);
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
    s.measure(0.0, q, z, z, qm, dqm, tsm);
    EXPECT_NEAR(qm[0], std::round(v / step) * step, 1e-15);
    EXPECT_LE(std::abs(qm[0] - v), 0.5 * step + 1e-15);
  }
}

// ---- Sensor faults (plant/faults.hpp), each on a constructed signal, against hand-computed readings.
namespace {

FaultSpec sensor_fault(FaultKind kind, int joint, double at) {
  return {joint, at, std::move(kind), {"test", 0, "faults"}};
}

// The readings of 2 joints at time t with true values q = (0.1, -0.2), dq = (1, 2), tau_s = (3, -4).
struct Reading {
  Eigen::VectorXd q, dq, ts;
};
Reading read_at(Sensors& s, double t, double scale = 1.0) {
  Eigen::VectorXd q(2), dq(2), ts(2);
  q << 0.1 * scale, -0.2 * scale;
  dq << 1.0 * scale, 2.0 * scale;
  ts << 3.0 * scale, -4.0 * scale;
  Reading r{Eigen::VectorXd(2), Eigen::VectorXd(2), Eigen::VectorXd(2)};
  s.measure(t, q, dq, ts, r.q, r.dq, r.ts);
  return r;
}

}  // namespace

TEST(SensorFaults, BiasAddsItsValueFromTheOnsetOnOnlyToItsSignalAndJoint) {
  Sensors s(SensorSpec{}, {sensor_fault(SensorBias{.signal = SensedSignal::tau_s, .value = 0.25}, 1, 1.0)}, 2);
  Reading r = read_at(s, 0.99);
  EXPECT_EQ(r.ts[1], -4.0);
  r = read_at(s, 1.0);
  EXPECT_EQ(r.ts[1], -3.75);
  EXPECT_EQ(r.ts[0], 3.0);
  EXPECT_EQ(r.q[1], -0.2);
  EXPECT_EQ(r.dq[1], 2.0);
}

TEST(SensorFaults, EncoderOffsetIsABiasOnQ) {
  Sensors s(SensorSpec{}, {sensor_fault(SensorBias{.signal = SensedSignal::q, .value = 0.5}, 0, 0.0)}, 2);
  const Reading r = read_at(s, 0.0);
  EXPECT_EQ(r.q[0], 0.1 + 0.5);
  EXPECT_EQ(r.q[1], -0.2);
}

TEST(SensorFaults, DriftGrowsAtItsRateFromTheOnset) {
  Sensors s(SensorSpec{}, {sensor_fault(SensorDrift{.signal = SensedSignal::tau_s, .rate = 0.5}, 0, 2.0)}, 2);
  EXPECT_EQ(read_at(s, 1.5).ts[0], 3.0);
  EXPECT_EQ(read_at(s, 2.0).ts[0], 3.0);        // 0.5 (2 - 2)
  EXPECT_EQ(read_at(s, 3.0).ts[0], 3.5);        // 0.5 (3 - 2)
  EXPECT_EQ(read_at(s, 6.0).ts[0], 3.0 + 2.0);  // 0.5 (6 - 2)
}

TEST(SensorFaults, GainScalesTheReading) {
  Sensors s(SensorSpec{}, {sensor_fault(SensorGain{.signal = SensedSignal::tau_s, .gain = 0.75}, 1, 0.5)}, 2);
  EXPECT_EQ(read_at(s, 0.0).ts[1], -4.0);
  EXPECT_EQ(read_at(s, 0.5).ts[1], -3.0);
}

TEST(SensorFaults, QuantizationRoundsToItsStep) {
  Sensors s(SensorSpec{}, {sensor_fault(SensorQuantization{.signal = SensedSignal::q, .step = 0.25}, 0, 0.0)}, 2);
  // q0 = 0.1 s: 0.1 -> 0, 1.0 -> 1.0, 1.4 -> 1.5 (1.4 / 0.25 = 5.6), -0.7 -> -0.75
  EXPECT_EQ(read_at(s, 0.0, 1.0).q[0], 0.0);
  EXPECT_EQ(read_at(s, 0.0, 10.0).q[0], 1.0);
  EXPECT_EQ(read_at(s, 0.0, 14.0).q[0], 1.5);
  EXPECT_EQ(read_at(s, 0.0, -7.0).q[0], -0.75);
}

TEST(SensorFaults, DropoutHoldsTheReadingAtTheFirstSampleAtOrAfterOnsetUntilReset) {
  Sensors s(SensorSpec{}, {sensor_fault(SensorDropout{.signal = SensedSignal::tau_s}, 0, 1.0)}, 2);
  EXPECT_EQ(read_at(s, 0.5, 1.0).ts[0], 3.0);   // before the onset: live
  EXPECT_EQ(read_at(s, 1.25, 2.0).ts[0], 6.0);  // the first sample >= 1.0: held from here
  EXPECT_EQ(read_at(s, 1.5, 5.0).ts[0], 6.0);
  EXPECT_EQ(read_at(s, 9.0, -1.0).ts[0], 6.0);
  EXPECT_EQ(read_at(s, 9.0, -1.0).ts[1], 4.0);  // the other joint stays live
  s.reset();
  EXPECT_EQ(read_at(s, 0.5, 1.0).ts[0], 3.0);
  EXPECT_EQ(read_at(s, 2.0, 3.0).ts[0], 9.0);  // a new hold after the reset
}

TEST(SensorFaults, FaultsApplyInListOrder) {
  // bias then gain: (3 + 1) * 2; gain then bias: 3 * 2 + 1.
  Sensors a(SensorSpec{},
            {sensor_fault(SensorBias{.signal = SensedSignal::tau_s, .value = 1.0}, 0, 0.0),
             sensor_fault(SensorGain{.signal = SensedSignal::tau_s, .gain = 2.0}, 0, 0.0)},
            2);
  Sensors b(SensorSpec{},
            {sensor_fault(SensorGain{.signal = SensedSignal::tau_s, .gain = 2.0}, 0, 0.0),
             sensor_fault(SensorBias{.signal = SensedSignal::tau_s, .value = 1.0}, 0, 0.0)},
            2);
  EXPECT_EQ(read_at(a, 0.0).ts[0], 8.0);
  EXPECT_EQ(read_at(b, 0.0).ts[0], 7.0);
}

TEST(SensorFaults, NoiseHasItsDeviationIsSeededAndLeavesTheBaseNoiseAlone) {
  SensorSpec spec;
  spec.dq_noise_std = 0.01;
  spec.seed = 5;
  const FaultSpec noise = sensor_fault(SensorNoise{.signal = SensedSignal::dq, .std = 0.2}, 1, 0.0);
  Sensors a(spec, {noise}, 2), b(spec, {noise}, 2), base(spec, 2);
  double s2 = 0.0;
  const int N = 20000;
  for (int k = 0; k < N; ++k) {
    const Reading ra = read_at(a, 0.0), rb = read_at(b, 0.0), r0 = read_at(base, 0.0);
    ASSERT_EQ(ra.dq[1], rb.dq[1]);  // the same scenario (seed) gives the same draws
    ASSERT_EQ(ra.dq[0], r0.dq[0]);  // the base noise's sequence is not shifted by the fault's
    const double e = ra.dq[1] - r0.dq[1];
    s2 += e * e;
  }
  EXPECT_NEAR(std::sqrt(s2 / N), 0.2, 6e-3);
  a.reset();
  Sensors fresh(spec, {noise}, 2);
  EXPECT_EQ(read_at(a, 0.0).dq[1], read_at(fresh, 0.0).dq[1]);  // reset restarts the stream
}

TEST(SensorFaults, IntermittentBiasIsOnInTheFirstDutyOfEachPeriod) {
  FaultSpec f = sensor_fault(SensorBias{.signal = SensedSignal::tau_s, .value = 1.0}, 0, 1.0);
  f.period = 0.5;
  f.duty = 0.25;  // on in [1, 1.125), [1.5, 1.625), ...
  Sensors s(SensorSpec{}, {f}, 2);
  EXPECT_EQ(read_at(s, 0.9).ts[0], 3.0);
  EXPECT_EQ(read_at(s, 1.0).ts[0], 4.0);
  EXPECT_EQ(read_at(s, 1.0625).ts[0], 4.0);
  EXPECT_EQ(read_at(s, 1.125).ts[0], 3.0);
  EXPECT_EQ(read_at(s, 1.375).ts[0], 3.0);
  EXPECT_EQ(read_at(s, 1.5).ts[0], 4.0);
  EXPECT_EQ(read_at(s, 2.125).ts[0], 3.0);
}

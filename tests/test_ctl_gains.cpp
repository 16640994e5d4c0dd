// Building controllers from a ControllerSpec: defaults, overrides (scalar or per joint), and
// every kind of bad gain or option reported as InputError at the offending entry.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "input_error_checks.hpp"
#include "mrm/controllers/nftsmc.hpp"
#include "mrm/controllers/nn_itsmc.hpp"
#include "mrm/controllers/pid_smc.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/simulation/controller_factory.hpp"
#include "mrm/simulation/gain_reader.hpp"
#include "test_ctl_support.hpp"

using namespace mrm;
using namespace mrm::ctl_test;

namespace {

const Model& arm() {
  static const Model m = three_joint_arm();
  return m;
}

std::unique_ptr<ArmController> build(const ControllerSpec& s, bool has_reference = true) {
  return make_controller(s, ControllerContext{arm(), 1e-4, has_reference});
}

// Builds s, expects an InputError at (line, key) whose message contains `fragment`.
void expect_input_error(const ControllerSpec& s, int line, const std::string& key, const std::string& fragment,
                        bool has_reference = true) {
  try {
    build(s, has_reference);
    ADD_FAILURE() << "no InputError for " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

const NnItsmcJointController& nn_joint(ArmController& c, int i) {
  return dynamic_cast<const NnItsmcJointController&>(dynamic_cast<DecentralizedController&>(c).joint(i));
}

}  // namespace

TEST(CtlFactory, KnowsEveryType) {
  const auto types = controller_types();
  for (const char* t : {"open_loop", "nn_itsmc", "pid_smc", "nftsmc", "pd_jtf", "computed_torque"})
    EXPECT_NE(std::find(types.begin(), types.end(), t), types.end()) << t;
  for (const char* t : {"nn_itsmc", "pid_smc", "nftsmc", "pd_jtf"}) {
    auto c = build(spec_of(t));
    EXPECT_EQ(c->dof(), 3);
    EXPECT_TRUE(c->decentralized()) << t;
  }
  auto ct = build(spec_of("computed_torque"));
  EXPECT_FALSE(ct->decentralized());
  EXPECT_EQ(ct->dof(), 3);
}

TEST(CtlFactory, UnknownTypeAndMissingReference) {
  expect_input_error(spec_of("nn_itsmcc"), 3, "controller.type", "one of open_loop, nn_itsmc");
  for (const char* t : {"nn_itsmc", "pid_smc", "nftsmc", "pd_jtf", "computed_torque"})
    expect_input_error(spec_of(t), 3, "controller.type", "reference", false);
}

TEST(CtlFactory, NnItsmcDiagnosticNames) {
  auto c = build(spec_of("nn_itsmc"));
  const auto names = c->diagnostic_names();
  for (const char* n : {"s", "omega_hat", "f_hat", "p_hat", "gamma_hat", "eps_hat", "xi", "chi_dot_cmd"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

namespace {
// Every nn_itsmc gain, by name, against `expected` (which must name them all).
void expect_nn_itsmc_gains(const NnItsmcGains& g, const std::vector<std::pair<const char*, double>>& expected) {
  ASSERT_EQ(expected.size(), NnItsmcGains::fields().size());
  for (const auto& entry : expected) {
    // (Not a structured binding: clang 14, the sanitizer builds' compiler, cannot capture one.)
    const char* name = entry.first;
    const double value = entry.second;
    const auto f = std::find_if(NnItsmcGains::fields().begin(), NnItsmcGains::fields().end(),
                                [&](const auto& field) { return std::string(field.name) == name; });
    ASSERT_NE(f, NnItsmcGains::fields().end()) << name;
    EXPECT_EQ(g.*(f->member), value) << name;
  }
}
}  // namespace

TEST(CtlGains, NnItsmcPaperPresetIsThePapersSection5) {
  // lambda 10, mu 10, nu 3, alpha1 3, alpha2 5/3, sigma 15, k1 15, k2 10, centres [-2 .. 2] and
  // width 3 for every network, xi_f 0.003, xi_p 500, xi_Gamma 0.003, Psi 100, I_m 3.45e-5,
  // gamma 101; no leakage, no projection (the paper has none).
  constexpr double kNone = std::numeric_limits<double>::infinity();
  expect_nn_itsmc_gains(NnItsmcGains::paper(), {{"lambda", 10.0},
                                                {"mu", 10.0},
                                                {"nu", 3.0},
                                                {"alpha1", 3.0},
                                                {"alpha2", 5.0 / 3},
                                                {"sigma", 15.0},
                                                {"k1", 15.0},
                                                {"k2", 10.0},
                                                {"xi_f", 0.003},
                                                {"xi_p", 500.0},
                                                {"xi_gamma", 0.003},
                                                {"psi", 100.0},
                                                {"rbf_width", 3.0},
                                                {"rbf_centre_min", -2.0},
                                                {"rbf_centre_max", 2.0},
                                                {"p_width", 3.0},
                                                {"p_centre_min", -2.0},
                                                {"p_centre_max", 2.0},
                                                {"leakage", 0.0},
                                                {"w_f_max", kNone},
                                                {"w_p_max", kNone},
                                                {"w_gamma_max", kNone},
                                                {"eps_max", kNone},
                                                {"rotor_inertia", 3.45e-5},
                                                {"gear_ratio", 101.0},
                                                {"boundary_layer", 0.01}});
}

TEST(CtlGains, DefaultsAreTheEngineeredOnesAndTheModulesOwnMotor) {
  // docs/controllers.md, "Engineered defaults"; the paper's values are NnItsmcGains::paper().
  Model m = three_joint_arm();
  m.modules[1].rotor_inertia = 5.0e-5;
  m.modules[2].gear_ratio = 51.0;
  auto c = make_controller(spec_of("nn_itsmc"), ControllerContext{m, 1e-4, true});
  const NnItsmcGains& g0 = nn_joint(*c, 0).gains();
  expect_nn_itsmc_gains(g0, {{"lambda", 10.0},
                             {"mu", 10.0},
                             {"nu", 3.0},
                             {"alpha1", 0.5},
                             {"alpha2", 5.0 / 3},
                             {"sigma", 15.0},
                             {"k1", 15.0},
                             {"k2", 10.0},
                             {"xi_f", 250.0},
                             {"xi_p", 1500.0},
                             {"xi_gamma", 0.003},
                             {"psi", 100.0},
                             {"rbf_width", 3.0},
                             {"rbf_centre_min", -2.0},
                             {"rbf_centre_max", 2.0},
                             {"p_width", 0.25},
                             {"p_centre_min", 0.0},
                             {"p_centre_max", 1.0},
                             {"leakage", 1.0},
                             {"w_f_max", 35.0},
                             {"w_p_max", 25.0},
                             {"w_gamma_max", 0.12},
                             {"eps_max", 70.0},
                             {"rotor_inertia", 3.45e-5},
                             {"gear_ratio", 101.0},
                             {"boundary_layer", 0.01}});
  // Each joint copies only its own module's nominal motor.
  EXPECT_EQ(nn_joint(*c, 1).gains().rotor_inertia, 5.0e-5);
  EXPECT_EQ(nn_joint(*c, 1).gains().gear_ratio, 101.0);
  EXPECT_EQ(nn_joint(*c, 2).gains().gear_ratio, 51.0);
  EXPECT_EQ(nn_joint(*c, 2).gains().rotor_inertia, 3.45e-5);
}

TEST(CtlGains, ScalarAndPerJointOverrides) {
  ControllerSpec s = spec_of("nn_itsmc");
  add_gain(s, "lambda", {5.0, 10.0, 20.0});
  add_gain(s, "sigma", {30.0});
  add_gain(s, "rotor_inertia", {4e-5});
  auto c = build(s);
  EXPECT_EQ(nn_joint(*c, 0).gains().lambda, 5.0);
  EXPECT_EQ(nn_joint(*c, 2).gains().lambda, 20.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(nn_joint(*c, i).gains().sigma, 30.0);
    EXPECT_EQ(nn_joint(*c, i).gains().rotor_inertia, 4e-5);
  }
}

TEST(CtlGains, Eq9ExponentConditions) {
  ControllerSpec s = spec_of("nn_itsmc");
  add_gain(s, "alpha2", {2.5}, 12);
  expect_input_error(s, 12, "controller.gains.alpha2", "1 < alpha2 < 2");
  s = spec_of("nn_itsmc");
  add_gain(s, "alpha2", {1.0}, 12);
  expect_input_error(s, 12, "controller.gains.alpha2", "1 < alpha2 < 2");
  // alpha1 > 0 (any alpha1 > 0 makes the surface's dynamics stable; the paper's alpha1 > alpha2
  // is not needed, docs/controllers.md "Engineered defaults" (a)): 1.5 < alpha2 is accepted.
  s = spec_of("nn_itsmc");
  add_gain(s, "alpha1", {0.0}, 13);
  expect_input_error(s, 13, "controller.gains.alpha1", "> 0");
  s = spec_of("nn_itsmc");
  add_gain(s, "alpha1", {1.5}, 13);
  EXPECT_NO_THROW(build(s));
  // A bad alpha2 is reported at alpha2 (joint 1) whatever alpha1 is.
  s = spec_of("nn_itsmc");
  add_gain(s, "alpha2", {1.0, 1.5, 1.9}, 14);
  add_gain(s, "alpha1", {3.0, 3.0, 3.0}, 15);
  expect_input_error(s, 14, "controller.gains.alpha2", "(joint 1)");
}

TEST(CtlGains, InvalidValues) {
  struct Case {
    const char* type;
    const char* gain;
    double value;
    const char* fragment;
  } cases[] = {
      {"nn_itsmc", "lambda", 0.0, "> 0"},
      {"nn_itsmc", "sigma", -1.0, "> 0"},
      {"nn_itsmc", "k1", 0.0, "> 0"},
      {"nn_itsmc", "k2", -2.0, "> 0"},
      {"nn_itsmc", "mu", 0.0, "> 0"},
      {"nn_itsmc", "nu", 0.0, "> 0"},
      {"nn_itsmc", "xi_p", -1.0, ">= 0"},
      {"nn_itsmc", "psi", -1.0, ">= 0"},
      {"nn_itsmc", "rbf_width", 0.0, "> 0"},
      {"nn_itsmc", "rotor_inertia", 0.0, "> 0"},
      {"nn_itsmc", "gear_ratio", -101.0, "> 0"},
      {"nn_itsmc", "leakage", -0.1, ">= 0"},
      {"nn_itsmc", "eps_max", 0.0, "> 0"},
      {"nn_itsmc", "boundary_layer", 0.0, "> 0"},
      {"nn_itsmc", "rbf_centre_max", -3.0, "rbf_centre_min"},
      {"nn_itsmc", "p_width", 0.0, "> 0"},
      {"nn_itsmc", "p_centre_max", -3.0, "p_centre_min"},
      {"nn_itsmc", "w_f_max", 0.0, "> 0"},
      {"nn_itsmc", "w_gamma_max", -1.0, "> 0"},
      {"nn_itsmc", "alpha1", -0.5, "> 0"},
      {"nn_itsmc", "lambda", INFINITY, "finite"},
      {"pid_smc", "kd", 0.0, "> 0"},
      {"pid_smc", "kp", -1.0, ">= 0"},
      {"pid_smc", "k_switch", -1.0, ">= 0"},
      {"nftsmc", "p", 7.0, "1 < p/q < 2"},
      {"nftsmc", "q", 5.0, "1 < p/q < 2"},
      {"nftsmc", "lambda", 0.5, ">= 1"},
      {"nftsmc", "beta", 0.0, "> 0"},
      {"pd_jtf", "kp", -900.0, ">= 0"},
      {"computed_torque", "kd", -1.0, ">= 0"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.type) + "." + c.gain);
    ControllerSpec s = spec_of(c.type);
    add_gain(s, c.gain, {c.value}, 17);
    expect_input_error(s, 17, std::string("controller.gains.") + c.gain, c.fragment);
  }
  // NaN is never a gain.
  ControllerSpec s = spec_of("pd_jtf");
  add_gain(s, "kp", {std::nan("")}, 18);
  expect_input_error(s, 18, "controller.gains.kp", "NaN");
  // The unbounded default of a bound cannot be written in a file (.inf is rejected there): the
  // message says to leave the gain out instead.
  for (const char* g : {"eps_max", "w_p_max", "w_f_max", "w_gamma_max"}) {
    s = spec_of("nn_itsmc");
    add_gain(s, g, {-1.0}, 19);
    expect_input_error(s, 19, std::string("controller.gains.") + g, "leave the gain out");
    try {
      build(s);
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).find(".inf"), std::string::npos) << e.what();
    }
  }
}

TEST(CtlGains, UnknownNamesAndWrongLengths) {
  ControllerSpec s = spec_of("nn_itsmc");
  add_gain(s, "lamda", {10.0}, 21);
  expect_input_error(s, 21, "controller.gains.lamda", "one of lambda, mu");
  s = spec_of("pid_smc");
  add_gain(s, "lambda", {10.0}, 22);  // a gain of another controller
  expect_input_error(s, 22, "controller.gains.lambda", "pid_smc");
  s = spec_of("nn_itsmc");
  add_gain(s, "lambda", {1.0, 2.0}, 23);
  expect_input_error(s, 23, "controller.gains.lambda", "list of 3 numbers");
  s = spec_of("nftsmc");
  add_gain(s, "k", {1.0, 2.0, 3.0, 4.0}, 24);
  expect_input_error(s, 24, "controller.gains.k", "got a list of 4");
  s = spec_of("nn_itsmc");
  add_gain(s, "mu", {1.0}, 25);
  add_gain(s, "mu", {2.0}, 26);
  expect_input_error(s, 26, "controller.gains.mu", "twice");
}

TEST(CtlOptions, BooleansWordsAndMisplacedEntries) {
  ControllerSpec s = spec_of("nn_itsmc");
  add_option(s, "observer", "maybe", 30);
  expect_input_error(s, 30, "controller.options.observer", "true or false");
  s = spec_of("nn_itsmc");
  add_option(s, "switching", "smooth", 31);
  expect_input_error(s, 31, "controller.options.switching", "sign | saturation");
  s = spec_of("nn_itsmc");
  add_option(s, "obsever", "false", 32);
  expect_input_error(s, 32, "controller.options.obsever", "one of observer");
  s = spec_of("nn_itsmc");
  add_option(s, "leakage", "0.1", 33);  // a number: it is a gain
  expect_input_error(s, 33, "controller.options.leakage", "controller.gains");
  s = spec_of("nn_itsmc");
  add_gain(s, "observer", {0.0}, 34);
  expect_input_error(s, 34, "controller.gains.observer", "controller.options");
  s = spec_of("pd_jtf");
  add_option(s, "switching", "sign", 35);  // pd_jtf has no options
  expect_input_error(s, 35, "controller.options.switching", "pd_jtf");
  // Accepted spellings.
  for (const char* v : {"false", "no", "off", "False", "NO"}) {
    ControllerSpec ok = spec_of("nn_itsmc");
    add_option(ok, "observer", v);
    add_option(ok, "super_twisting", "yes");
    add_option(ok, "switching", "saturation");
    EXPECT_NO_THROW(build(ok)) << v;
  }
}

TEST(CtlOptions, AblationOptionReachesTheJoints) {
  ControllerSpec s = spec_of("nn_itsmc");
  add_option(s, "observer", "false");
  auto c = build(s);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(3), q = Eigen::VectorXd::Constant(3, 0.1);
  ArmSignals in{0.0, q, z, z, z, z, z};
  c->reset(in);
  Eigen::VectorXd u(3);
  for (int k = 0; k < 100; ++k) ASSERT_EQ(c->update(in, 1e-4, u), ControlStatus::ok);
  const int omega = diagnostic_index(*c, "omega_hat");
  for (int i = 0; i < 3; ++i) EXPECT_EQ(c->diagnostic(omega, i), 0.0);
}

TEST(CtlOptions, LongNamesAndValuesAreCutInMessages) {
  const std::string big(5'000'000, 'x');
  const auto expect_short = [](const ControllerSpec& spec, const std::string& fragment) {
    try {
      build(spec);
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      mrm::test_support::expect_short_message(e.what(), fragment);
    }
  };
  expect_short(spec_of(big), "a controller type");
  ControllerSpec s = spec_of("nn_itsmc");
  add_option(s, "observer", big);
  expect_short(s, "true or false");
  s = spec_of("nn_itsmc");
  add_option(s, "switching", big);
  expect_short(s, "sign | saturation");
  s = spec_of("pid_smc");
  add_gain(s, big, {1.0});  // its key, controller.gains.xxx..., is cut too
  expect_short(s, "a gain of the pid_smc controller");
  s = spec_of("nn_itsmc");
  add_gain(s, big, {1.0});
  add_gain(s, big, {2.0});
  expect_short(s, "given twice");
}

// 200k gains and 200k options built in code (the scenario loader's duplicate check does not
// guard these): the reader's own duplicate check and lookups once compared every name with every
// other (minutes); indexed, this is linear. Runs under its own ctest TIMEOUT of 120 s
// (tests/CMakeLists.txt), which only a near-linear reader meets.
TEST(LoadScale, GainReaderTakesHugeMapsInLinearTime) {
  constexpr int kNames = 200'000;
  ControllerSpec s = spec_of("pid_smc");
  for (int i = 0; i < kNames; ++i) add_gain(s, "g" + std::to_string(i), {1.0}, 10);
  for (int i = 0; i < kNames; ++i) add_option(s, "o" + std::to_string(i), "on", 20);
  add_gain(s, "kp", {2.0}, 30);  // a known gain after all of them is still found
  expect_input_error(s, 10, "controller.gains.g0", "a gain of the pid_smc controller");
  s.gains.erase(s.gains.begin(), s.gains.begin() + kNames);
  expect_input_error(s, 20, "controller.options.o0", "an option of the pid_smc controller");
  add_gain(s, "kp", {3.0}, 31);  // the duplicate comes last
  expect_input_error(s, 31, "controller.gains.kp", "given twice");
}

namespace {
// A Gains struct whose two presets differ, to see which one a spec starts from.
struct TwoPresets {
  double k = 1.0;
  double rotor_inertia = 0.0;
  double gear_ratio = 0.0;
  static TwoPresets paper() {
    TwoPresets g;
    g.k = 2.0;
    return g;
  }
};
}  // namespace

TEST(CtlPresets, PaperStartsFromPaperAndDefaultFromTheDefaults) {
  ControllerSpec s = spec_of("pid_smc");
  EXPECT_EQ(s.preset, "default");
  EXPECT_EQ(preset_gains<TwoPresets>(s).k, 1.0);
  EXPECT_EQ(preset_with_module_motor<TwoPresets>(s, arm())[1].k, 1.0);
  s.preset = "paper";
  EXPECT_EQ(preset_gains<TwoPresets>(s).k, 2.0);
  const std::vector<TwoPresets> per_joint = preset_with_module_motor<TwoPresets>(s, arm());
  ASSERT_EQ(per_joint.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(per_joint[i].k, 2.0);
    EXPECT_EQ(per_joint[i].rotor_inertia, arm().modules[i].rotor_inertia);
    EXPECT_EQ(per_joint[i].gear_ratio, arm().modules[i].gear_ratio);
  }
}

// The paper's literal values (Section 5; k = 20 read as rad/s^2 where the paper gives no unit),
// whatever the engineered defaults become.
TEST(CtlPresets, ThePaperPresetHoldsThePapersValues) {
  const PidSmcGains pid = PidSmcGains::paper();
  EXPECT_EQ(pid.kp, 230.0);
  EXPECT_EQ(pid.ki, 98.0);
  EXPECT_EQ(pid.kd, 10.0);
  EXPECT_EQ(pid.k_switch, 20.0);
  EXPECT_EQ(pid.boundary_layer, 0.05);
  const NftsmcGains nft = NftsmcGains::paper();
  EXPECT_EQ(nft.beta, 35.0);
  EXPECT_EQ(nft.p, 5.0);
  EXPECT_EQ(nft.q, 3.0);
  EXPECT_EQ(nft.lambda, 7.0 / 5.0);
  EXPECT_EQ(nft.alpha, 1.0);
  EXPECT_EQ(nft.k, 20.0);
  EXPECT_EQ(nft.boundary_layer, 1e-3);
  EXPECT_FALSE(pid.validate());
  EXPECT_FALSE(nft.validate());

  // A built nn_itsmc with preset paper carries them (it shows its gains); an override still wins.
  ControllerSpec s = spec_of("nn_itsmc");
  s.preset = "paper";
  add_gain(s, "sigma", {30.0});
  auto c = build(s);
  const NnItsmcGains& g = nn_joint(*c, 1).gains();
  const NnItsmcGains paper = NnItsmcGains::paper();
  for (const auto& f : NnItsmcGains::fields()) {
    const std::string name = f.name;
    if (name == "sigma" || name == "rotor_inertia" || name == "gear_ratio") continue;
    EXPECT_EQ(g.*(f.member), paper.*(f.member)) << name;
  }
  EXPECT_EQ(g.alpha1, 3.0);
  EXPECT_EQ(g.xi_f, 0.003);
  EXPECT_EQ(g.sigma, 30.0);
  EXPECT_EQ(g.rotor_inertia, arm().modules[1].rotor_inertia);
  // Every type builds with either preset.
  for (const std::string& type : controller_types()) {
    // open_loop has no gains; a plugin's defaults are its library's schema (no presets: test_plugin).
    if (type == "open_loop" || type == "plugin") continue;
    for (const char* preset : {"default", "paper"}) {
      ControllerSpec t = spec_of(type);
      t.preset = preset;
      EXPECT_NO_THROW(build(t)) << type << " " << preset;
    }
  }
}

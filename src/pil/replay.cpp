#include "mrm/pil/replay.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "mrm/controllers/c_config.hpp"
#include "mrm/controllers/nftsmc.hpp"
#include "mrm/controllers/nn_itsmc.hpp"
#include "mrm/controllers/pd_jtf.hpp"
#include "mrm/controllers/pid_smc.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/version.hpp"

namespace mrm::pil {

namespace {

std::string number(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

// |d| in ulps of the reference value in the target's precision.
double ulps(double value, double reference, int real_size) {
  if (value == reference) return 0.0;
  if (real_size == 4) {
    const auto r = static_cast<float>(reference);
    const float ulp = std::abs(std::nextafter(r, std::numeric_limits<float>::infinity()) - r);
    return std::abs(value - reference) / static_cast<double>(ulp);
  }
  const double ulp = std::abs(std::nextafter(reference, std::numeric_limits<double>::infinity()) - reference);
  return std::abs(value - reference) / ulp;
}

// The commands of the law `c` computed here in precision R on the same signals (rounded to R as
// the firmware receives them): what the firmware computes, but with this machine's libm.
template <class R, class Law, class... Args>
std::vector<double> run_law(const std::vector<JointSignals>& in, double dt, const Args&... args) {
  Law law;
  if (law.init(args...)) return {};
  std::vector<double> u(in.size());
  R command = 0;
  for (std::size_t k = 0; k < in.size(); ++k) {
    const JointSignals& d = in[k];
    const BasicJointSignals<R> s{static_cast<R>(d.t),       static_cast<R>(d.q),     static_cast<R>(d.dq),
                                 static_cast<R>(d.tau_s),   static_cast<R>(d.q_ref), static_cast<R>(d.dq_ref),
                                 static_cast<R>(d.ddq_ref), static_cast<R>(d.u_prev)};
    if (k == 0) law.reset(s);
    law.update(s, static_cast<R>(dt), command);
    u[k] = static_cast<double>(command);
  }
  return u;
}

template <class R>
std::vector<double> law_commands(const mrm_jc_config& c, const std::vector<JointSignals>& in, double dt) {
  namespace cc = c_config;
  Switching sw = Switching::sign;
  cc::from_c(c.switching, sw);
  switch (c.type) {
    case MRM_JC_NN_ITSMC: {
      NnItsmcOptions o;
      cc::from_c(c.law.nn_itsmc.options, o);
      return run_law<R, NnItsmcJoint<R>>(in, dt, cc::from_c(c.law.nn_itsmc.gains), o);
    }
    case MRM_JC_PID_SMC:
      return run_law<R, PidSmcJoint<R>>(in, dt, cc::from_c(c.law.pid_smc), sw);
    case MRM_JC_NFTSMC:
      return run_law<R, NftsmcJoint<R>>(in, dt, cc::from_c(c.law.nftsmc), sw);
    default:
      return run_law<R, PdJtfJoint<R>>(in, dt, cc::from_c(c.law.pd_jtf));
  }
}

// max |a - b|, and how many are equal.
std::pair<double, long> compare(const std::vector<UpdateReply>& fw, const std::vector<double>& host) {
  double worst = 0.0;
  long equal = 0;
  for (std::size_t k = 0; k < fw.size() && k < host.size(); ++k) {
    worst = std::max(worst, std::abs(fw[k].u - host[k]));
    if (fw[k].u == host[k]) ++equal;
  }
  return {worst, equal};
}

}  // namespace

nlohmann::json instruction_stats(std::vector<double> counts) {
  nlohmann::json j;
  if (counts.empty()) return j;
  double sum = 0.0;
  for (double c : counts) sum += c;
  std::sort(counts.begin(), counts.end());
  auto at = [&](double q) { return counts[static_cast<std::size_t>(q * static_cast<double>(counts.size() - 1))]; };
  j["mean"] = sum / static_cast<double>(counts.size());
  j["min"] = counts.front();
  j["median"] = at(0.5);
  j["p99"] = at(0.99);
  j["max"] = counts.back();
  return j;
}

nlohmann::json replay_trace(const SignalTrace& trace, const std::string& trace_path, const ReplayOptions& options,
                            OutputTransaction& out) {
  const Target& target = target_named(options.target, {"command line", 0, "--target"});
  const std::string image = firmware_image(target, options.firmware, {"command line", 0, "--firmware"});
  if (!trace.has_config && options.builtin < 0)
    throw InputError(
        trace_path, 0, "",
        fmt::format("a trace of a controller with a firmware form (this one's, {}, has none)", trace.controller));
  if (trace.records.empty()) throw InputError(trace_path, 0, "", "a trace with at least one period");
  JointEmulator emulator(target, image, fmt::format("joint {}", trace.joint), options.emulator,
                         {"command line", 0, "--firmware"});
  if (options.builtin >= 0 && static_cast<std::uint32_t>(options.builtin) >= emulator.hello().builtin_configs)
    throw InputError(SourceLocation{"command line", 0, "--builtin"},
                     fmt::format("a config compiled into the image (it has {})", emulator.hello().builtin_configs));
  mrm_jc_config config = trace.config;
  config.real_size = static_cast<std::uint32_t>(target.real_size);
  const mrm_link_config_reply cr = options.builtin >= 0
                                       ? emulator.configure_builtin(static_cast<std::uint32_t>(options.builtin))
                                       : emulator.configure(config);
  if (cr.status != MRM_JC_OK)
    throw InputError(
        trace_path, 0, "",
        fmt::format("a config the {} firmware accepts: it refused gain {}: {}", target.name, cr.gain, cr.expected));
  // The trace's first record is t = 0: the module's reset, then its first update.
  if (!emulator.reset(trace.records.front().signals)) throw LinkError(emulator.error());
  std::vector<JointSignals> in;
  in.reserve(trace.records.size());
  for (const SignalRecord& r : trace.records) in.push_back(r.signals);
  std::vector<UpdateReply> replies;
  const auto start = std::chrono::steady_clock::now();
  emulator.updates(in, trace.control_period, replies);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  emulator.finish();

  // Agreement, and its growth over the trace (per second of it).
  double max_abs = 0.0, sum_sq = 0.0, max_ulps = 0.0, scale = 0.0, first_difference = -1.0;
  long equal = 0, status_mismatch = 0;
  std::vector<double> per_second, instructions;
  instructions.reserve(replies.size());
  std::string csv = "t,u_host,u_firmware,difference,instructions\n";
  for (std::size_t k = 0; k < replies.size(); ++k) {
    const SignalRecord& r = trace.records[k];
    const UpdateReply& f = replies[k];
    if (static_cast<int>(r.status) != f.status) ++status_mismatch;
    const double d = f.u - r.u;
    if (d == 0.0) ++equal;
    if (d != 0.0 && first_difference < 0.0) first_difference = r.signals.t;
    max_abs = std::max(max_abs, std::abs(d));
    sum_sq += d * d;
    scale = std::max(scale, std::abs(r.u));
    max_ulps = std::max(max_ulps, ulps(f.u, r.u, target.real_size));
    const auto second = static_cast<std::size_t>(std::max(0.0, std::floor(r.signals.t)));
    if (per_second.size() <= second) per_second.resize(second + 1, 0.0);
    per_second[second] = std::max(per_second[second], std::abs(d));
    instructions.push_back(f.instructions);
    if (static_cast<long>(k) % options.every == 0)
      csv += number(r.signals.t) + "," + number(r.u) + "," + number(f.u) + "," + number(d) + "," +
             number(f.instructions) + "\n";
  }
  out.write_text("replay.csv", csv);

  nlohmann::json j;
  j["made_by"] = {{"program", std::string("mrm-ftc ") + kVersion},
                  {"command", options.provenance},
                  {"trace", trace_path},
                  {"emulator", emulator.command()},
                  {"qemu", qemu_version()}};
  j["target"] = {{"name", target.name},
                 {"cpu", target.cpu},
                 {"machine", target.machine},
                 {"precision", target.real_size == 4 ? "float" : "double"},
                 {"image", image},
                 {"cpuid", fmt::format("0x{:08x}", emulator.hello().cpuid)}};
  j["controller"] = trace.controller;
  j["config"] =
      options.builtin >= 0 ? fmt::format("compiled into the image (index {})", options.builtin) : "the trace's";
  j["joint"] = trace.joint;
  j["updates"] = replies.size();
  j["control_period_s"] = trace.control_period;
  j["duration_s"] = static_cast<double>(replies.size()) * trace.control_period;
  j["agreement"] = {
      {"bitwise_equal_commands", equal},
      {"status_mismatches", status_mismatch},
      {"max_abs_difference_Nm", max_abs},
      {"rms_difference_Nm", std::sqrt(sum_sq / static_cast<double>(replies.size()))},
      {"max_abs_command_Nm", scale},
      {"max_difference_relative_to_max_command", scale > 0.0 ? max_abs / scale : 0.0},
      {"max_ulps_of_host_command_in_target_precision", max_ulps},
      {"first_difference_at_s", first_difference < 0.0 ? nlohmann::json(nullptr) : nlohmann::json(first_difference)},
      {"max_abs_difference_per_second_Nm", per_second}};
  // The same law computed here in the target's precision (this machine's libm, the firmware's
  // arithmetic): what is left is the two libms' difference.
  if (options.builtin < 0) {
    const std::vector<double> here = target.real_size == 4 ? law_commands<float>(config, in, trace.control_period)
                                                           : law_commands<double>(config, in, trace.control_period);
    const auto [worst, equal] = compare(replies, here);
    j["agreement_with_the_law_in_target_precision_here"] = {
        {"precision", target.real_size == 4 ? "float" : "double"},
        {"bitwise_equal_commands", equal},
        {"max_abs_difference_Nm", worst},
        {"note",
         "the same law and precision computed by mrm-ftc on this machine: the firmware's libm and "
         "compiler against the host's"}};
  }
  j["instructions_per_update"] = instruction_stats(instructions);
  j["instructions_per_update"]["shift"] = options.emulator.icount_shift;
  j["instructions_per_update"]["note"] =
      "QEMU's instruction count (-icount), mrm_jc_update alone (the link excluded); instructions, not cycles";
  j["wall_time_s"] = wall;
  j["units"] = {{"torques", "motor side, N m"}};
  out.write_text("replay.json", j.dump(2) + "\n");
  return j;
}

}  // namespace mrm::pil

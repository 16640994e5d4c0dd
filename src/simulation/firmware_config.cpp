#include "mrm/simulation/firmware_config.hpp"

#include <fmt/format.h>

#include <cmath>

#include "law_factories.hpp"
#include "mrm/controllers/c_config.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/number_text.hpp"

namespace mrm {

namespace {

// A C literal that reads back as x (doubles: shortest round trip, with a '.' or an exponent).
std::string c_number(double x) {
  if (std::isinf(x)) return x > 0 ? "INFINITY" : "-INFINITY";
  std::string s = fmt_number(x);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

template <class G>
std::string gains_text(const G& g, const char* indent) {
  std::string out;
  for (const auto& f : G::fields()) out += fmt::format("{}.{} = {},\n", indent, f.name, c_number(g.*f.member));
  return out;
}

const char* switching_text(std::int32_t s) {
  return s == MRM_JC_SWITCHING_SIGN ? "MRM_JC_SWITCHING_SIGN" : "MRM_JC_SWITCHING_SATURATION";
}

const char* type_text(std::int32_t t) {
  switch (t) {
    case MRM_JC_NN_ITSMC:
      return "MRM_JC_NN_ITSMC";
    case MRM_JC_PID_SMC:
      return "MRM_JC_PID_SMC";
    case MRM_JC_NFTSMC:
      return "MRM_JC_NFTSMC";
    default:
      return "MRM_JC_PD_JTF";
  }
}

// The .law member's initialiser, its lines indented by 8 spaces (inside the config's braces).
std::string law_text(const mrm_jc_config& c) {
  namespace cc = c_config;
  const char* in3 = "            ";
  switch (c.type) {
    case MRM_JC_NN_ITSMC: {
      const mrm_jc_nn_itsmc_options& o = c.law.nn_itsmc.options;
      std::string out = "        .law = {.nn_itsmc = {\n            .gains = {\n";
      out += gains_text(cc::from_c(c.law.nn_itsmc.gains), "                ");
      out += "            },\n";
      out += fmt::format(
          "{0}.options = {{\n{0}    .observer = {1}, .f_network = {2}, .p_network = {3}, .compensator = {4},\n"
          "{0}    .super_twisting = {5}, .eps_adaptation = {6},\n{0}    .switching = {7},\n"
          "{0}    .loop_resolution = {8},\n{0}}},\n",
          in3, o.observer, o.f_network, o.p_network, o.compensator, o.super_twisting, o.eps_adaptation,
          switching_text(o.switching),
          o.loop_resolution == MRM_JC_LOOP_MANIFOLD ? "MRM_JC_LOOP_MANIFOLD" : "MRM_JC_LOOP_FULL");
      return out + "        }},\n";
    }
    case MRM_JC_PID_SMC:
      return "        .law = {.pid_smc = {\n" + gains_text(cc::from_c(c.law.pid_smc), in3) + "        }},\n";
    case MRM_JC_NFTSMC:
      return "        .law = {.nftsmc = {\n" + gains_text(cc::from_c(c.law.nftsmc), in3) + "        }},\n";
    default:
      return "        .law = {.pd_jtf = {\n" + gains_text(cc::from_c(c.law.pd_jtf), in3) + "        }},\n";
  }
}

}  // namespace

std::vector<std::string> firmware_controller_types() { return {"nn_itsmc", "pid_smc", "nftsmc", "pd_jtf"}; }

std::vector<mrm_jc_config> firmware_configs(const Scenario& scenario, int real_size) {
  namespace cc = c_config;
  const ControllerSpec& spec = scenario.controller;
  const ControllerContext ctx{scenario.model, scenario.simulation.control_period, scenario.reference.given,
                              scenario.parameters};
  if (ctx.model.dof() <= 0) throw InputError(spec.where, "a controller needs a robot with at least one joint");
  std::vector<mrm_jc_config> configs;
  const auto size = static_cast<std::uint32_t>(real_size);
  if (spec.type == "nn_itsmc") {
    const auto setup = nn_itsmc_setup(spec, ctx, real_size);
    for (const auto& g : setup.gains) {
      mrm_jc_config c = cc::config_header(MRM_JC_NN_ITSMC, size);
      c.law.nn_itsmc.gains = cc::to_c(g);
      c.law.nn_itsmc.options = cc::to_c(setup.options);
      configs.push_back(c);
    }
  } else if (spec.type == "pid_smc") {
    const auto setup = pid_smc_setup(spec, ctx, real_size);
    for (const auto& g : setup.gains) {
      mrm_jc_config c = cc::config_header(MRM_JC_PID_SMC, size);
      c.switching = cc::to_c(setup.options);
      c.law.pid_smc = cc::to_c(g);
      configs.push_back(c);
    }
  } else if (spec.type == "nftsmc") {
    const auto setup = nftsmc_setup(spec, ctx, real_size);
    for (const auto& g : setup.gains) {
      mrm_jc_config c = cc::config_header(MRM_JC_NFTSMC, size);
      c.switching = cc::to_c(setup.options);
      c.law.nftsmc = cc::to_c(g);
      configs.push_back(c);
    }
  } else if (spec.type == "pd_jtf") {
    const auto setup = pd_jtf_setup(spec, ctx, real_size);
    for (const auto& g : setup.gains) {
      mrm_jc_config c = cc::config_header(MRM_JC_PD_JTF, size);
      c.law.pd_jtf = cc::to_c(g);
      configs.push_back(c);
    }
  } else {
    SourceLocation where = spec.where;
    if (where.key.empty() || where.key == "controller") where.key = "controller.type";
    throw InputError(where,
                     fmt::format("a controller with a firmware form (a module's own law): one of {} (got \"{}\")",
                                 fmt::join(firmware_controller_types(), ", "), spec.type));
  }
  return configs;
}

std::string firmware_config_header(const Scenario& scenario, const std::vector<mrm_jc_config>& configs,
                                   const std::vector<int>& joints, const std::string& provenance) {
  std::string out =
      "/* The joint modules' controller configs, for the C interface mrm/controllers/joint_controller.h.\n";
  out += " * Written by " + provenance + "\n";
  out += " * from " + scenario.file + " (robot " + scenario.model.name + ", controller " + scenario.controller.type +
         ").\n";
  out += " * Torques: motor side, N m; switching gains in rad/s^2 at the joint (docs/embedded.md). */\n";
  out += "#ifndef MRM_FIRMWARE_CONFIG_H\n#define MRM_FIRMWARE_CONFIG_H\n\n#include <math.h>\n\n";
  out += "#include \"mrm/controllers/joint_controller.h\"\n\n";
  out += fmt::format("#define MRM_FIRMWARE_JOINTS {}\n\n", joints.size());
  out += "static const mrm_jc_config mrm_firmware_configs[MRM_FIRMWARE_JOINTS] = {\n";
  for (int j : joints) {
    const mrm_jc_config& c = configs.at(static_cast<std::size_t>(j));
    out += fmt::format("    /* joint {} (module {}) */\n", j + 1,
                       scenario.model.modules[static_cast<std::size_t>(j)].name);
    out += "    {\n        .abi_version = MRM_JC_ABI_VERSION,\n        .real_size = sizeof(mrm_jc_real),\n";
    out += fmt::format("        .type = {},\n        .switching = {},\n", type_text(c.type),
                       c.type == MRM_JC_PID_SMC || c.type == MRM_JC_NFTSMC ? switching_text(c.switching) : "0");
    out += law_text(c);
    out += "    },\n";
  }
  out += "};\n\n#endif /* MRM_FIRMWARE_CONFIG_H */\n";
  return out;
}

}  // namespace mrm

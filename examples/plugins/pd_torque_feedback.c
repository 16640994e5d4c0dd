/* A controller plugin (docs/benchmark.md, "Submitting a controller"): PD control with joint-torque
 * feedback for one joint module, in plain C99 against mrm/controllers/joint_controller.h.
 *
 *   u = tau_s/gamma + B^-1 (ddq_ref - kd (dq - dq_ref) - kp (q - q_ref)),   B = 1/(I_m gamma)
 *
 * u and the result are MOTOR side (N m), tau_s is the JOINT-side torque sensor. It is the same law
 * as the built-in pd_jtf, written outside the library, so a run with it must match pd_jtf's
 * (examples/plugins/check_plugin_campaign.sh checks the campaign's rows). Build: CMake target
 * mrm_example_pd_torque_feedback (examples/CMakeLists.txt), or by hand:
 *   cc -std=c99 -O2 -fPIC -shared -I include examples/plugins/pd_torque_feedback.c -o libpd_tf.so
 * Use: controller: {type: plugin, library: path/to/libpd_tf.so, name: pd_tf, gains: {kp: 900}}
 */
#include <math.h>
#include <stdlib.h>

#include "mrm/controllers/joint_controller.h"

static const mrm_jc_gain_schema kGains[] = {
    {"kp", "1/s^2", 900.0, 0.0, INFINITY},
    {"kd", "1/s", 60.0, 0.0, INFINITY},
};

static const mrm_jc_plugin_info kInfo = {MRM_JC_PLUGIN_ABI_VERSION, (uint32_t)sizeof(mrm_jc_real), "pd_torque_feedback",
                                         2, kGains};

/* One module's state: its gains and its own motor's nominal values. */
typedef struct state {
  double kp, kd, gear_ratio, B;
} state;

const mrm_jc_plugin_info* mrm_jc_plugin_describe(void) { return &kInfo; }

mrm_jc_status mrm_jc_plugin_create(const double* gains, const mrm_jc_module* module, void** out,
                                   mrm_jc_problem* problem) {
  state* s;
  const double B = 1.0 / (module->rotor_inertia * module->gear_ratio);
  if (!(isfinite(B) && B > 0.0)) {
    problem->gain = "rotor_inertia";
    problem->expected = "a module whose rotor_inertia x gear_ratio is positive";
    problem->other = "";
    return MRM_JC_BAD_GAIN;
  }
  s = (state*)malloc(sizeof(state)); /* create() may allocate; update() must not */
  if (s == NULL) return MRM_JC_FAILED;
  s->kp = gains[0];
  s->kd = gains[1];
  s->gear_ratio = module->gear_ratio;
  s->B = B;
  *out = s;
  return MRM_JC_OK;
}

mrm_jc_status mrm_jc_plugin_reset(void* st, const mrm_jc_signals* initial) {
  (void)initial;
  return st != NULL ? MRM_JC_OK : MRM_JC_NOT_READY;
}

mrm_jc_status mrm_jc_plugin_update(void* st, const mrm_jc_signals* in, mrm_jc_real dt, mrm_jc_real* u) {
  const state* s = (const state*)st;
  double a;
  if (!(isfinite(dt) && dt > 0.0)) return MRM_JC_INVALID_PERIOD;
  a = in->ddq_ref - s->kd * (in->dq - in->dq_ref) - s->kp * (in->q - in->q_ref);
  *u = in->tau_s / s->gear_ratio + a / s->B;
  return isfinite(*u) ? MRM_JC_OK : MRM_JC_NON_FINITE;
}

void mrm_jc_plugin_destroy(void* st) { free(st); }

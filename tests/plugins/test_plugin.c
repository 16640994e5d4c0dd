/* The plugin of the plugin tests (tests/test_plugin*.cpp, tests/plugin_campaign.sh): PD with
 * torque feedback (as examples/plugins/pd_torque_feedback.c) and switches that misbehave on
 * purpose. Built several times (tests/CMakeLists.txt) with:
 *   TEST_ABI_VERSION=N  declares ABI version N (the loader must refuse N != 1);
 *   TEST_NO_UPDATE      exports no mrm_jc_plugin_update (the loader must refuse it).
 * Gains: kp, kd as pd_jtf's; nan_after (s): u = NaN from that time on; allocate (0 or 1): update()
 * mallocs and frees (the real-time test's red case). create() refuses kd > kp ("kd" relation).
 * Environment: MRM_TEST_PLUGIN_CRASH_AT=N aborts the process in the first update of the N-th
 * episode this process runs (counted by joint 0's reset), to test that a campaign survives it;
 * MRM_TEST_PLUGIN_SEGV_IF_QREF_ABOVE=X writes through a null pointer (SIGSEGV) in joint 0's first
 * update with q_ref > X, so that a campaign can make one chosen episode crash (campaign --isolate). */
#include <math.h>
#include <stdlib.h>

#include "mrm/controllers/joint_controller.h"

#ifndef TEST_ABI_VERSION
#define TEST_ABI_VERSION MRM_JC_PLUGIN_ABI_VERSION
#endif

static const mrm_jc_gain_schema kGains[] = {
    {"kp", "1/s^2", 900.0, 0.0, 1.0e6},
    {"kd", "1/s", 60.0, 0.0, 1.0e4},
    {"nan_after", "s", 1.0e9, 0.0, INFINITY}, /* 1e9 s: never (a finite default reads back from JSON) */
    {"allocate", "", 0.0, 0.0, 1.0},
};

static const mrm_jc_plugin_info kInfo = {TEST_ABI_VERSION, (uint32_t)sizeof(mrm_jc_real), "test_pd", 4, kGains};

typedef struct state {
  double kp, kd, nan_after, allocate, gear_ratio, B;
  double segv_above; /* MRM_TEST_PLUGIN_SEGV_IF_QREF_ABOVE, or +inf */
  int joint, crash;
} state;

static int episodes_started = 0; /* joint 0's resets in this process (the crash switch only) */

const mrm_jc_plugin_info* mrm_jc_plugin_describe(void) { return &kInfo; }

mrm_jc_status mrm_jc_plugin_create(const double* gains, const mrm_jc_module* module, void** out,
                                   mrm_jc_problem* problem) {
  state* s;
  if (gains[1] > gains[0]) {
    problem->gain = "kd";
    problem->expected = "kd <= kp (the test plugin's relation)";
    problem->other = "kp";
    return MRM_JC_BAD_GAIN;
  }
  s = (state*)malloc(sizeof(state));
  if (s == NULL) return MRM_JC_FAILED;
  s->kp = gains[0];
  s->kd = gains[1];
  s->nan_after = gains[2];
  s->allocate = gains[3];
  s->gear_ratio = module->gear_ratio;
  s->B = 1.0 / (module->rotor_inertia * module->gear_ratio);
  s->joint = module->joint;
  s->crash = 0;
  {
    const char* segv = getenv("MRM_TEST_PLUGIN_SEGV_IF_QREF_ABOVE");
    s->segv_above = segv != NULL ? atof(segv) : INFINITY;
  }
  *out = s;
  return MRM_JC_OK;
}

mrm_jc_status mrm_jc_plugin_reset(void* st, const mrm_jc_signals* initial) {
  state* s = (state*)st;
  const char* crash_at = getenv("MRM_TEST_PLUGIN_CRASH_AT");
  (void)initial;
  if (s->joint == 0) {
    ++episodes_started;
    s->crash = crash_at != NULL && atoi(crash_at) == episodes_started;
  }
  return MRM_JC_OK;
}

#ifndef TEST_NO_UPDATE
mrm_jc_status mrm_jc_plugin_update(void* st, const mrm_jc_signals* in, mrm_jc_real dt, mrm_jc_real* u) {
  const state* s = (const state*)st;
  double a;
  if (s->crash) abort();
  if (s->joint == 0 && in->q_ref > s->segv_above) *(volatile int*)0 = 1; /* SIGSEGV on purpose */
  if (!(isfinite(dt) && dt > 0.0)) return MRM_JC_INVALID_PERIOD;
  if (s->allocate > 0.0) {
    volatile char* p = (volatile char*)malloc(64);
    if (p != NULL) p[0] = 1;
    free((void*)p);
  }
  if (in->t >= s->nan_after) {
    *u = NAN;
    return MRM_JC_OK;
  }
  a = in->ddq_ref - s->kd * (in->dq - in->dq_ref) - s->kp * (in->q - in->q_ref);
  *u = in->tau_s / s->gear_ratio + a / s->B;
  return MRM_JC_OK;
}
#endif

void mrm_jc_plugin_destroy(void* st) { free(st); }

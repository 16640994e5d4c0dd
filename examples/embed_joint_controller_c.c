/* Embedding one module's controller from C: the C interface (mrm/controllers/joint_controller.h).
 *
 * The same loop as embed_joint_controller.cpp: the paper's controller (nn_itsmc) with its
 * default gains for one module at 10 kHz against a stand-in joint. A module's real firmware
 * fills its mrm_jc_config from the initialiser `mrm-ftc export-firmware SCENARIO --joint i`
 * writes (docs/embedded.md); here it is filled by hand. Built as C99; linked with
 * mrm::controllers (its implementation is C++, the interface is C). */
#include <math.h>
#include <stdio.h>

#include "mrm/controllers/joint_controller.h"

/* Stand-in hardware: link inertia J (kg m^2) behind a reducer, motor-side disturbance. */
typedef struct {
  double J, I_m, gamma, q, dq, tau_s;
} stand_in_joint;

static void joint_step(stand_in_joint* j, double u_motor, double t, double dt) {
  const double d = 0.05 * sin(t); /* motor side, N m */
  const double ddq = j->gamma * (u_motor - d) / (j->J + j->I_m * j->gamma * j->gamma);
  j->tau_s = j->J * ddq; /* what the sensor measures, joint side */
  j->dq += dt * ddq;
  j->q += dt * j->dq;
}

int main(void) {
  mrm_jc_config config = {0};
  config.abi_version = MRM_JC_ABI_VERSION;
  config.real_size = sizeof(mrm_jc_real);
  config.type = MRM_JC_NN_ITSMC;
  mrm_jc_nn_itsmc_gains* g = &config.law.nn_itsmc.gains; /* the engineered defaults (docs/controllers.md) */
  g->lambda = 10.0, g->mu = 10.0, g->nu = 3.0, g->alpha1 = 0.5, g->alpha2 = 5.0 / 3.0, g->sigma = 15.0;
  g->k1 = 15.0, g->k2 = 10.0, g->rbf_width = 3.0, g->rbf_centre_min = -2.0, g->rbf_centre_max = 2.0;
  g->p_width = 0.25, g->p_centre_min = 0.0, g->p_centre_max = 1.0, g->xi_f = 250.0, g->xi_p = 1500.0;
  g->xi_gamma = 0.003, g->psi = 100.0, g->rotor_inertia = 3.45e-5, g->gear_ratio = 101.0, g->leakage = 1.0;
  g->w_f_max = 35.0, g->w_p_max = 25.0, g->w_gamma_max = 0.12, g->eps_max = 70.0, g->boundary_layer = 0.01;
  mrm_jc_nn_itsmc_options* o = &config.law.nn_itsmc.options;
  o->observer = o->f_network = o->p_network = o->compensator = o->super_twisting = o->eps_adaptation = 1;
  o->switching = MRM_JC_SWITCHING_SATURATION; /* a boundary layer: no chattering on the drive */
  o->loop_resolution = MRM_JC_LOOP_MANIFOLD;

  static mrm_jc_controller controller; /* the caller's storage: no heap */
  mrm_jc_problem problem;
  if (mrm_jc_init(&controller, &config, &problem) != MRM_JC_OK) {
    fprintf(stderr, "bad config: %s: expected %s\n", problem.gain, problem.expected);
    return 2;
  }

  stand_in_joint joint = {0.05, 3.45e-5, 101.0, 0.0, 0.0, 0.0};
  const double dt = 1e-4; /* 10 kHz */
  double u = 0.0, worst = 0.0;
  for (long k = 0; k <= 50000; ++k) {
    const double t = k * dt;
    mrm_jc_signals in; /* read_sensors() */
    in.t = t;
    in.q = joint.q;
    in.dq = joint.dq;
    in.tau_s = joint.tau_s;
    in.q_ref = 0.5 * sin(t);
    in.dq_ref = 0.5 * cos(t);
    in.ddq_ref = -0.5 * sin(t);
    in.u_prev = u;
    if (k == 0) mrm_jc_reset(&controller, &in);
    if (mrm_jc_update(&controller, &in, dt, &u) != MRM_JC_OK) {
      fprintf(stderr, "controller status not ok at t = %g s\n", t);
      return 1;
    }
    joint_step(&joint, u, t, dt); /* write_command(u): motor-side torque, N m */
    if (t > 1.0 && fabs(joint.q - in.q_ref) > worst) worst = fabs(joint.q - in.q_ref);
  }
  printf("5 s at 10 kHz from C: max |e| after 1 s = %.3e rad\n", worst);
  return worst < 1e-2 ? 0 : 1;
}

/* mrm/controllers/joint_controller.h: one joint module's controller, for firmware written in C
 * and for one joint's controller loaded as a plugin (the second part of this header: the same
 * signals, statuses and problem report, versioned by MRM_JC_PLUGIN_ABI_VERSION).
 *
 * A module's program fills an mrm_jc_config (the law's type, its gains and options: e.g. the
 * initialiser `mrm-ftc export-firmware SCENARIO --joint i --out FILE.h` writes from a scenario's
 * controller block), calls mrm_jc_init() once, mrm_jc_reset() with the signals at t = 0, and
 * mrm_jc_update() every control period. That is all; no file is parsed, nothing is allocated
 * (the caller owns the mrm_jc_controller storage), nothing is printed, and update() takes a
 * bounded time. Every function returns an mrm_jc_status.
 *
 * Precision: the build of the implementation decides the arithmetic. Defining
 * MRM_JC_SINGLE_PRECISION (for both the implementation and its callers) makes mrm_jc_real a
 * float (a Cortex-M4F's single-precision FPU); otherwise it is a double. Gains are double in
 * either case (converted once, in init()). init() refuses a config whose real_size is not
 * sizeof(mrm_jc_real) of the implementation, or whose abi_version is not MRM_JC_ABI_VERSION.
 *
 * Units: SI. Torques: u and u_prev are MOTOR side (N m), tau_s is the JOINT side torque sensor
 * (N m). The laws and their gains: docs/controllers.md; on a microcontroller: docs/embedded.md.
 *
 * The structs use only int32_t, uint32_t, double and mrm_jc_real, in an order that has no padding
 * on the targets in use (x86-64, AArch32 AAPCS), so that a config can travel as bytes between
 * them (the processor-in-the-loop link sends it so).
 */
#ifndef MRM_CONTROLLERS_JOINT_CONTROLLER_H
#define MRM_CONTROLLERS_JOINT_CONTROLLER_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The version of this interface: the structs' layouts and the functions' meaning. Raised on any
 * change a caller built against an older header would misread. */
#define MRM_JC_ABI_VERSION 1

#ifdef MRM_JC_SINGLE_PRECISION
typedef float mrm_jc_real;
#else
typedef double mrm_jc_real;
#endif

/* Statuses. 0..3 are the C++ ControlStatus values (mrm/controllers/joint_controller.hpp). */
typedef int32_t mrm_jc_status;
#define MRM_JC_OK 0             /* done */
#define MRM_JC_INVALID_PERIOD 1 /* update: dt not finite or <= 0; u left unchanged */
#define MRM_JC_NON_FINITE 2     /* update: the law produced NaN/inf; u set to 0 */
#define MRM_JC_FAILED 3         /* (the C++ side's "no command": not returned by this library) */
#define MRM_JC_BAD_GAIN 4       /* init: a gain is not valid; mrm_jc_problem names it */
#define MRM_JC_BAD_CONFIG 5     /* init: abi_version, real_size, type or an option is not known */
#define MRM_JC_NOT_READY 6      /* reset/update before a successful init (or a null pointer) */

/* What one module's controller sees at a control instant (mrm::BasicJointSignals). */
typedef struct mrm_jc_signals {
  mrm_jc_real t;       /* s, the module's own clock */
  mrm_jc_real q;       /* rad, own encoder */
  mrm_jc_real dq;      /* rad/s, own velocity estimate */
  mrm_jc_real tau_s;   /* N m, JOINT side: own torque sensor */
  mrm_jc_real q_ref;   /* rad */
  mrm_jc_real dq_ref;  /* rad/s */
  mrm_jc_real ddq_ref; /* rad/s^2 */
  mrm_jc_real u_prev;  /* N m, MOTOR side: the command this controller issued last period */
} mrm_jc_signals;

/* The laws (docs/controllers.md). */
#define MRM_JC_NN_ITSMC 1
#define MRM_JC_PID_SMC 2
#define MRM_JC_NFTSMC 3
#define MRM_JC_PD_JTF 4

/* Options' words. */
#define MRM_JC_SWITCHING_SIGN 0       /* sgn(s), the paper's Eq. 28 */
#define MRM_JC_SWITCHING_SATURATION 1 /* sat(s / boundary_layer) */
#define MRM_JC_LOOP_MANIFOLD 0        /* nn_itsmc's loop_resolution: manifold (default) */
#define MRM_JC_LOOP_FULL 1

/* Gains, one struct per law, field for field the C++ Gains structs (nn_itsmc.hpp, pid_smc.hpp,
 * nftsmc.hpp, pd_jtf.hpp), in their units. A +inf bound (nn_itsmc's w_*_max, eps_max) is no
 * projection: write INFINITY from <math.h>. */
typedef struct mrm_jc_nn_itsmc_gains {
  double lambda, mu, nu, alpha1, alpha2, sigma, k1, k2;
  double rbf_width, rbf_centre_min, rbf_centre_max;
  double p_width, p_centre_min, p_centre_max;
  double xi_f, xi_p, xi_gamma, psi;
  double rotor_inertia, gear_ratio;
  double leakage, w_f_max, w_p_max, w_gamma_max, eps_max;
  double boundary_layer;
} mrm_jc_nn_itsmc_gains;

typedef struct mrm_jc_nn_itsmc_options {
  /* Ablation switches: 1 on (the default), 0 off. */
  int32_t observer, f_network, p_network, compensator, super_twisting, eps_adaptation;
  int32_t switching;       /* MRM_JC_SWITCHING_* */
  int32_t loop_resolution; /* MRM_JC_LOOP_* */
} mrm_jc_nn_itsmc_options;

/* k_switch in rad/s^2 at the joint (a scenario's motor_torque unit is converted by the exporter). */
typedef struct mrm_jc_pid_smc_gains {
  double kp, ki, kd, k_switch, boundary_layer, rotor_inertia, gear_ratio;
} mrm_jc_pid_smc_gains;

/* k in rad/s^2 at the joint (as pid_smc's k_switch). */
typedef struct mrm_jc_nftsmc_gains {
  double beta, p, q, lambda, alpha, k, boundary_layer, rotor_inertia, gear_ratio;
} mrm_jc_nftsmc_gains;

typedef struct mrm_jc_pd_jtf_gains {
  double kp, kd, rotor_inertia, gear_ratio;
} mrm_jc_pd_jtf_gains;

/* One module's controller: which law, its gains and options. */
typedef struct mrm_jc_config {
  uint32_t abi_version; /* MRM_JC_ABI_VERSION */
  uint32_t real_size;   /* sizeof(mrm_jc_real) the caller was built with */
  int32_t type;         /* MRM_JC_NN_ITSMC, ... */
  int32_t switching;    /* pid_smc and nftsmc: MRM_JC_SWITCHING_* (nn_itsmc: in its options; pd_jtf: 0) */
  union {
    struct {
      mrm_jc_nn_itsmc_gains gains;
      mrm_jc_nn_itsmc_options options;
    } nn_itsmc;
    mrm_jc_pid_smc_gains pid_smc;
    mrm_jc_nftsmc_gains nftsmc;
    mrm_jc_pd_jtf_gains pd_jtf;
  } law;
} mrm_jc_config;

/* What init() found wrong (MRM_JC_BAD_GAIN, MRM_JC_BAD_CONFIG): the gain or field to blame, what
 * was expected, and for a relation between two gains the second one (else ""). String literals
 * of the library; never NULL after init() returned. */
typedef struct mrm_jc_problem {
  const char* gain;
  const char* expected;
  const char* other;
} mrm_jc_problem;

/* The controller's state, owned by the caller (a static or a stack variable; no heap). Opaque:
 * only this library reads or writes it. 1 KiB holds every law in double with room to spare,
 * aligned to 16 bytes for the fixed-size vectors of the laws' state (the implementation checks
 * both at compile time). */
#define MRM_JC_STORAGE_BYTES 1024
#if defined(__cplusplus)
#define MRM_JC_ALIGN16 alignas(16)
#elif defined(__STDC_VERSION__) && __STDC_VERSION__ >= 201112L
#define MRM_JC_ALIGN16 _Alignas(16)
#else
#define MRM_JC_ALIGN16 __attribute__((aligned(16))) /* C99 with GCC or Clang */
#endif
typedef struct mrm_jc_controller {
  MRM_JC_ALIGN16 unsigned char bytes[MRM_JC_STORAGE_BYTES];
} mrm_jc_controller;

/* Validates `config` and sets the controller up (states at zero). On MRM_JC_BAD_GAIN or
 * MRM_JC_BAD_CONFIG the controller is not ready and *problem (when problem != NULL) says why. */
mrm_jc_status mrm_jc_init(mrm_jc_controller* controller, const mrm_jc_config* config, mrm_jc_problem* problem);

/* Once before the first update, with the signals at t = 0 (u_prev = 0). */
mrm_jc_status mrm_jc_reset(mrm_jc_controller* controller, const mrm_jc_signals* initial);

/* One control period of dt seconds: *u becomes the MOTOR-side torque command (N m). */
mrm_jc_status mrm_jc_update(mrm_jc_controller* controller, const mrm_jc_signals* in, mrm_jc_real dt, mrm_jc_real* u);

/* ---------------------------------------------------------------------------------------------
 * Plugins: one joint's controller in a shared library (docs/benchmark.md, "The plugin ABI").
 *
 * A scenario names it as `controller: {type: plugin, library: path/to/libmine.so, name: mine,
 * gains: {...}}`. The library exports, with C linkage, the five functions declared below
 * (mrm_jc_plugin_describe, _create, _reset, _update, _destroy); the loader (mrm-ftc, the Python
 * module) refuses a library that lacks one, whose describe() is NULL, whose abi_version is not
 * MRM_JC_PLUGIN_ABI_VERSION or whose real_size is not 8 (plugins compute in double: do not define
 * MRM_JC_SINGLE_PRECISION for them), or whose gain schema is malformed.
 *
 * The host reads the gains a scenario gives against the schema (unknown names, lists of the wrong
 * length and values outside [min, max] are the scenario's errors at their file, line and key),
 * then calls create() once per joint module with that module's gains in the schema's order and its
 * nominal data; create() may refuse them (MRM_JC_BAD_GAIN with *problem naming the gain), which is
 * reported at the gain's entry in the same way. reset() and update() then follow the contract of
 * mrm_jc_reset()/mrm_jc_update() above: the signals are exactly those of mrm_jc_signals (the
 * module's own; never the applied torque, the fault or another joint's), u is the MOTOR-side
 * command in N m, and update() must not allocate, lock, print or block (the host's real-time tests
 * count it). A non-finite u, or MRM_JC_NON_FINITE, ends the episode as diverged (the
 * controller produced a non-finite command); MRM_JC_FAILED ends it as "gave no command".
 *
 * Several states of one library run at once on different threads (one per joint of each episode a
 * campaign's workers run): keep all mutable state in the state create() returns. The host never
 * unloads a plugin library. Raised on any change a plugin built against an older header would
 * misread: */
#define MRM_JC_PLUGIN_ABI_VERSION 1

/* One gain of the plugin's schema, per joint; values outside [min, max] are refused by the host
 * (use -INFINITY / INFINITY from <math.h> for no bound). */
typedef struct mrm_jc_gain_schema {
  const char* name; /* lower case, digits and '_' (a scenario key) */
  const char* unit; /* for messages and docs; "" when dimensionless */
  double default_value;
  double min;
  double max;
} mrm_jc_gain_schema;

/* What the plugin declares about itself: static data of the library. */
typedef struct mrm_jc_plugin_info {
  uint32_t abi_version; /* MRM_JC_PLUGIN_ABI_VERSION */
  uint32_t real_size;   /* sizeof(mrm_jc_real): 8 */
  const char* name;     /* the controller's own name (recorded in outputs' provenance) */
  int32_t gain_count;   /* 0 ... 256 */
  const mrm_jc_gain_schema* gains;
} mrm_jc_plugin_info;

/* What a module's controller may know of its own module: nominal values, as configured. */
typedef struct mrm_jc_module {
  int32_t joint;           /* 0-based index of the module in the arm */
  int32_t dof;             /* the arm's number of modules */
  double rotor_inertia;    /* kg m^2, motor side, nominal */
  double gear_ratio;       /* motor turns per joint turn */
  double rated_torque_min; /* N m, MOTOR side, rated (nominal) limits */
  double rated_torque_max; /* N m, MOTOR side */
  double control_period;   /* s */
} mrm_jc_module;

#if defined(_WIN32)
#define MRM_JC_PLUGIN_EXPORT __declspec(dllexport)
#elif defined(__GNUC__)
#define MRM_JC_PLUGIN_EXPORT __attribute__((visibility("default")))
#else
#define MRM_JC_PLUGIN_EXPORT
#endif

/* Implemented by the plugin, looked up by the host (declared here for the plugin's compiler). */
MRM_JC_PLUGIN_EXPORT const mrm_jc_plugin_info* mrm_jc_plugin_describe(void);
/* gains: gain_count values in the schema's order, each within its [min, max]. On MRM_JC_OK *state
 * is the plugin's own (non-NULL); on MRM_JC_BAD_GAIN *problem names the gain (string literals). */
MRM_JC_PLUGIN_EXPORT mrm_jc_status mrm_jc_plugin_create(const double* gains, const mrm_jc_module* module, void** state,
                                                        mrm_jc_problem* problem);
MRM_JC_PLUGIN_EXPORT mrm_jc_status mrm_jc_plugin_reset(void* state, const mrm_jc_signals* initial);
MRM_JC_PLUGIN_EXPORT mrm_jc_status mrm_jc_plugin_update(void* state, const mrm_jc_signals* in, mrm_jc_real dt,
                                                        mrm_jc_real* u);
MRM_JC_PLUGIN_EXPORT void mrm_jc_plugin_destroy(void* state);

#ifdef __cplusplus
}
#endif

#endif /* MRM_CONTROLLERS_JOINT_CONTROLLER_H */

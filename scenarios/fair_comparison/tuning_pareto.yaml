# The fair comparison's two-objective tuning (docs/fair_comparison.md, "Tracking and smoothness
# together"; the file format: docs/tuning.md): tuning.yaml's classes, budget, seed and ranges, but
# NSGA-II on (total RMSE, total variation of u per second) and each front's points run held out.
# Every controller gets the same budget of objective evaluations, the same algorithm and the same
# training episodes: 3 per fault class, drawn by the training campaigns; the verdict comes from the
# held-out campaigns (the same distributions, another seed), which the tuner never sees.
# The search ranges and why: docs/fair_comparison.md "Why these ranges" (widened where the first
# run's tuned gains sat at a bound; the bounds that remain are the laws' own or the loop's).
training:
  no_fault: training_no_fault.yaml
  loss_of_effectiveness: training_loss_of_effectiveness.yaml
  additive: training_additive.yaml
held_out:
  no_fault: held_out_no_fault.yaml
  loss_of_effectiveness: held_out_loss_of_effectiveness.yaml
  additive: held_out_additive.yaml
budget: 1000                      # objective evaluations per controller, the same for all (issue 10: at least 1,000)
seed: 2026
algorithm: { name: nsga2, population: 20 }
objective: { form: pareto, rmse_cap: 100, tv_cap: 1.0e6 }
held_out_front: 12                # points of each front run on the held-out episodes, spread along it
controllers:
  - type: pid_smc                 # kd stays 10 (the paper's): only kp/kd and ki/kd shape the surface
    tune:
      kp: { range: [1, 1.0e5], scale: log }         # 1/s; top: kp/kd = 1/dt (below)
      ki: { range: [0.1, 1.0e7], scale: log }       # 1/s^2; top: sqrt(ki/kd) = 0.1/dt
      k_switch: { range: [1, 10000], scale: log }   # rad/s^2
  - type: nftsmc                  # p/q stays 5/3 (the paper's)
    tune:
      beta: { range: [1, 10000], scale: log }       # (rad/s)^(p/q) / rad
      alpha: { range: [1.0e-5, 100], scale: log }   # rad^(lambda-1)
      lambda: { range: [1, 3] }                     # exponent of e
      k: { range: [1, 10000], scale: log }          # rad/s^2
  - type: nn_itsmc                # the nn-params ranges (docs/controllers.md), some widened; [default]
    tune:
      lambda: { range: [2, 50], scale: log }        # [10] 1/s
      mu: { range: [1, 1.0e4], scale: log }         # [10]
      nu: { range: [1.0e-4, 30], scale: log }       # [3] bottom: the nu sig^a2 term is off
      alpha1: { range: [0.3, 3] }                   # [0.5] < 1 terminal; top: the paper's 3; below ~0.3 the discrete chatter band (mu dt/2)^(1/(1-a1)) grows
      alpha2: { range: [1.01, 1.99] }               # [5/3] the law's 1 < alpha2 < 2
      sigma: { range: [3, 1000], scale: log }       # [15] 1/s, observer bandwidth (top: sigma dt = 0.1)
      k1: { range: [1, 1.0e4], scale: log }         # [15]
      k2: { range: [1, 300], scale: log }           # [10]
      rbf_width: { range: [0.5, 6], scale: log }    # [3] F and Gamma networks
      p_width: { range: [0.005, 1], scale: log }    # [0.25] rad/s
      p_centre_max: { range: [0.1, 30], scale: log }# [1] rad/s
      xi_f: { range: [1, 1.0e6], scale: log }       # [250]
      xi_p: { range: [10, 1e4], scale: log }        # [1500]
      xi_gamma: { range: [1e-7, 0.1], scale: log }  # [0.003] bottom: the Gamma network's adaptation is off
      psi: { range: [1, 1000], scale: log }         # [100]
      leakage: { range: [0.01, 1000], scale: log }  # [1] 1/s; top: leakage dt = 0.1
      w_f_max: { range: [5, 140], scale: log }      # [35] rad/s^2 per weight
      w_p_max: { range: [2, 60], scale: log }       # [25] rad/s^2 per weight
      w_gamma_max: { range: [0.01, 0.5], scale: log }# [0.12] N m per weight
      eps_max: { range: [5, 140], scale: log }      # [70] rad/s^2

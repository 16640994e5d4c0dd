# The measurements behind docs/controllers.md's design decisions and engineered defaults: the
# paper's no-fault scenario run with nn_itsmc's paper values, its defaults and one default changed
# at a time, the ablations of the paper's controller, and the baselines with sign and saturation
# switching, and docs/reproduction.md's switching-gain sensitivity. `mrm-ftc reproduce --study scenarios/design/controller_decisions.yaml --out DIR` runs
# it; scripts/doc_numbers.py writes docs/controllers.md's tables from DIR (docs/figures/sources.yaml,
# group `controllers`). Runs go to DIR/no_fault/NAME/.
controllers:
  # nn_itsmc: the paper's literal values and the engineered defaults
  - { type: nn_itsmc, preset: paper, name: nn_itsmc_paper, title: "nn_itsmc, paper" }
  - { type: nn_itsmc, title: "nn_itsmc, default" }
  # (a) alpha1, the other defaults held (the default is 1/2)
  - { type: nn_itsmc, name: alpha1_3, gains: { alpha1: 3 }, title: "alpha1 = 3" }
  - { type: nn_itsmc, name: alpha1_1, gains: { alpha1: 1 }, title: "alpha1 = 1" }
  - { type: nn_itsmc, name: alpha1_2_3, gains: { alpha1: 0.6666666666666666 }, title: "alpha1 = 2/3" }
  # (a) the other resolution of the algebraic loop, on the paper's values
  - { type: nn_itsmc, preset: paper, name: paper_full, options: { loop_resolution: full }, title: "nn_itsmc, paper, loop_resolution: full" }
  # (b) the F network
  - { type: nn_itsmc, name: f_off, options: { f_network: false }, title: "F network off" }
  - { type: nn_itsmc, preset: paper, name: paper_f_off, options: { f_network: false }, title: "nn_itsmc, paper, F network off" }
  - { type: nn_itsmc, name: xi_f_2500, gains: { xi_f: 2500 }, title: "xi_f = 2500" }
  # (c) the p network's layout: the paper's (with its xi_p), and the default layout without the xi_p scaling
  - name: p_paper_layout
    type: nn_itsmc
    gains: { p_width: 3, p_centre_min: -2, p_centre_max: 2, xi_p: 500 }
    title: "p network: the paper's layout, xi_p = 500"
  - { type: nn_itsmc, name: p_unscaled, gains: { xi_p: 500 }, title: "p network: default layout, xi_p = 500" }
  # (d) leakage, the other defaults held (the default is 1 1/s)
  - { type: nn_itsmc, name: leakage_0, gains: { leakage: 0 }, title: "leakage = 0" }
  - { type: nn_itsmc, name: leakage_0_3, gains: { leakage: 0.3 }, title: "leakage = 0.3 1/s" }
  - { type: nn_itsmc, name: leakage_3, gains: { leakage: 3 }, title: "leakage = 3 1/s" }
  # Observation 4: the paper's controller with one part changed or removed
  - { type: nn_itsmc, preset: paper, name: paper_saturation, options: { switching: saturation }, title: "nn_itsmc, paper, switching: saturation" }
  - { type: nn_itsmc, preset: paper, name: paper_p_off, options: { p_network: false }, title: "nn_itsmc, paper, p_network: false" }
  - name: paper_p_eps_off
    type: nn_itsmc
    preset: paper
    options: { p_network: false, eps_adaptation: false }
    title: "nn_itsmc, paper, p_network and eps_adaptation false"
  - { type: pd_jtf, title: pd_jtf }
  - { type: computed_torque, title: computed_torque }
  # the baselines: the paper's k = 20 rad/s^2, the defaults (117 rad/s^2) with sign and with saturation switching
  - { type: pid_smc, preset: paper, name: pid_smc_paper, title: "pid_smc, paper (k = 20 rad/s^2)" }
  - { type: nftsmc, preset: paper, name: nftsmc_paper, title: "nftsmc, paper (k = 20 rad/s^2)" }
  - { type: pid_smc, title: "pid_smc, default (117 rad/s^2, sign)" }
  - { type: pid_smc, name: pid_smc_saturation, options: { switching: saturation }, title: "pid_smc, 117 rad/s^2, saturation" }
  - { type: nftsmc, title: "nftsmc, default (117 rad/s^2, sign)" }
  - { type: nftsmc, name: nftsmc_saturation, options: { switching: saturation }, title: "nftsmc, 117 rad/s^2, saturation" }
  # docs/reproduction.md's switching-gain sensitivity: the gains of scenarios/sensitivity_{pid_smc,nftsmc}_k150.yaml
  - { type: pid_smc, name: pid_smc_k150, gains: { k_switch: 150 }, title: "pid_smc, k_switch = 150 rad/s^2" }
  - { type: nftsmc, name: nftsmc_k150, gains: { k: 150 }, title: "nftsmc, k = 150 rad/s^2" }
tables:
  - { name: decisions_rmse, title: "RMSE on the paper's no-fault scenario (rad)" }
scenarios:
  - { name: no_fault, file: ../paper_no_fault.yaml, title: no fault, table: decisions_rmse }

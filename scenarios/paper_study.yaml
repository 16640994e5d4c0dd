# The paper's simulation study (Section 5): what `mrm-ftc reproduce` runs, tables and draws
# (docs/reproduction.md; the format: docs/file_formats.md "Study file"). Each scenario runs once
# with each controller entry (its preset, gains and options); scenario files are relative to this
# file. All scenarios of a study are on robots with the same number of joints.
controllers:                                 # the tables' rows, in this order: per controller the
                                             # paper's literal gains, the other reading of its
                                             # unit-less k = 20 (N m, motor side), and the default
  - { type: pid_smc, preset: paper, name: pid_smc_paper, title: "PID-SMC, paper (k = 20 rad/s^2)" }
  - name: pid_smc_paper_Nm
    type: pid_smc
    preset: paper
    options: { switching_gain_unit: motor_torque }
    title: "PID-SMC, paper, k = 20 N m (motor side)"
  - { type: pid_smc, title: "PID-SMC, default (k = 117 rad/s^2)" }
  - { type: nftsmc, preset: paper, name: nftsmc_paper, title: "NFTSMC, paper (k = 20 rad/s^2)" }
  - name: nftsmc_paper_Nm
    type: nftsmc
    preset: paper
    options: { switching_gain_unit: motor_torque }
    title: "NFTSMC, paper, k = 20 N m (motor side)"
  - { type: nftsmc, title: "NFTSMC, default (k = 117 rad/s^2)" }
  - { type: nn_itsmc, preset: paper, name: nn_itsmc_paper, title: "Proposed, paper" }
  - { type: nn_itsmc, title: "Proposed, default" }
tables:                                      # each writes NAME.csv and NAME.md
  - { name: table1, title: "Table 1: RMSE of each control method (rad)" }
  - name: sensitivity_disturbance_side
    title: "Sensitivity: the paper's disturbances read on the joint side (RMSE, rad)"
scenarios:                                   # runs in DIR/NAME/CONTROLLER; `published`: the column compared with
  - { name: no_fault, file: paper_no_fault.yaml, title: no fault, table: table1, published: no_fault }
  - { name: fault, file: paper_fault.yaml, title: "fault (Eq. 2 as written)", table: table1, published: fault }
  - name: fault_physical
    file: paper_fault_physical.yaml
    title: "fault, physical reading (35% loss, limits +-0.3 N m)"
    table: table1
  - name: no_fault_joint_side
    file: paper_no_fault_joint_side.yaml
    title: no fault, disturbance read on the joint side
    table: sensitivity_disturbance_side
    published: no_fault
  - name: fault_joint_side
    file: paper_fault_joint_side.yaml
    title: fault, disturbance read on the joint side
    table: sensitivity_disturbance_side
    published: fault
published:                                   # the paper's Table 1: RMSE (rad), joints 1-3
  no_fault:
    pid_smc: [0.0031, 0.0023, 0.0026]
    nftsmc: [0.0015, 0.0011, 0.0012]
    nn_itsmc: [0.00011, 0.000054, 0.000081]
  fault:
    pid_smc: [0.0286, 0.3072, 0.0028]
    nftsmc: [0.0138, 0.2997, 0.0013]
    nn_itsmc: [0.00073, 0.00055, 0.000081]
figures:                                     # drawn by scripts/plot_figures.py (PNG and SVG)
  - name: fig2_disturbance_estimate
    kind: observer
    scenario: no_fault
    controller: nn_itsmc
    title: "Fig. 2: disturbance and its estimate (no fault). The observer estimates the lumped\nuncertainty (disturbance, unlearned friction and coupling, saturation not yet in Gamma_hat, the torque\nsensor's one-period lag, minus the switching term of Eq. 17), not the disturbance alone"
  - { name: fig3_tracking_no_fault, kind: tracking, scenario: no_fault, title: "Fig. 3: tracking without fault", controllers: [pid_smc, nftsmc, nn_itsmc] }
  - { name: fig4_errors_no_fault, kind: errors, scenario: no_fault, title: "Fig. 4: tracking errors without fault", controllers: [pid_smc, nftsmc, nn_itsmc] }
  - { name: fig5_inputs_no_fault, kind: inputs, scenario: no_fault, title: "Fig. 5: control inputs without fault", controllers: [pid_smc, nftsmc, nn_itsmc] }
  - name: fig4_errors_no_fault_joint_side
    kind: errors
    controllers: [pid_smc, nftsmc, nn_itsmc]
    scenario: no_fault_joint_side
    title: "Fig. 4 (sensitivity): errors without fault, disturbance on the joint side"
  - { name: fig6_errors_fault, kind: errors, scenario: fault, title: "Fig. 6: tracking errors with fault (fault)", controllers: [pid_smc, nftsmc, nn_itsmc] }
  - { name: fig7_inputs_fault, kind: inputs, scenario: fault, title: "Fig. 7: control inputs with fault (fault)", controllers: [pid_smc, nftsmc, nn_itsmc] }
  - name: fig6_errors_fault_physical
    kind: errors
    controllers: [pid_smc, nftsmc, nn_itsmc]
    scenario: fault_physical
    title: "Fig. 6: tracking errors with fault (fault_physical)"
  - name: fig7_inputs_fault_physical
    kind: inputs
    controllers: [pid_smc, nftsmc, nn_itsmc]
    scenario: fault_physical
    title: "Fig. 7: control inputs with fault (fault_physical)"
  - name: fig6_errors_fault_joint_side
    kind: errors
    controllers: [pid_smc, nftsmc, nn_itsmc]
    scenario: fault_joint_side
    title: "Fig. 6: tracking errors with fault (fault_joint_side)"
  - name: fig7_inputs_fault_joint_side
    kind: inputs
    controllers: [pid_smc, nftsmc, nn_itsmc]
    scenario: fault_joint_side
    title: "Fig. 7: control inputs with fault (fault_joint_side)"

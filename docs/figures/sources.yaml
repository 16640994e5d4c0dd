# Where every figure under docs/figures/ and every generated number of the docs comes from: the
# command that makes it and the file of that command's output it is a copy of, or (`numbers`) the
# fragments of a doc that scripts/doc_numbers.py writes from that output ({mrm_ftc}: the mrm-ftc
# binary, {out}: a new output directory, {python}: the Python running the check; commands run in
# the source directory). `scripts/doc_figures.py update GROUP...` reruns a group's
# command and copies its figures here; `scripts/doc_figures.py check` (ctest `doc_figures`, so CI)
# fails when a doc shows an image that is not listed here or not committed, and reruns the groups
# marked `ci: true` and fails unless they give the committed bytes.
groups:
  reproduce:  # the paper's study, docs/reproduction.md
    command: "{mrm_ftc} reproduce --out {out}"
    ci: true  # 40 runs of 20 s at 10 kHz and 11 figures: about 1-2 min on 2 cores
    figures:
      fig2_disturbance_estimate.png: fig2_disturbance_estimate.png
      fig3_tracking_no_fault.png: fig3_tracking_no_fault.png
      fig4_errors_no_fault.png: fig4_errors_no_fault.png
      fig5_inputs_no_fault.png: fig5_inputs_no_fault.png
      fig6_errors_fault.png: fig6_errors_fault.png
      fig7_inputs_fault.png: fig7_inputs_fault.png
      fig6_errors_fault_physical.png: fig6_errors_fault_physical.png
      fig7_inputs_fault_physical.png: fig7_inputs_fault_physical.png
      fig4_errors_no_fault_joint_side.png: fig4_errors_no_fault_joint_side.png
    numbers:
      controllers_paper_vs_default: docs/controllers.md  # nn_itsmc_paper against nn_itsmc on each scenario
      reproduction_table1: docs/reproduction.md
      reproduction_joint_side: docs/reproduction.md
      reproduction_saturation: docs/reproduction.md
      reproduction_observer: docs/reproduction.md
      reproduction_claims: docs/reproduction.md
  campaign:  # the worked example of docs/campaigns.md
    command: "{mrm_ftc} campaign tests/fixtures/campaigns/fault_robustness.yaml --out {out} --workers 2"
    ci: true  # 40 episodes x 3 controllers of 2 s and 8 figures: about 1 min on 2 cores
    numbers:
      campaign_example: docs/campaigns.md
    figures:
      campaign_rmse_total_cdf.png: figures/rmse_total_cdf.png
      campaign_rmse_per_joint.png: figures/rmse_per_joint.png
      campaign_param_faults_0_fraction.png: figures/param_faults_0_fraction.png
  arms:  # docs/arms.md: UR5 and Panda, 4 scenarios x 3 controllers, and nn_itsmc with saturation switching
    command: "{python} scripts/doc_numbers.py arms {mrm_ftc} {out}"
    ci: true  # 14 runs of 10 s at 10 kHz on 6 and 7 joints
    numbers:
      arms_table_ur5_fault: docs/arms.md
      arms_table_panda_fault: docs/arms.md
      arms_table_ur5_fault_small_disturbance: docs/arms.md
      arms_table_panda_fault_small_disturbance: docs/arms.md
      arms_findings: docs/arms.md
  controllers:  # docs/controllers.md: the design decisions and engineered defaults of nn_itsmc, the baselines' switching
    command: "{mrm_ftc} reproduce --study scenarios/design/controller_decisions.yaml --out {out} --jobs 2"
    ci: true  # 27 runs of 20 s at 10 kHz on mrm3 and reading their trajectories: about 1 min on 2 busy cores
    numbers:
      controllers_loop_resolution: docs/controllers.md
      controllers_alpha1: docs/controllers.md
      controllers_f_network: docs/controllers.md
      controllers_p_network: docs/controllers.md
      controllers_windup: docs/controllers.md
      controllers_leakage: docs/controllers.md
      controllers_observation4: docs/controllers.md
      controllers_switching: docs/controllers.md
      reproduction_k150: docs/reproduction.md
  fair_comparison:  # docs/fair_comparison.md, written by the same command from the same run
    command: "MRM_FTC={mrm_ftc} scripts/fair_comparison.sh {out}"
    ci: false  # the full-budget tunings (one objective, then two): about 30 min on 2 idle cores
    docs: [docs/fair_comparison.md]  # written whole by the command, sealed (scripts/doc_seal.py)
    figures:
      fair_comparison/convergence.png: figures/convergence.png
      fair_comparison/rmse_total_cdf_no_fault.png: held_out/no_fault/figures/rmse_total_cdf.png
      fair_comparison/rmse_total_cdf_loss_of_effectiveness.png: held_out/loss_of_effectiveness/figures/rmse_total_cdf.png
      fair_comparison/rmse_total_cdf_additive.png: held_out/additive/figures/rmse_total_cdf.png
      # the two-objective run goes to {out}_pareto (scripts/fair_comparison.sh)
      fair_comparison/fronts_held_out.png: ../fair_comparison_pareto/figures/fronts_held_out.png
      # the scans beyond the bounds go to {out}_bounds (scripts/bound_scan.py)
      fair_comparison/bound_scan.png: ../fair_comparison_bounds/bound_scan.png
  contact:  # docs/arms.md "Contact on the MuJoCo plant": the UR5 on MuJoCo, payload released and table met
    command: "{mrm_ftc} reproduce --study scenarios/contact/contact_study.yaml --out {out}"
    ci: false  # 6 runs of 8-10 s at 10 kHz on MuJoCo with contacts: about 1-2 min on 2 busy cores
    numbers:
      contact_rmse: docs/arms.md
    figures:
      contact_payload_errors.png: contact_payload_errors.png
      contact_payload_inputs.png: contact_payload_inputs.png
      contact_table_errors.png: contact_table_errors.png
      contact_table_inputs.png: contact_table_inputs.png
  mujoco_agreement:  # docs/model.md "Agreement": tests/mujoco/test_mujoco_plant's report lines
    command: "{python} scripts/doc_numbers.py mujoco_agreement {mrm_ftc} {out}"
    ci: true  # 20 runs of 1 s at 10 kHz on 3 joints: about 2 s
    numbers:
      mujoco_agreement: docs/model.md
  benchmark:  # docs/benchmark.md "The shipped controllers' scorecards": nn_itsmc on the standard suite
    command: "{mrm_ftc} benchmark --controller nn_itsmc --suite standard --out {out} --workers 2"
    ci: false  # 264 runs of 2 s on 3, 6 and 7 joints: about 1-2 min on 2 shared cores; the rows it reads are checked by benchmark_reference_ci (ci suite)
    numbers:
      benchmark_scorecards: docs/benchmark.md
    figures:
      benchmark_loss_of_effectiveness.png: figures/loss_of_effectiveness.png
  embedded:  # docs/embedded.md, written whole by the command from one run (QEMU, both targets)
    command: "MRM_FTC={mrm_ftc} scripts/embedded_figures.sh {out}"
    ci: false  # 16 replays of 20 s traces and 9 PIL runs in QEMU; CI runs it with --short (tests/firmware/figures_check.sh) and compares the page's firmware digests with the build's (doc_figures)
    docs: [docs/embedded.md]  # sealed (scripts/doc_seal.py)

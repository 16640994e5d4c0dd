# What only the MuJoCo plant has: contact. The UR5 on MuJoCo releasing a 2 kg payload mid-run,
# and driving its end effector into a table, each with the paper's controller and the two
# baselines (default gains). `mrm-ftc reproduce --study scenarios/contact/contact_study.yaml
# --out DIR` runs it; scripts/mujoco_contact.sh also draws the figures (docs/arms.md).
controllers:
  - { type: pid_smc, title: "PID-SMC, default" }
  - { type: nftsmc, title: "NFTSMC, default" }
  - { type: nn_itsmc, title: "Proposed, default" }
tables:
  - { name: contact_rmse, title: "Contact on the MuJoCo plant: RMSE of each control method (rad)" }
scenarios:
  - { name: payload_release, file: ur5_payload_release.yaml, title: "UR5, 2 kg payload released at 5 s", table: contact_rmse }
  - { name: table_contact, file: ur5_table_contact.yaml, title: "UR5, end effector driven into a table", table: contact_rmse }
figures:
  - { name: contact_payload_errors, kind: errors, scenario: payload_release, title: "UR5 on MuJoCo: tracking errors, 2 kg payload released at t = 5 s", controllers: [pid_smc, nftsmc, nn_itsmc] }
  - { name: contact_payload_inputs, kind: inputs, scenario: payload_release, title: "UR5 on MuJoCo: commands, 2 kg payload released at t = 5 s", controllers: [pid_smc, nftsmc, nn_itsmc] }
  - { name: contact_table_errors, kind: errors, scenario: table_contact, title: "UR5 on MuJoCo: tracking errors, end effector meets a table (z = 0.05 m)", controllers: [pid_smc, nftsmc, nn_itsmc] }
  - { name: contact_table_inputs, kind: inputs, scenario: table_contact, title: "UR5 on MuJoCo: commands, end effector meets a table", controllers: [pid_smc, nftsmc, nn_itsmc] }

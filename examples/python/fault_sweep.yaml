# A fault sweep (docs/campaigns.md): joint 2 loses a fraction rho of its torque from t = 1 s,
# rho swept over five values, each point run with the three controllers (paired). Run by
# fault_sweep_pandas.py through mrm_ftc.campaign, or by `mrm-ftc campaign` for the statistics.
base: fault_sweep_base.yaml
controllers: [pid_smc, nftsmc, nn_itsmc]
episodes: 1              # per grid point: nothing is drawn, so one is enough
seed: 1
grid:
  faults[0].fraction: [0.0, 0.2, 0.4, 0.6, 0.8]

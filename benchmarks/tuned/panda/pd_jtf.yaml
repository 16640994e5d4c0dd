# mrm-ftc tune benchmarks/tuning/panda.yaml: pd_jtf, evaluation 36 of 40 (cmaes), objective 0.008553830083797568 over 4 training episodes (0 diverged)
controller:
  type: pd_jtf
  preset: default
  gains:
    kp: 100000
    kd: 207.30111460080303

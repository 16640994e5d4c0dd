# mrm-ftc tune benchmarks/tuning/ur5.yaml: pd_jtf, evaluation 12 of 40 (cmaes), objective 0.007383655395812439 over 4 training episodes (0 diverged)
controller:
  type: pd_jtf
  preset: default
  gains:
    kp: 100000
    kd: 1000

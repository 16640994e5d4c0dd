# mrm-ftc tune benchmarks/tuning/mrm3.yaml: pd_jtf, evaluation 39 of 40 (cmaes), objective 0.005493083032969736 over 4 training episodes (0 diverged)
controller:
  type: pd_jtf
  preset: default
  gains:
    kp: 100000
    kd: 146.91602404759772

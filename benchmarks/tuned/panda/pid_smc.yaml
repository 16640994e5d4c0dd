# mrm-ftc tune benchmarks/tuning/panda.yaml: pid_smc, evaluation 1 of 40 (cmaes), objective 0.008984608210807755 over 4 training episodes (0 diverged)
controller:
  type: pid_smc
  preset: default
  gains:
    kp: 4715.438281990083
    ki: 708912.7038419312
    k_switch: 8.18873946898913

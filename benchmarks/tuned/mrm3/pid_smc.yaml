# mrm-ftc tune benchmarks/tuning/mrm3.yaml: pid_smc, evaluation 34 of 40 (cmaes), objective 0.005131590464447958 over 4 training episodes (0 diverged)
controller:
  type: pid_smc
  preset: default
  gains:
    kp: 3211.2450058951035
    ki: 2226844.609429687
    k_switch: 1.8172021588874487

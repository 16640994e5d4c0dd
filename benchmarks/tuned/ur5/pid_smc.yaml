# mrm-ftc tune benchmarks/tuning/ur5.yaml: pid_smc, evaluation 14 of 40 (cmaes), objective 0.00499548589625807 over 4 training episodes (0 diverged)
controller:
  type: pid_smc
  preset: default
  gains:
    kp: 14891.274317962638
    ki: 2191906.402160239
    k_switch: 4.922578865517846

# mrm-ftc tune benchmarks/tuning/mrm3.yaml: nn_itsmc, evaluation 14 of 40 (cmaes), objective 0.0005311210007633469 over 4 training episodes (0 diverged)
controller:
  type: nn_itsmc
  preset: default
  gains:
    lambda: 2
    mu: 6.704388474458762
    nu: 0.015225785021000708
    alpha1: 0.7364706328773516
    alpha2: 1.9
    sigma: 1000
    k1: 17.543305879474403
    k2: 300

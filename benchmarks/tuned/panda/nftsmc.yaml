# mrm-ftc tune benchmarks/tuning/panda.yaml: nftsmc, evaluation 21 of 40 (cmaes), objective 0.020650538880132588 over 4 training episodes (0 diverged)
controller:
  type: nftsmc
  preset: default
  gains:
    beta: 73.86867015225158
    alpha: 0.003333482416140031
    lambda: 1.6054788168775138
    k: 27.932997726449955

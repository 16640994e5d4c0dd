# mrm-ftc tune benchmarks/tuning/mrm3.yaml: nftsmc, evaluation 13 of 40 (cmaes), objective 0.023582022064460317 over 4 training episodes (0 diverged)
controller:
  type: nftsmc
  preset: default
  gains:
    beta: 433.993737710631
    alpha: 0.3038332304647258
    lambda: 1.3937192176026543
    k: 13.32182514486226

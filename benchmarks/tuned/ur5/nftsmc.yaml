# mrm-ftc tune benchmarks/tuning/ur5.yaml: nftsmc, evaluation 39 of 40 (cmaes), objective 0.02988616888168666 over 4 training episodes (0 diverged)
controller:
  type: nftsmc
  preset: default
  gains:
    beta: 10.272168066558354
    alpha: 0.0008531216385002485
    lambda: 1.435477487898293
    k: 5.50407655449339

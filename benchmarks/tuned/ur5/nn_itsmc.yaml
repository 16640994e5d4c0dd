# mrm-ftc tune benchmarks/tuning/ur5.yaml: nn_itsmc, evaluation 14 of 40 (cmaes), objective 0.0009164639463891653 over 4 training episodes (0 diverged)
controller:
  type: nn_itsmc
  preset: default
  gains:
    lambda: 5.961009552109164
    mu: 1
    nu: 0.06979154552143078
    alpha1: 0.6226001233080085
    alpha2: 1.581819984845774
    sigma: 1000
    k1: 45.12916425676502
    k2: 17.941817832271376

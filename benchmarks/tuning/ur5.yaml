# The benchmark's tuning on ur5 (docs/benchmark.md, "Tuned reference controllers"): every shipped law
# gets the same small budget of objective evaluations on training episodes of two fault classes
# (other seeds than the suite's). scripts/benchmark_tune.sh runs it and writes the tuned gains to
# benchmarks/tuned/ur5.yaml. The ranges are those of scenarios/fair_comparison/tuning.yaml.
training:
  additive: training/additive_ur5.yaml
  loss_of_effectiveness: training/loss_of_effectiveness_ur5.yaml
budget: 40                        # objective evaluations per controller: small (a few minutes in all)
seed: 2027
algorithm: { name: cmaes, population: 10 }
objective: { form: single, chattering_weight: 1.0e-6, rmse_cap: 100 }
controllers:
  - type: nn_itsmc
    tune:
      lambda: { range: [2, 50], scale: log }        # 1/s
      mu: { range: [1, 1.0e4], scale: log }
      nu: { range: [0.01, 30], scale: log }
      alpha1: { range: [0.3, 1.2] }
      alpha2: { range: [1.01, 1.9] }
      sigma: { range: [3, 1000], scale: log }       # 1/s
      k1: { range: [1, 1.0e4], scale: log }
      k2: { range: [1, 300], scale: log }
  - type: pid_smc
    tune:
      kp: { range: [1, 1.0e5], scale: log }         # 1/s
      ki: { range: [0.1, 1.0e7], scale: log }       # 1/s^2
      k_switch: { range: [1, 10000], scale: log }   # rad/s^2
  - type: nftsmc
    tune:
      beta: { range: [1, 10000], scale: log }       # (rad/s)^(p/q) / rad
      alpha: { range: [1.0e-5, 100], scale: log }   # rad^(lambda-1)
      lambda: { range: [1, 3] }
      k: { range: [1, 10000], scale: log }          # rad/s^2
  - type: pd_jtf
    tune:
      kp: { range: [10, 1.0e5], scale: log }        # 1/s^2
      kd: { range: [1, 1000], scale: log }          # 1/s

# A UR5 fault campaign for the lockstep benchmark (bench/lanes_throughput.sh): the 6-joint arm of
# scenarios/ur5_fault.yaml (rotor coupling, Coulomb friction, two additive faults of the paper's
# kinds, the motor-side disturbance), shortened to 1 s, with the faults' onsets and the encoder
# noise drawn per episode.
base: ../scenarios/ur5_fault.yaml
controllers: [nn_itsmc, pid_smc]
episodes: 8
seed: 23
grid:
  simulation.duration: [1.0]                  # s
vary:
  faults[0].at: { uniform: [0.1, 0.8] }       # s
  faults[1].at: { uniform: [0.1, 0.8] }       # s
  sensors.noise.q: { log_uniform: [1.0e-6, 1.0e-4] }    # rad

# Franka Emika Panda's seven joints as modules, from its published URDF (urdf/panda.urdf,
# unchanged). The URDF goes on past link 7 (hand, two prismatic fingers): everything beyond
# `tip_link` is locked at its zero position and carried as part of the tip's rigid body.
# Motors: the benchmark arm's (rotor 3.45e-5 kg m^2, gear 101, +-1 N m motor side = +-101 N m at
# the joint); see docs/arms.md. Same as the acceptance fixture tests/fixtures/robots/panda.yaml, with the
# benchmark arm's Coulomb friction and rotor coupling (the fixture has viscous only and
# rotor_coupling: false).
name: panda
urdf: urdf/panda.urdf
tip_link: panda_hand
gravity: [0, 0, -9.81]
rotor_coupling: true
motor: { rotor_inertia: 3.45e-5, gear_ratio: 101, torque_limits: [-1.0, 1.0] }
friction: { viscous: 2.0e-4, coulomb: 4.0e-3 }

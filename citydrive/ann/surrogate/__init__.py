"""The ANN engine ("ann"), a run-time surrogate of the reference `PhysicsEngine` whose
networks compute every 0.1 s step.

step_engine  `NetworkEngine` (the Engine protocol) and its folded networks
step         the step's closed-form rules around the networks and the networks' inputs
step_onecar  the same step for one car in plain floats (on `floatcar.FloatCar`)
tables       per-car and per-gear constants, looked up once
kinematics   steady-state single-track planar motion
step_model   `StepModel`, the weight file (`weights/step.npz`) and its fingerprints
driver       randomised drivers for the training data
step_data    training data from the reference's batch form, balanced by kind of step
step_train   seeded training (`citydrive ann train`)
step_check   rollouts against the reference (`citydrive ann check`)
report       the figures as Markdown and JSON
"""

"""The ANN engine ("ann"), a run-time surrogate of the reference `PhysicsEngine`.

engine      `AnnEngine` (the Engine protocol) and its folded network
onecar      the same step for one car in plain floats
features    closed-form rules around the network and its inputs
estimate    the closed-form one-substep estimate the network corrects
kinematics  steady-state single-track planar motion
model       `SurrogateModel`, the weight file (`weights/surrogate.npz`) and its fingerprints
driver      randomised drivers for the training data
data        training data from the reference's batch form
train       seeded training (`citydrive ann train`)
check       rollouts against the reference (`citydrive ann check`)
report      the figures as Markdown and JSON
"""

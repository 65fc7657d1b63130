"""The generic network: one flat weight vector, logsig hidden layers, MATLAB-style trainers.

network    `FeedForwardNetwork` (logsig hidden layers), `nguyen_widrow` initialisation
training   `TrainingData`, `TrainingResult`, `StopReason`, validation early stopping
lm         Levenberg-Marquardt (trainlm)
scg        Scaled Conjugate Gradient (trainscg)

Plain numpy: imports nothing else of citydrive.
"""

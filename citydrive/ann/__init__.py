"""The neural networks: the paper's engine and the ANN engine ("ann", the lessons' default).

nn          the generic one-hidden-layer logsig network and its trainers (LM, SCG)
paper       the paper's side: scaling, Table 5, its data set, metrics, the published
            weights, Table 3 re-measured
surrogate   the ANN engine, a run-time surrogate of the reference `PhysicsEngine`, with its
            weight file, training and checks

A lesson needs only `AnnEngine` and `NetworkEngine` (engine "ann-step", whose networks
compute every step); each is imported on first use, so that importing this package (or `nn`
or `paper` alone) loads neither the surrogate nor its weights.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from citydrive.ann.surrogate.engine import AnnEngine
    from citydrive.ann.surrogate.step_engine import NetworkEngine

__all__ = ["AnnEngine", "NetworkEngine"]


def __getattr__(name: str):
    """`AnnEngine` or `NetworkEngine` from `surrogate`, imported when first asked for."""
    if name == "AnnEngine":
        from citydrive.ann.surrogate.engine import AnnEngine

        return AnnEngine
    if name == "NetworkEngine":
        from citydrive.ann.surrogate.step_engine import NetworkEngine

        return NetworkEngine
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

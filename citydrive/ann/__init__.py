"""The neural networks: the paper's engine and the ANN engine ("ann", the lessons' default).

nn          the generic one-hidden-layer logsig network and its trainers (LM, SCG)
paper       the paper's side: scaling, Table 5, its data set, metrics, the published
            weights, Table 3 re-measured
surrogate   the ANN engine `NetworkEngine`, whose networks compute every step of the car in
            place of the reference `PhysicsEngine`, with its weight file, training and checks

A lesson needs only `NetworkEngine`; it is imported on first use, so that importing this
package (or `nn` or `paper` alone) loads neither the engine nor its weights.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from citydrive.ann.surrogate.step_engine import NetworkEngine

__all__ = ["NetworkEngine"]


def __getattr__(name: str):
    """`NetworkEngine` from `surrogate`, imported when first asked for."""
    if name == "NetworkEngine":
        from citydrive.ann.surrogate.step_engine import NetworkEngine

        return NetworkEngine
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

"""The paper's Table 3 re-measured: SCG and LM nets of 6, 7 and 8 logsig neurons.

Each net (one hidden layer, logsig output, as the paper) is trained on the paper data set in
eq. 10 units for several seeds. MATLAB's default split is 70/15/15 of the whole set; the paper
names 1874 training and 40 test samples, so here 15 % of the 1874 (281, drawn by the seed) are
held out for validation early stopping and the net is fitted to the other 1593. "Training"
statistics are over all 1874, "test" over the 40, on v in km/h after unscaling.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from citydrive.ann.nn.lm import LevenbergMarquardtSettings, train_levenberg_marquardt
from citydrive.ann.nn.network import FeedForwardNetwork, nguyen_widrow
from citydrive.ann.nn.scg import ScaledConjugateGradientSettings, train_scaled_conjugate_gradient
from citydrive.ann.nn.training import ProgressCallback, StopReason, TrainingData, TrainingResult
from citydrive.ann.paper.dataset import PaperSplit, SpeedSamples, split_with_whole_kmh
from citydrive.ann.paper.metrics import PredictionStats, prediction_stats
from citydrive.ann.paper.published import PublishedEvaluation, evaluate_published_variants
from citydrive.ann.paper.scaling import PaperScaling, column_ranges
from citydrive.cars import CarSpec, load_cars

VALIDATION_FRACTION = 0.15
"""Share of the training samples held out for early stopping [-]."""

PAPER_TABLE3: dict[str, dict[str, tuple[float, float, float]]] = {
    "SCG6": {"train": (0.434669, 0.999985, 1.135873), "test": (0.438950, 0.999976, 0.658459)},
    "SCG7": {"train": (0.355286, 0.999990, 0.854760), "test": (0.362373, 0.999984, 0.575760)},
    "SCG8": {"train": (0.413724, 0.999987, 1.132149), "test": (0.400230, 0.999980, 0.639169)},
    "LM6": {"train": (0.289263, 0.999994, 0.482616), "test": (0.294417, 0.999989, 0.480847)},
    "LM7": {"train": (0.286807, 0.999994, 0.459997), "test": (0.302500, 0.999989, 0.504329)},
    "LM8": {"train": (0.331906, 0.999992, 0.771396), "test": (0.348332, 0.999985, 0.466177)},
}
"""Table 3 of the paper: (RMS [km/h], R^2 (paper's), MAPE [%]) for training and test."""


@dataclass(frozen=True)
class ModelSpec:
    """One column of Table 3."""

    name: str
    algorithm: str
    """"scg" or "lm"."""
    hidden: int
    """Logsig neurons in the one hidden layer."""

    def network(self, inputs: int = 10) -> FeedForwardNetwork:
        """The net: inputs, `hidden` logsig neurons, one logsig output."""
        return FeedForwardNetwork((inputs, self.hidden, 1), "logsig")


PAPER_MODELS: tuple[ModelSpec, ...] = tuple(
    ModelSpec(f"{algorithm.upper()}{hidden}", algorithm, hidden)
    for algorithm in ("scg", "lm")
    for hidden in (6, 7, 8)
)
"""SCG6, SCG7, SCG8, LM6, LM7, LM8."""


@dataclass(frozen=True)
class ScaledSet:
    """One set in the net's units, and its speeds [km/h]."""

    data: TrainingData
    speed_kmh: np.ndarray


def scaled_set(samples: SpeedSamples, scaling: PaperScaling | None = None) -> ScaledSet:
    """Samples in eq. 10 units with Table 5's ranges."""
    s = scaling or PaperScaling()
    data = TrainingData(s.scale_inputs(samples.inputs), s.scale_speed(samples.speed_kmh))
    return ScaledSet(data, samples.speed_kmh)


@dataclass(frozen=True)
class ModelRun:
    """One trained net: statistics in km/h and how training went."""

    model: str
    seed: int
    train: PredictionStats
    test: PredictionStats
    seconds: float
    epochs: int
    stop_reason: StopReason
    best_epoch: int


def train_model(
    spec: ModelSpec,
    train: ScaledSet,
    seed: int,
    epochs: int = 1000,
    progress: ProgressCallback | None = None,
    validation_fraction: float = VALIDATION_FRACTION,
) -> tuple[TrainingResult, FeedForwardNetwork]:
    """Train one Table 3 net; `seed` draws the validation hold-out and the initial weights.

    With `validation_fraction` 0 the net is fitted to all of `train` without early stopping.
    """
    rng = np.random.default_rng(seed)
    held_out = rng.permutation(len(train.data))
    n_validation = round(validation_fraction * len(train.data))
    validation_index, fit_index = held_out[:n_validation], held_out[n_validation:]
    fit = TrainingData(train.data.inputs[fit_index], train.data.targets[fit_index])
    validation = None
    if n_validation:
        validation = TrainingData(
            train.data.inputs[validation_index], train.data.targets[validation_index]
        )
    network = spec.network(fit.inputs.shape[1])
    weights = nguyen_widrow(network, column_ranges(fit.inputs), rng)
    if spec.algorithm == "lm":
        settings = LevenbergMarquardtSettings(epochs=epochs)
        result = train_levenberg_marquardt(network, weights, fit, validation, settings, progress)
    elif spec.algorithm == "scg":
        settings = ScaledConjugateGradientSettings(epochs=epochs)
        result = train_scaled_conjugate_gradient(
            network, weights, fit, validation, settings, progress
        )
    else:
        raise ValueError(f"algorithm: expected 'lm' or 'scg', got {spec.algorithm!r}")
    return result, network


def _stats(network: FeedForwardNetwork, weights: np.ndarray, s: ScaledSet) -> PredictionStats:
    outputs = PaperScaling().unscale_speed(network.outputs(weights, s.data.inputs)).ravel()
    return prediction_stats(s.speed_kmh, outputs)


@dataclass(frozen=True)
class Spread:
    """Mean, standard deviation (0 for one seed), min and max over seeds."""

    mean: float
    std: float
    low: float
    high: float

    @classmethod
    def of(cls, values: Sequence[float]) -> Spread:
        """The spread of `values`."""
        v = np.asarray(values, dtype=float)
        std = float(v.std(ddof=1)) if len(v) > 1 else 0.0
        return cls(float(v.mean()), std, float(v.min()), float(v.max()))


STAT_NAMES = ("rms", "r2_paper", "r2_determination", "mape")


@dataclass(frozen=True)
class ModelSummary:
    """One Table 3 column over seeds, beside the paper's."""

    model: str
    train: dict[str, Spread]
    test: dict[str, Spread]
    seconds: Spread
    epochs: Spread
    paper: dict[str, tuple[float, float, float]]


def summarise(model: str, runs: Sequence[ModelRun]) -> ModelSummary:
    """Spread over the seeds of one model's runs."""
    return ModelSummary(
        model=model,
        train={k: Spread.of([getattr(r.train, k) for r in runs]) for k in STAT_NAMES},
        test={k: Spread.of([getattr(r.test, k) for r in runs]) for k in STAT_NAMES},
        seconds=Spread.of([r.seconds for r in runs]),
        epochs=Spread.of([r.epochs for r in runs]),
        paper=PAPER_TABLE3[model],
    )


@dataclass(frozen=True)
class PaperTable:
    """Table 3 re-measured, with the published weights' evaluation."""

    summaries: list[ModelSummary]
    runs: list[ModelRun]
    published: dict[str, list[PublishedEvaluation]]
    """Published-weights evaluation by data variant (see `evaluate_published_variants`)."""
    seeds: tuple[int, ...]
    epochs: int
    validation_fraction: float
    whole_kmh: bool = False
    """Whether the targets were rounded to whole km/h."""
    interrupted: bool = False
    notes: list[str] = field(default_factory=list)


RunCallback = Callable[[ModelRun], None]


def paper_table(
    split: PaperSplit,
    seeds: Sequence[int] = (0, 1, 2),
    epochs: int = 1000,
    models: Sequence[ModelSpec] = PAPER_MODELS,
    progress_for: Callable[[ModelSpec, int], ProgressCallback | None] | None = None,
    on_run: RunCallback | None = None,
    validation_fraction: float = VALIDATION_FRACTION,
    cars: Sequence[CarSpec] | None = None,
    whole_kmh: bool = False,
) -> PaperTable:
    """Train every model for every seed on `split` and summarise.

    Args:
        split: the data set, with exact speeds.
        whole_kmh: train and score against speeds rounded to whole km/h, as the paper's
            program showed them (the inputs keep the exact speeds' AR and RR).
        cars: the cars the split was built from (default: the shipped six), for the
            published-weights evaluation with Table 5's implied resistances.
        progress_for: gives the per-epoch callback of one (model, seed) run, or None.
        on_run: called after each finished run.
    """
    used = split_with_whole_kmh(split) if whole_kmh else split
    train, test = scaled_set(used.train), scaled_set(used.test)
    runs: list[ModelRun] = []
    interrupted = False
    for spec in models:
        for seed in seeds:
            progress = progress_for(spec, seed) if progress_for else None
            result, network = train_model(spec, train, seed, epochs, progress, validation_fraction)
            run = ModelRun(
                model=spec.name,
                seed=seed,
                train=_stats(network, result.weights, train),
                test=_stats(network, result.weights, test),
                seconds=result.seconds,
                epochs=result.epochs,
                stop_reason=result.stop_reason,
                best_epoch=result.best_epoch,
            )
            runs.append(run)
            if on_run:
                on_run(run)
            if result.interrupted:
                interrupted = True
                break
        if interrupted:
            break
    done = [spec.name for spec in models if any(r.model == spec.name for r in runs)]
    summaries = [summarise(name, [r for r in runs if r.model == name]) for name in done]
    published = evaluate_published_variants(split, cars or load_cars(), whole_kmh)
    notes = [] if not interrupted else ["interrupted: later models and seeds were not run"]
    return PaperTable(
        summaries=summaries,
        runs=runs,
        published=published,
        seeds=tuple(seeds),
        epochs=epochs,
        validation_fraction=validation_fraction,
        whole_kmh=whole_kmh,
        interrupted=interrupted,
        notes=notes,
    )

"""Every figure of a `grist calibrate` study folder, chosen by what the study
holds: a figure per target always; the objective map with two or more
parameters; the optimiser's misfit and path for `method: optimise`; the
posterior corner plot and interval widths for `method: bayesian`."""

import os

from . import study_bayesian, study_map, study_optimise, study_targets
from .common import PlotError
from .study import Study


def figures(study):
    """(what, function, args) of every figure this study gets."""
    plots_dir = os.path.join(study.outdir, "plots")
    out = [(f"target '{label}'", study_targets.plot, (study, plots_dir, k)) for k, label in enumerate(study.labels)]
    if len(study.paths) >= 2:
        out.append(("objective map", study_map.plot, (study, plots_dir)))
    if isinstance(study.calibration.get("optimise"), dict):
        out.append(("optimise", study_optimise.plot, (study, plots_dir)))
    if isinstance(study.calibration.get("bayesian"), dict):
        out.append(("posterior corner plot", study_bayesian.plot_corner, (study, plots_dir)))
        out.append(("posterior rounds", study_bayesian.plot_rounds, (study, plots_dir)))
    return out


def plot(outdir, error):
    """Draws them into OUTDIR/plots; returns (written paths, failures). `error`
    reports a figure that could not be drawn; a bad study folder raises PlotError."""
    study = Study(outdir)
    written, failed = [], 0
    for what, fn, args in figures(study):
        try:
            written.append(fn(*args))
        except PlotError as e:
            error(f"{what}: {e}")
            failed += 1
    return written, failed

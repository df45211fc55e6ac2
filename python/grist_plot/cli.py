"""`python3 -m grist_plot OUTDIR`: every figure the folder's files allow.

A folder with fit.json (grist fit) or calibration.json (grist calibrate) and
no results.json gets that command's figures instead.

Exit codes: 0 all figures written; 2 bad input (no such folder, a missing or
garbled results.json / summary.json / study files, a CSV a measurement names that is
missing or garbled; the other figures are still written); 1 matplotlib or
numpy missing. Unknown measurement types are skipped with a note."""

import os
import sys

USAGE = "usage: python3 -m grist_plot OUTDIR   (writes OUTDIR/plots/*.png)"


def _plotters():
    from . import contact_forces, discharge, drum, force_displacement, heap, product_size, restitution, scalar, sliding

    return {
        "repose_angle": heap.plot,
        "dynamic_repose_angle": drum.plot,
        "discharge": discharge.plot,
        "force_displacement": force_displacement.plot,
        "restitution": restitution.plot,
        "sliding_angle": sliding.plot,
        "contact_forces": contact_forces.plot,
        "product_size": product_size.plot,
        "packing_fraction": scalar.plot,
        "bulk_density": scalar.plot,
        "bed_height": scalar.plot,
    }


def _error(msg):
    print(f"error: {msg}", file=sys.stderr)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    if len(argv) != 1 or argv[0] in ("-h", "--help"):
        print(USAGE, file=sys.stderr if len(argv) != 1 else sys.stdout)
        return 0 if argv in (["-h"], ["--help"]) else 2
    try:
        from . import common, repeats, series
    except ImportError as e:
        _error(f"grist plot needs matplotlib and numpy for python3 ({e}); on Debian: "
               "apt-get install python3-matplotlib python3-numpy (scripts/setup.sh does it)")
        return 1
    outdir = argv[0]
    if not os.path.isdir(outdir):
        _error(f"{outdir}: no such folder (expected a grist output folder with results.json)")
        return 2
    plots_dir = os.path.join(outdir, "plots")
    results_path = os.path.join(outdir, "results.json")
    if os.path.exists(os.path.join(outdir, "fit.json")) and not os.path.exists(results_path):
        # A `grist fit breakage` folder (docs/fit.md).
        from . import breakage_fit
        try:
            for path in breakage_fit.plot(outdir):
                print(path)
        except common.PlotError as e:
            _error(str(e))
            return 2
        return 0
    if os.path.exists(os.path.join(outdir, "calibration.json")) and not os.path.exists(results_path):
        # A `grist calibrate` study folder (docs/calibrate.md).
        from . import study_plots
        try:
            written, failed = study_plots.plot(outdir, _error)
        except common.PlotError as e:
            _error(str(e))
            return 2
        for path in written:
            print(path)
        return 2 if failed else 0
    summary_path = os.path.join(outdir, "summary.json")
    is_repeat = os.path.exists(summary_path)
    written, failed = [], 0

    def attempt(what, fn, *args):
        nonlocal failed
        try:
            out = fn(*args)
            written.extend(out if isinstance(out, list) else [out])
        except common.PlotError as e:
            _error(f"{what}: {e}")
            failed += 1

    if os.path.exists(results_path) or not is_repeat:
        try:
            results = common.load_json(results_path)
            measurements = results.get("measurements", {})
            if not isinstance(measurements, dict):
                raise common.PlotError(f"{results_path}: 'measurements': expected an object keyed by name, "
                                       f"found {type(measurements).__name__}")
        except common.PlotError as e:
            _error(str(e))
            return 2
        scenario = results.get("name") or os.path.basename(os.path.abspath(outdir))
        plotters = _plotters()
        for name, entry in measurements.items():
            if not isinstance(entry, dict):
                _error(f"{results_path}: measurements.{name}: expected an object, found {type(entry).__name__}")
                failed += 1
                continue
            kind = entry.get("type")
            plot = plotters.get(kind)
            if plot is None:
                print(f"note: measurement '{name}' of type '{kind}': no figure for this type, skipped",
                      file=sys.stderr)
                continue
            attempt(f"measurement '{name}'", plot, outdir, plots_dir, scenario, str(name), entry)
        if os.path.exists(os.path.join(outdir, "energy.csv")):
            attempt("energy", series.plot_energy, outdir, plots_dir, scenario)
        if os.path.exists(os.path.join(outdir, "walls.csv")):
            attempt("walls", series.plot_walls, outdir, plots_dir, scenario)

    if is_repeat:
        try:
            summary = common.load_json(summary_path)
            entries = summary.get("measurements", {})
            if not isinstance(entries, dict):
                raise common.PlotError(f"{summary_path}: 'measurements': expected an object keyed by name")
        except common.PlotError as e:
            _error(str(e))
            return 2
        for name, entry in entries.items():
            if not isinstance(entry, dict):
                _error(f"{summary_path}: measurements.{name}: expected an object")
                failed += 1
                continue
            attempt(f"repeats of '{name}'", repeats.plot, plots_dir, summary, str(name), entry)

    for path in written:
        print(path)
    if not written:
        print(f"no figures: {outdir} has no measurement, energy.csv or walls.csv to plot", file=sys.stderr)
    return 2 if failed else 0

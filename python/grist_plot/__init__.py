"""grist_plot: PNG figures of what a grist run measured.

`python3 -m grist_plot OUTDIR` (or `grist plot OUTDIR`) reads OUTDIR/results.json,
the CSV series beside it and, for a repeat folder, OUTDIR/summary.json, and
writes OUTDIR/plots/*.png (docs/output.md, "Plots").
"""

__all__ = ["main"]


def main(argv=None):
    from .cli import main as _main

    return _main(argv)

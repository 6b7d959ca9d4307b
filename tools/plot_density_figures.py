#!/usr/bin/python3
"""Figures 1 and 2 of the paper for docs/makevalue-and-alternative.md.

Runs povray on tools/makevalue_draws.pov (100 000 makevalue() draws from the
paper's gaussian example density, centre 170, dispersion 30, seed 1234) and
plots, side by side, the density data (Figure 1) and the histogram of the
draws with the exact normalised density over it (Figure 2).

    /usr/bin/python3 tools/plot_density_figures.py [--povray build/povray]

writes docs/figures/makevalue-gaussian.png. Needs Debian's python3-numpy and
python3-matplotlib.
"""
import argparse
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
ORDINATES = [0.0, 0.1, 0.5, 0.9, 1.0, 0.9, 0.5, 0.1, 0.0]
CENTRE, DISPERSION = 170.0, 30.0


def draw_heights(povray, include_dir):
    """Run the draws scene in a scratch directory; return the heights."""
    scene = REPO / "tools" / "makevalue_draws.pov"
    with tempfile.TemporaryDirectory() as scratch:
        cmd = [str(povray), f"+I{scene}", "-D", "-P", "-V", "-F", "+W8", "+H8",
               f"+L{include_dir}"]
        run = subprocess.run(cmd, cwd=scratch, capture_output=True, text=True)
        draws = Path(scratch) / "makevalue-draws.txt"
        if run.returncode != 0 or not draws.exists():
            sys.exit(f"povray failed ({run.returncode}):\n{run.stdout[-2000:]}\n{run.stderr[-2000:]}")
        return np.loadtxt(draws)


def upstream_topdir():
    """The upstream tree's directory name, from the pin (cmake/UpstreamVersion.cmake)."""
    pin = (REPO / "cmake" / "UpstreamVersion.cmake").read_text()
    return re.search(r'^set\(POVRAY_UPSTREAM_TOPDIR\s+"([^"]+)"\)', pin, re.M).group(1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--povray", default=REPO / "build" / "povray", type=Path)
    parser.add_argument("--include", type=Path, default=None,
                        help="POV-Ray include directory (default: beside the binary's upstream tree)")
    parser.add_argument("--output", type=Path, default=REPO / "docs" / "figures" / "makevalue-gaussian.png")
    args = parser.parse_args()
    include = args.include or args.povray.resolve().parent / "upstream" / upstream_topdir() / "distribution" / "include"

    heights = draw_heights(args.povray.resolve(), include)
    x = np.linspace(CENTRE - DISPERSION, CENTRE + DISPERSION, len(ORDINATES))
    y = np.array(ORDINATES)
    area = np.trapz(y, x)

    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 3.8), sharex=True)
    left.plot(x, y, color="tab:blue")
    left.plot(x, y, "o", color="tab:blue")
    for xi, yi in zip(x, y):
        left.annotate(f"{yi:g}", (xi, yi), textcoords="offset points", xytext=(0, 6), ha="center", fontsize=8)
    left.set_title("Figure 1: the gaussian density function data")
    left.set_xlabel("height [cm]  (centre 170, dispersion 30)")
    left.set_ylabel("ordinate (array element)")
    left.set_ylim(0, 1.15)

    bins = np.linspace(CENTRE - DISPERSION, CENTRE + DISPERSION, 61)
    right.hist(heights, bins=bins, density=True, color="tab:orange", alpha=0.8,
               label=f"{len(heights):,} makevalue() draws".replace(",", " "))
    right.plot(x, y / area, color="black", linewidth=1.2, label="density, normalised")
    right.set_title("Figure 2: the makevalue function empirical data")
    right.set_xlabel("height [cm]")
    right.set_ylabel("probability density [1/cm]")
    right.set_ylim(0, 1.3 * (y / area).max())
    right.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    args.output.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.output, dpi=110)
    print(f"wrote {args.output} from {len(heights)} draws: "
          f"mean {heights.mean():.3f}, min {heights.min():.3f}, max {heights.max():.3f}")


if __name__ == "__main__":
    main()

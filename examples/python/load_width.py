#!/usr/bin/env python3
"""examples/python/load_width.py — the load–width curve of the steel example against Hertz,
for three amplitudes of the micro-undulations: the true contact half-width a0 over the load
P beside the Hertz (plane-boundary) half-width a_H.  Each curve is one warm-started sweep
(as impcontact --sweep), the three amplitudes one call each.

    python3 examples/python/load_width.py [-o load-width-amplitudes.png] [--points N]

Needs matplotlib (Debian: python3-matplotlib); make check runs it where it is installed.
"""
import argparse
import os

import numpy as np

import impcontact

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "..", "steel.scene")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("-o", "--output", default="load-width-amplitudes.png")
    ap.add_argument("--points", type=int, default=25, help="loads per curve (default 25)")
    args = ap.parse_args()
    import matplotlib
    matplotlib.use(os.environ.get("MPLBACKEND", "Agg"))
    import matplotlib.pyplot as plt

    loads = np.logspace(2, 8, args.points)                 # N/m
    amplitudes = [0.5e-6, 1e-6, 2e-6]                      # m
    fig, ax = plt.subplots(figsize=(8, 5.6))
    hertz = None
    for amp in amplitudes:
        t = impcontact.sweep("load.P", loads, SCENE, surface_amplitude=amp)
        ax.loglog(t["load.P"], t.a0, "o-", ms=3, label="a0, amplitude %.2g µm" % (amp * 1e6))
        hertz = t.a_H
        print("amplitude %.2g m: a0/a_H from %.4g (P = %.3g N/m) to %.4g (P = %.3g N/m)"
              % (amp, t.a0_over_aH[0], loads[0], t.a0_over_aH[-1], loads[-1]))
    ax.loglog(loads, hertz, "k--", label="a_H (Hertz, plane boundary)")
    ax.set_xlabel("load P (N/m)")
    ax.set_ylabel("contact half-width (m)")
    ax.set_title("Contact half-width against load (steel, sine micro-undulations)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.output, dpi=100)
    print("Hertz reference and %d curves written to %s" % (len(amplitudes), args.output))


if __name__ == "__main__":
    main()

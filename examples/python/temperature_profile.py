"""A run read into NumPy: the temperature profile along the plume.

Runs the default scene to a folder (what `wisp run` writes), reads it back
with wisp.read_run, and plots the mean particle temperature in slices of
height for a few frames, with the run's mean temperature over time from its
stats.

    PYTHONPATH=build/python python3 examples/python/temperature_profile.py --out profile.png
    ... --quick    (a coarse, short run: a few seconds)
    ... --run DIR  (plot a run that is already there instead)
"""

import argparse
import pathlib
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import wisp

SCENES = pathlib.Path(__file__).resolve().parents[2] / "scenes"


def profile(frame, edges):
    """Mean temperature (K) of the particles in each height slice (NaN where none)."""
    y, T = frame["y"], frame["temperature"]
    which = np.digitize(y, edges) - 1
    out = np.full(len(edges) - 1, np.nan)
    for k in range(len(out)):
        if np.any(which == k):
            out[k] = T[which == k].mean()
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="temperature_profile.png", help="the PNG to write")
    ap.add_argument("--quick", action="store_true", help="a coarse, short run (for tests)")
    ap.add_argument("--run", help="an existing run folder to plot")
    ap.add_argument("--threads", type=int, default=None, help="worker threads (default: every core)")
    args = ap.parse_args()

    if args.run:
        plot(wisp.read_run(args.run), args.out)
        return
    with tempfile.TemporaryDirectory(prefix="wisp-profile-") as folder:
        scene = wisp.Scene.load(SCENES / "default.json")
        scene.output.preview_every = 0
        scene.solver.particle_spacing = 0.05 if args.quick else 0.03
        scene.emitters[0].rate = 130 if args.quick else 600  # what the disc can emit at this spacing
        wisp.run(scene, folder, frames=6 if args.quick else 45, threads=args.threads)
        plot(wisp.read_run(folder), args.out)


def plot(run, out):

    top = run.scene.domain.max[1]
    edges = np.linspace(0, top, 26)
    mid = 0.5 * (edges[1:] + edges[:-1])
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 4), dpi=100)
    # Frames are read one at a time, as they are asked for.
    for i in np.linspace(1, len(run.frames) - 1, 4).astype(int):
        frame = run.frames[i]
        a.plot(profile(frame, edges), mid, label=f"t = {frame.time:.2f} s")
    a.axvline(run.scene.ambient.temperature, color="grey", ls=":", label="ambient")
    a.set_xlabel("mean particle temperature (K)")
    a.set_ylabel("height (m)")
    a.legend(fontsize=8)
    a.set_title("Temperature along the plume")
    t = [s["time"] for s in run.stats]
    b.plot(t, [s["temperature"]["mean"] for s in run.stats], label="mean")
    b.plot(t, [s["temperature"]["max"] for s in run.stats], label="max")
    b.set_xlabel("time (s)")
    b.set_ylabel("temperature (K)")
    b.legend(fontsize=8)
    b.set_title("From stats.jsonl")
    fig.tight_layout()
    fig.savefig(out)
    print(f"{run.dir}: {len(run.frames)} frames; wrote {out}")


if __name__ == "__main__":
    main()

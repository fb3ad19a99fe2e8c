"""Plume height against emitter temperature: a parameter sweep.

Runs the default scene (without its plate) once per emitter temperature,
each World stepped to the same time, and plots how high the smoke has
risen (the 95th percentile of the particles' height) against the
temperature. A hotter source is more buoyant, so its plume rises faster.

    PYTHONPATH=build/python python3 examples/python/plume_height_sweep.py --out plume_height.png
    ... --quick    (a coarse, short version: a few seconds)
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # headless: draws to a file
import matplotlib.pyplot as plt
import numpy as np

import wisp

SCENES = pathlib.Path(__file__).resolve().parents[2] / "scenes"


def plume_height(scene, temperature, t_end, threads):
    """The 95th percentile of the particles' height (m) at t_end (s)."""
    scene = scene.copy()
    scene.emitters[0].temperature = temperature
    world = wisp.World(scene, threads=threads)
    world.advance_to(t_end)
    return float(np.percentile(world.particles["y"], 95))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="plume_height.png", help="the PNG to write")
    ap.add_argument("--quick", action="store_true", help="a coarse, short sweep (for tests)")
    ap.add_argument("--threads", type=int, default=None, help="worker threads (default: every core)")
    args = ap.parse_args()

    scene = wisp.Scene.load(SCENES / "default.json")
    scene.colliders = []  # no plate: the plume rises freely
    if args.quick:
        scene.solver.particle_spacing = 0.05
        scene.emitters[0].rate = 130  # what the disc can emit at this spacing
        temperatures, t_end = [350, 500, 700], 0.4
    else:
        scene.solver.particle_spacing = 0.03
        scene.emitters[0].rate = 600
        temperatures, t_end = [310, 330, 360, 400, 500, 650, 800], 0.8
    heights = []
    for T in temperatures:
        heights.append(plume_height(scene, T, t_end, args.threads))
        print(f"emitter at {T:6.1f} K: plume top {heights[-1]:.3f} m at t = {t_end} s")

    fig, ax = plt.subplots(figsize=(6, 4), dpi=100)
    ax.plot(temperatures, heights, "o-", color="tab:red")
    ax.set_xlabel("emitter temperature (K)")
    ax.set_ylabel(f"plume height at t = {t_end} s (m)")
    ax.set_title("Plume height against source temperature")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()

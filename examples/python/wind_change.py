"""A World driven step by step, with a parameter changed mid-run.

Steps the default scene (without its plate) in Python and, half way, turns
on a crosswind: World.set_scene carries the particles over into the scene
with the new ambient.wind, as a checkpoint would. Plots the smoke's mean
sideways position and height against time.

    PYTHONPATH=build/python python3 examples/python/wind_change.py --out wind.png
    ... --quick    (a coarse, short version: a few seconds)
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import wisp

SCENES = pathlib.Path(__file__).resolve().parents[2] / "scenes"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="wind_change.png", help="the PNG to write")
    ap.add_argument("--quick", action="store_true", help="a coarse, short run (for tests)")
    ap.add_argument("--threads", type=int, default=None, help="worker threads (default: every core)")
    ap.add_argument("--wind", type=float, default=1.0, help="the crosswind turned on half way (m/s, along x)")
    args = ap.parse_args()

    scene = wisp.Scene.load(SCENES / "default.json")
    scene.colliders = []
    scene.solver.particle_spacing = 0.05 if args.quick else 0.03
    scene.emitters[0].rate = 130 if args.quick else 600  # what the disc can emit at this spacing
    t_end = 0.6 if args.quick else 3.0
    world = wisp.World(scene, threads=args.threads)
    times, x, y = [], [], []
    switched = False
    while world.time < t_end:
        if not switched and world.time >= t_end / 2:
            windy = scene.copy()
            windy.ambient.wind = [args.wind, 0, 0]  # validated: a bad value raises wisp.SceneError
            world.set_scene(windy)
            switched = True
        world.step(world.stable_dt())
        p = world.particles  # views, valid until the next step: reduce them now
        if p.count:
            times.append(world.time)
            x.append(float(np.mean(p["x"])))
            y.append(float(np.mean(p["y"])))
    print(f"{world.step_count} steps to t = {world.time:.2f} s, {world.particles.count} particles")
    print("time per stage (s):", {k: round(v, 3) for k, v in world.profile.items()})

    fig, ax = plt.subplots(figsize=(6, 4), dpi=100)
    ax.plot(times, x, label="mean x (downwind)")
    ax.plot(times, y, label="mean height y")
    ax.axvline(t_end / 2, color="grey", ls=":", label=f"wind {args.wind:g} m/s on")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("position (m)")
    ax.set_title("A crosswind turned on mid-run")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()

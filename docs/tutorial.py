"""Tutorial: from a scene to a figure with pycolloid's Python API.

    python docs/tutorial.py [OUT_DIR] [--end-time SECONDS]

Each step below is what a notebook cell would hold.  It takes the shipped demo
scene (0.5 um latex spheres released near the bottom wall of a channel, with
Brownian motion and favourable chemistry), runs it, reads the results into
NumPy and draws the coverage of the bottom wall against time beside the
deposited positions.  Run it from anywhere: it needs an installed (or checked
out) pycolloid and a built solver (`pycolloid build`).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from pycolloid.casegen import write_case
from pycolloid.resources import example_scene
from pycolloid.results import load_case
from pycolloid.run import run_case
from pycolloid.scene import Scene


def main(out_dir: Path, end_time: float | None) -> None:
    # 1. The scene: a TOML file, validated into a Scene.  Scene.from_dict takes the same
    #    structure, so a scene can be changed in Python before it is written.
    import tomllib

    data = tomllib.loads(example_scene("default").read_text())
    if end_time is not None:
        data["run"]["end_time"] = end_time
        data["injection"]["end"] = min(data["injection"]["end"], end_time)
    scene = Scene.from_dict(data)
    print(f"scene: {scene.description}")

    # 2. The OpenFOAM case, written atomically; force=True replaces an earlier one.
    case = write_case(scene, out_dir / "case", force=True)

    # 3. The run: blockMesh and colloidalFoam (np=2 would decompose and run on two ranks).
    #    progress="lines" prints a plain line every tenth of the run, as in a log.
    result = run_case(case, progress="lines")
    print(result.summary())

    # 4. The results: every write time's particles as NumPy arrays, and the run in numbers.
    res = load_case(case)
    last = res[-1]
    deposited = last.take(last.adsorbed)
    print(f"{len(res)} write times; at t = {last.time:g} s: {len(last)} particles, {len(deposited)} adsorbed")
    summary = res.summary()
    print(summary.text())
    rate, error = summary.deposition_rate, summary.deposition_rate_error

    # 5. A figure: theta(t) of the bottom wall from the deposition table, and where particles deposited.
    series = res.series
    assert series is not None, "colloidalFoam writes postProcessing/colloidCloud/<t>/deposition.dat"
    fig = Figure(figsize=(10, 4))
    left, right = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    left.plot(series["time"], series["bottom_coverage"], label="simulated")
    # The mean rate as a line: theta grows by pi a^2 / area per deposit
    bottom = next(w for w in summary.walls if w.name == "bottom")
    a = float(np.mean(deposited.d)) / 2 if len(deposited) else 0.0
    if bottom.area:
        t = np.array([summary.start_time, summary.time])
        left.plot(t, rate * (t - summary.start_time) * np.pi * a**2 / bottom.area, "--",
                  label=f"mean rate {rate:.3g} ± {error:.2g} /s")
    left.set_xlabel("t [s]")
    left.set_ylabel("coverage θ of the bottom wall")
    left.legend()
    right.scatter(deposited.positions[:, 0] * 1e3, deposited.positions[:, 2] * 1e3, s=4, c="tab:red")
    right.set_xlabel("x [mm]")
    right.set_ylabel("z [mm]")
    right.set_title(f"{len(deposited)} deposited on the bottom wall")
    fig.tight_layout()
    figure = out_dir / "tutorial.png"
    FigureCanvasAgg(fig).print_png(str(figure))
    print(f"figure: {figure}")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out_dir", nargs="?", type=Path, default=Path("runs/tutorial"))
    parser.add_argument("--end-time", type=float, default=None, help="a shorter run than the scene's 1 s")
    args = parser.parse_args()
    args.out_dir.mkdir(parents=True, exist_ok=True)
    main(args.out_dir, args.end_time)

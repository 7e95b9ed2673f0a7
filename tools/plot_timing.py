#!/usr/bin/env python3
"""Plot the lecture notes' timing example: at rest at frame 22, fastest at 34, stopped at 67.

Draws the fraction of the path covered and the speed (fraction per frame) against the frame
for the four ease shapes of pathpace.core.timing.Timing.ease and for constant speed, and writes
docs/timing.png (the README embeds it).

    PYTHONPATH=build /usr/bin/python3 tools/plot_timing.py [--output docs/timing.png]

Needs numpy and matplotlib (Debian's python3-matplotlib) and the built package on PYTHONPATH.
"""

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from pathpace.core.timing import EASE_SHAPES, Timing  # noqa: E402

START, PEAK, END = 22.0, 34.0, 67.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=Path(__file__).resolve().parents[1] / "docs" / "timing.png")
    args = parser.parse_args()

    timings = {
        f"ease, {shape}": Timing.ease(START, END, accel_end=PEAK, decel_start=PEAK, shape=shape)
        for shape in EASE_SHAPES
    }
    timings["constant"] = Timing.constant(START, END)
    frames = np.linspace(START - 4, END + 4, 1201)

    figure, (distance_axes, speed_axes) = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    styles = {"constant": dict(color="0.45", linestyle="--")}
    for name, timing in timings.items():
        style = styles.get(name, {})
        distance_axes.plot(frames, timing.fraction(frames), label=name, linewidth=1.8, **style)
        speed_axes.plot(frames, timing.rate(frames), label=name, linewidth=1.8, **style)

    for axes in (distance_axes, speed_axes):
        for frame in (START, PEAK, END):
            axes.axvline(frame, color="0.8", linewidth=0.8, zorder=0)
        axes.set_xlabel("frame")
        axes.set_xticks([START, PEAK, END, 50.0])
        axes.grid(alpha=0.25)
    distance_axes.set_ylabel("fraction of the path covered")
    distance_axes.set_title("distance: 0 at frame 22, whole path at 67")
    speed_axes.set_ylabel("speed (fraction of the path per frame)")
    speed_axes.set_title("speed: at rest at 22 and 67, peak at 34")
    speed_axes.legend(loc="upper right", fontsize=9)
    figure.suptitle(
        "Timing.ease(22, 67, accel_end=34, decel_start=34, shape=...) and Timing.constant(22, 67)", fontsize=11
    )

    args.output.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(args.output, dpi=110)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()

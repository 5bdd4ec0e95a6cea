#!/usr/bin/env python3
"""Bank-coloured frames side by side: the bank bands crossing a flock, for the README (stop 32).

A figure maker, not part of the suite. It reads the frames bank-coloured renders wrote
(`flock2 render SCENE --colour bank --fps F ...`: frames/frame_NNNNN.png, frame k at k / F s,
which holds when 1 / (F dt) is a whole number of steps, e.g. 20 fps at dt 5 ms) and puts one
panel per PANEL side by side, each cropped to the middle 56 % of its width (the legend at the
right edge is cut off) and titled with its label and time.

PANEL is RUN:T or RUN:T:LABEL (the frame of the run folder RUN at T seconds).

Usage: bank_strip.py OUT.png FPS TITLE PANEL...   (matplotlib)
  e.g. bank_strip.py strip.png 20 "fov 240" run:19.0 run:19.05 run:19.1
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def panel(spec, fps):
    """(frame path, time, label) of RUN:T[:LABEL]."""
    parts = spec.split(":", 2)
    if len(parts) < 2:
        sys.exit(f"bank_strip.py: {spec}: a panel is RUN:T or RUN:T:LABEL")
    try:
        t = float(parts[1])
    except ValueError:
        sys.exit(f"bank_strip.py: {spec}: {parts[1]} is not a time in seconds")
    frame = Path(parts[0]) / "frames" / f"frame_{round(t * fps):05d}.png"
    if not frame.exists():
        sys.exit(f"bank_strip.py: {frame}: no such frame (t = {t:g} s at {fps:g} fps)")
    return frame, t, parts[2] if len(parts) == 3 else ""


def main(argv):
    if len(argv) < 5:
        sys.exit(__doc__.strip().split("\n\n")[-1])
    out, title = Path(argv[1]), argv[3]
    try:
        fps = float(argv[2])
    except ValueError:
        fps = 0
    if not fps > 0:
        sys.exit(f"bank_strip.py: FPS {argv[2]} must be a positive number")
    panels = [panel(spec, fps) for spec in argv[4:]]
    width = max(2.6, 10.0 / len(panels))  # inches a panel: a pair is as wide as a strip of four
    fig, axes = plt.subplots(1, len(panels), figsize=(width * len(panels), 1.25 * width + 0.4),
                             squeeze=False)
    for ax, (frame, t, label) in zip(axes[0], panels):
        image = mpimg.imread(frame)
        w = image.shape[1]
        ax.imshow(image[:, round(0.22 * w): round(0.78 * w)])
        ax.set_title(f"{label + ', ' if label else ''}t = {t:.2f} s", fontsize=9)
        ax.axis("off")
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=60)
    print(f"{out}: {len(panels)} panels")


if __name__ == "__main__":
    main(sys.argv)

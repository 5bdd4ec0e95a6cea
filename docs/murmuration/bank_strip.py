#!/usr/bin/env python3
"""A strip of bank-coloured frames: the bank bands crossing a flock, for the README (stop 32).

A figure maker, not part of the suite. It reads the frames a bank-coloured render wrote
(`flock2 render SCENE --colour bank --fps F ...`, frames/frame_NNNNN.png, frame k at k / F s)
and puts the frames at T0, T0 + STEP, ... (COUNT of them) side by side, each cropped to the
middle half of its width, titled with its time.

Usage: bank_strip.py RUN FPS T0 STEP COUNT OUT.png [TITLE]   (matplotlib)
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) not in (7, 8):
        sys.exit(__doc__.strip().splitlines()[-1])
    run, fps, t0, step, count, out = (Path(argv[1]), float(argv[2]), float(argv[3]),
                                      float(argv[4]), int(argv[5]), Path(argv[6]))
    title = argv[7] if len(argv) == 8 else ""
    if fps <= 0 or step <= 0 or count < 1:
        sys.exit("bank_strip.py: FPS and STEP must be positive and COUNT at least 1")
    fig, axes = plt.subplots(1, count, figsize=(2.6 * count, 3.4), squeeze=False)
    for k, ax in enumerate(axes[0]):
        t = t0 + k * step
        frame = run / "frames" / f"frame_{round(t * fps):05d}.png"
        if not frame.exists():
            sys.exit(f"bank_strip.py: {frame}: no such frame (t = {t:.3f} s at {fps:g} fps)")
        image = mpimg.imread(frame)
        w = image.shape[1]
        ax.imshow(image[:, w // 4: 3 * w // 4])
        ax.set_title(f"t = {t:.2f} s", fontsize=9)
        ax.axis("off")
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=60)
    print(f"{out}: {count} frames from {t0:g} s every {step:g} s")


if __name__ == "__main__":
    main(sys.argv)

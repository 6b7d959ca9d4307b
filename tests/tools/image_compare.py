#!/usr/bin/python3
"""Compare two images with the harness's tolerance metric.

A pixel differs when any channel (alpha included) differs by more than
THRESHOLD/255; the images disagree when more than FAILPERCENT % of the pixels
differ, or when their sizes differ.  This is the analogue of Blender's
`idiff -fail T -failpercent P` and of appleseed's per-channel threshold.

    image_compare.py NEW REFERENCE [--threshold 2] [--failpercent 1] [--diff OUT.png]

Exit status 0 when they agree, 1 when they disagree.
"""
import argparse
import sys

import numpy as np
from PIL import Image


def load(path):
    """An image as an int array of shape (h, w, 4)."""
    return np.asarray(Image.open(path).convert("RGBA"), dtype=np.int16)


def compare(new_path, ref_path, threshold=2, failpercent=1.0):
    """Return (ok, message, per-pixel max channel difference or None)."""
    new, ref = load(new_path), load(ref_path)
    if new.shape != ref.shape:
        return False, f"size differs: {new.shape[1]}x{new.shape[0]} vs reference {ref.shape[1]}x{ref.shape[0]}", None
    delta = np.abs(new - ref).max(axis=2)
    over = int((delta > threshold).sum())
    percent = 100.0 * over / delta.size
    ok = percent <= failpercent
    message = (f"{over} of {delta.size} pixels ({percent:.3f} %) differ by more than "
               f"{threshold}/255 (limit {failpercent} %); largest difference {int(delta.max())}/255")
    return ok, message, delta


def write_diff(delta, ref_path, out_path, threshold=2):
    """Visualise delta: the reference dimmed to grey, small differences
    amplified 16x in yellow, differences above the threshold in red."""
    grey = load(ref_path)[..., :3].mean(axis=2) * 0.25
    img = np.repeat(grey[..., None], 3, axis=2)
    amp = np.clip(delta * 16, 64, 255)
    small = (delta > 0) & (delta <= threshold)
    big = delta > threshold
    img[small] = np.stack([amp[small], amp[small], np.zeros_like(amp[small])], axis=1)
    img[big] = np.stack([np.maximum(amp[big], 160), np.zeros_like(amp[big]), np.zeros_like(amp[big])], axis=1)
    Image.fromarray(img.astype(np.uint8), "RGB").save(out_path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("new")
    ap.add_argument("reference")
    ap.add_argument("--threshold", type=float, default=2, help="per-channel tolerance, in 1/255 (default 2)")
    ap.add_argument("--failpercent", type=float, default=1.0, help="share of pixels allowed above it (default 1)")
    ap.add_argument("--diff", help="write a difference image here when they disagree")
    args = ap.parse_args()
    ok, message, delta = compare(args.new, args.reference, args.threshold, args.failpercent)
    print(("agree: " if ok else "DISAGREE: ") + message)
    if not ok and args.diff and delta is not None:
        write_diff(delta, args.reference, args.diff, args.threshold)
        print(f"difference image: {args.diff}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

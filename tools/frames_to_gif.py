#!/usr/bin/python3
"""Join the frames of an animation into an animated GIF that loops.

    frames_to_gif.py OUT.gif FRAME.png ... [--fps N]

The frames are taken in the order given.  One palette for all frames
(taken from the first), so colours do not flicker from frame to frame.
Needs Debian's python3-pil.
"""
import argparse

from PIL import Image


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("frames", nargs="+")
    ap.add_argument("--fps", type=float, default=6)
    args = ap.parse_args()
    frames = [Image.open(f).convert("RGB") for f in args.frames]
    palette = frames[0].quantize(colors=255, method=Image.Quantize.MEDIANCUT)
    quantized = [f.quantize(palette=palette, dither=Image.Dither.NONE) for f in frames]
    quantized[0].save(args.out, save_all=True, append_images=quantized[1:],
                      duration=round(1000 / args.fps), loop=0, optimize=False)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Render the showcase regression scenes and compare them with their references.

    run_showcase.py BINARY [NAME ...] [--out DIR] [--update]

Each NAME.pov here includes scenes/NAME.pov (reduced where noted in its
header) and renders at 160x100 without antialiasing, with the options of its
"// povray-options:" header lines (a clock value, say), through the sandbox of
tests/tools/povrun.py (no povray.ini, restricted file access, -A, PNG 8 bit).
Library paths: this directory, the repository root (for scenes/), include/, and
POV-Ray's stock include directory (found next to BINARY, or given with
--include).  The comparison is tests/tools/image_compare.py's metric; a diff
image is written beside a failing render.  --update rewrites the references.
Exit status 0 when every scene agrees.
"""
import argparse
import re
import shlex
import shutil
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
sys.path.insert(0, str(ROOT / "tests" / "tools"))
import image_compare  # noqa: E402
import povrun  # noqa: E402

# The showcase scenes, from their one list.
NAMES = [line.split("\t")[0] for line in (ROOT / "scenes" / "showcase.txt").read_text().splitlines()
         if line and not line.startswith("#")]
SIZE = ["+W160", "+H100"]
OPTIONS_LINE = re.compile(r"^\s*//\s*povray-options\s*:(.*)$")


def header_options(scene):
    """The options of the scene's "// povray-options:" lines, in order."""
    options = []
    for line in scene.read_text().splitlines():
        match = OPTIONS_LINE.match(line)
        if match:
            options += shlex.split(match.group(1))
    return options


def stock_include(binary):
    found = sorted(Path(binary).resolve().parent.glob("upstream/povray-*/distribution/include"))
    if not found:
        sys.exit(f"no upstream include directory next to {binary}; pass --include")
    return found[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("binary")
    ap.add_argument("names", nargs="*", default=NAMES)
    ap.add_argument("--out", default="showcase-out")
    ap.add_argument("--include", help="POV-Ray's stock include directory")
    ap.add_argument("--update", action="store_true", help="write the renders as new references")
    args = ap.parse_args()
    args.binary = str(Path(args.binary).resolve())   # povray runs in the output directory
    include = Path(args.include) if args.include else stock_include(args.binary)
    libs = [ROOT, ROOT / "include", include]
    out = Path(args.out).resolve()
    failed = []
    for name in args.names:
        scene = HERE / f"{name}.pov"
        image = out / f"{name}.png"
        options = SIZE + header_options(scene) + [f"+O{image}"]
        proc = povrun.run(args.binary, scene, out, libs, options)
        if proc.returncode != 0 or not image.exists():
            print(f"{name}: povray failed (exit {proc.returncode})\n{proc.stderr[-2000:]}")
            failed.append(name)
            continue
        reference = HERE / "reference" / f"{name}.png"
        if args.update:
            reference.parent.mkdir(exist_ok=True)
            shutil.copyfile(image, reference)
            print(f"{name}: reference updated")
            continue
        ok, message, delta = image_compare.compare(image, reference)
        print(f"{name}: {'agree' if ok else 'DISAGREE'}: {message}")
        if not ok:
            failed.append(name)
            if delta is not None:
                diff = out / f"{name}-diff.png"
                image_compare.write_diff(delta, reference, diff)
                print(f"  difference image: {diff}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

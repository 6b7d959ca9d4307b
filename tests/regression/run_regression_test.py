#!/usr/bin/python3
"""Render a regression scene and compare it with its reference PNG.

    run_regression_test.py POVRAY SCENE REFERENCE OUT_DIR [+LDIR ...]

Renders at 160x120 without anti-aliasing, plus any `// povray-options: ...`
comment lines of the scene.  On disagreement writes OUT_DIR/<name>.new.png
and OUT_DIR/<name>.diff.png and prints their paths.  With the environment
variable MASS_UPDATE_REFERENCES=1 the new render replaces the reference and
the test passes.  Metric: tests/README.md.
"""
import os
import re
import shlex
import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tools"))
import image_compare  # noqa: E402
import povrun  # noqa: E402

THRESHOLD = 2      # per channel, in 1/255
FAILPERCENT = 0.1  # share of pixels allowed above it: same binary, so near-exact


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    binary, scene, reference, out_root = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3]), Path(sys.argv[4])
    lib_dirs = [a[2:] for a in sys.argv[5:] if a.startswith("+L")]
    name = scene.stem
    options = ["+W160", "+H120"]
    for line in scene.read_text().splitlines():
        m = re.match(r"^\s*//\s*povray-options\s*:(.*)$", line)
        if m:
            options += shlex.split(m.group(1))

    work = out_root / name
    proc = povrun.run(binary, scene, work, lib_dirs, options + ["+Onew.png"])
    rendered = work / "new.png"
    if proc.returncode != 0 or not rendered.exists():
        print("command: " + shlex.join(proc.args))
        print(proc.stderr[-3000:])
        print(f"FAIL {name}: povray exited with status {proc.returncode}")
        return 1

    new_png, diff_png = out_root / f"{name}.new.png", out_root / f"{name}.diff.png"
    for stale in (new_png, diff_png):
        stale.unlink(missing_ok=True)
    if os.environ.get("MASS_UPDATE_REFERENCES") == "1":
        reference.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(rendered, reference)
        print(f"updated reference {reference}")
        return 0
    if not reference.exists():
        shutil.copyfile(rendered, new_png)
        print(f"FAIL {name}: no reference {reference}; new render: {new_png}\n"
              "create it on purpose with: env MASS_UPDATE_REFERENCES=1 ctest -L regression")
        return 1

    ok, message, delta = image_compare.compare(rendered, reference, THRESHOLD, FAILPERCENT)
    if ok:
        print(f"ok {name}: {message}")
        return 0
    shutil.copyfile(rendered, new_png)
    if delta is not None:
        image_compare.write_diff(delta, reference, diff_png, THRESHOLD)
    print(f"FAIL {name}: {message}")
    print(f"  reference: {reference}\n  new:       {new_png}")
    if diff_png.exists():
        print(f"  diff:      {diff_png}")
    return 1


if __name__ == "__main__":
    sys.exit(main())

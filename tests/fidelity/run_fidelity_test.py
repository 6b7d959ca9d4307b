#!/usr/bin/python3
"""Render one upstream scene with our povray and with Debian's, and compare.

    run_fidelity_test.py OURS DEBIAN SCENE OUT_DIR [+LDIR ...] [-- OPTION ...]

Both renders get identical options (160x120, no anti-aliasing, plus the
options after --) and library paths.  They must agree: at most 1 % of the
pixels may differ by more than 2/255 in any channel.  OUT_DIR keeps ours.png
and debian.png, and diff.png when they disagree.
"""
import shlex
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tools"))
import image_compare  # noqa: E402
import povrun  # noqa: E402

THRESHOLD, FAILPERCENT = 2, 1.0
UPSTREAM_VERSION = "3.7.0.10"


def main():
    args = sys.argv[1:]
    extra = args[args.index("--") + 1:] if "--" in args else []
    args = args[:args.index("--")] if "--" in args else args
    if len(args) < 4:
        sys.exit(__doc__)
    ours, debian, scene, out_dir = args[0], args[1], Path(args[2]), Path(args[3])
    lib_dirs = [a[2:] for a in args[4:] if a.startswith("+L")]

    if not Path(debian).exists():
        print(f"FAIL: reference povray {debian} is missing; install Debian's package (tools/setup-debian.sh)")
        return 1
    banner = subprocess.run([debian, "--version"], capture_output=True, text=True, errors="replace")
    if f"POV-Ray {UPSTREAM_VERSION}" not in banner.stdout + banner.stderr:
        print(f"FAIL: {debian} is not POV-Ray {UPSTREAM_VERSION}")
        return 1

    options = ["+W160", "+H120", *extra]
    renders = {}
    for tag, binary in (("ours", ours), ("debian", debian)):
        image = out_dir / f"{tag}.png"
        image.unlink(missing_ok=True)
        proc = povrun.run(binary, scene, out_dir, lib_dirs, options + [f"+O{tag}.png"])
        if proc.returncode != 0 or not image.exists():
            print("command: " + shlex.join(proc.args))
            print(proc.stderr[-3000:])
            print(f"FAIL {scene.name}: {tag} povray exited with status {proc.returncode}")
            return 1
        renders[tag] = image

    diff = out_dir / "diff.png"
    diff.unlink(missing_ok=True)
    ok, message, delta = image_compare.compare(renders["ours"], renders["debian"], THRESHOLD, FAILPERCENT)
    if ok:
        print(f"ok {scene.name}: {message}")
        return 0
    if delta is not None:
        image_compare.write_diff(delta, renders["debian"], diff, THRESHOLD)
    print(f"FAIL {scene.name}: ours and Debian's povray disagree: {message}")
    for path in (*renders.values(), diff):
        if path.exists():
            print(f"  {path}")
    return 1


if __name__ == "__main__":
    sys.exit(main())

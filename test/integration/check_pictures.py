#!/usr/bin/python3
"""Checks the pictures concord_render wrote into a run directory (test_launch_pictures.sh).

    check_pictures.py RUN_DIR --count N --width W --height H --gap G

Every snapshot_<k>_t<time>.png (k = 1..N) and strip.png must exist, be a PNG of the stated size
(the strip: N snapshots side by side, G pixels between two), and not be blank: the standard
deviation of its pixel values above 20 (of 255). In each snapshot the robot must be in the
picture: the robot's shapes are grey (every channel within 16 of the others, none above 215:
not the sky's white) and the floor's checker is blue, so the centre region (the middle 40 % each way, where the camera looks at the
robot) must be at least 5 % grey pixels, and the two bottom corners (floor only) under 1 %.
Prints one line per file; exit status 0 all passed, 1 a check failed, 2 bad usage.
"""

import argparse
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import numpy as np  # noqa: E402

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_size(path):
    """(width, height) from the PNG's IHDR chunk."""
    with open(path, "rb") as f:
        head = f.read(24)
    if len(head) < 24 or head[:8] != PNG_SIGNATURE or head[12:16] != b"IHDR":
        raise ValueError("not a PNG file")
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def grey_share(region):
    r = region.reshape(-1, 3)
    grey = (r.max(axis=1) - r.min(axis=1) < 16) & (r.max(axis=1) < 215)  # not the white sky
    return float(np.mean(grey)) if r.size else 0.0


def check_file(path, width, height, snapshot):
    problems = []
    try:
        size = png_size(path)
    except (OSError, ValueError) as e:
        return [f"{path}: {e}"]
    if size != (width, height):
        problems.append(f"{size[0]} x {size[1]} pixels, not {width} x {height}")
    rgb = np.round(255 * mpimg.imread(path)[..., :3]).astype(int)
    spread = float(rgb.std())
    if spread <= 20:
        problems.append(f"blank: pixel standard deviation {spread:.1f} <= 20")
    line = f"{os.path.basename(path)}: {size[0]} x {size[1]}, pixel std {spread:.1f}"
    if snapshot:
        h, w = rgb.shape[:2]
        centre = grey_share(rgb[int(0.3 * h):int(0.7 * h), int(0.3 * w):int(0.7 * w)])
        corners = max(grey_share(rgb[int(0.75 * h):, :int(0.2 * w)]),
                      grey_share(rgb[int(0.75 * h):, int(0.8 * w):]))
        line += f", grey (robot) share centre {centre:.3f}, bottom corners {corners:.3f}"
        if not (centre >= 0.05 and corners < 0.01):
            problems.append(f"no robot in the centre: grey share {centre:.3f} (needs >= 0.05), "
                            f"bottom corners {corners:.3f} (needs < 0.01)")
    print(line)
    return [f"{path}: {p}" for p in problems]


def main(argv):
    p = argparse.ArgumentParser(prog="check_pictures.py")
    p.add_argument("dir")
    p.add_argument("--count", type=int, required=True)
    p.add_argument("--width", type=int, required=True)
    p.add_argument("--height", type=int, required=True)
    p.add_argument("--gap", type=int, required=True)
    a = p.parse_args(argv)
    problems = []
    snapshots = []
    for k in range(1, a.count + 1):
        found = sorted(glob.glob(os.path.join(a.dir, f"snapshot_{k}_t*.png")))
        if len(found) != 1:
            problems.append(f"snapshot {k}: {len(found)} files snapshot_{k}_t*.png in {a.dir}")
        snapshots += found
    extra = set(glob.glob(os.path.join(a.dir, "snapshot_*.png"))) - set(snapshots)
    if extra:
        problems.append(f"unexpected snapshots: {sorted(extra)}")
    for path in snapshots:
        problems += check_file(path, a.width, a.height, snapshot=True)
    strip = os.path.join(a.dir, "strip.png")
    if os.path.exists(strip):
        problems += check_file(strip, a.count * a.width + (a.count - 1) * a.gap, a.height, False)
    else:
        problems.append(f"{strip}: missing")
    for problem in problems:
        print(f"FAIL: {problem}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

#!/usr/bin/env python3
"""The demo episode's video, side by side: wall time of `cac render` (PNG frames + MP4) for each
anti-aliasing setting in alternating rounds, and the PSNR of every PNG frame against the whole
frame multisampled 4x (the default).

    /usr/bin/python3 bench/video_compare.py [--cac build/apps/cac] [--rounds 3] [--out DIR]

Trains the demo policy first (`cac train --dt 0.01 --seed 1`, scripts/demo.sh) unless
--policy is given. Prints a Markdown table of times (median and per round, ratios to the
reference inside each round) and of PSNR (min / median / max over the frames, and over the
whole episode from the mean squared error). Needs numpy (Debian's python3-numpy)."""

import argparse
import math
import os
import resource
import statistics
import struct
import subprocess
import sys
import time
import zlib

import numpy as np

# name -> extra `cac render` flags; the first is the reference every other is compared with.
VARIANTS = {
    "msaa 4, whole frame (default, reference)": ["--msaa", "4"],
    "msaa 4, edge boxes only (--msaa-edges)": ["--msaa", "4", "--msaa-edges"],
    "msaa 0 (no anti-aliasing)": ["--msaa", "0"],
}
DEMO_FLAGS = ["--seconds", "10", "--fps", "50", "--caption", "CAC-RBF-CT DT 0.01 SEED 1"]


def read_png_rgb(path):
    """H x W x 3 uint8 of an 8-bit RGB PNG; any row filter (the renderer writes filter 0)."""
    data = open(path, "rb").read()
    pos, idat, width, height = 8, [], 0, 0
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind, body = data[pos + 4 : pos + 8], data[pos + 8 : pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour != 2:
                raise ValueError(f"{path}: not 8-bit RGB")
        elif kind == b"IDAT":
            idat.append(body)
    raw = np.frombuffer(zlib.decompress(b"".join(idat)), np.uint8).reshape(height, 1 + 3 * width)
    rows = raw[:, 1:].astype(np.int16)
    if np.any(raw[:, 0] != 0):  # filtered rows: undo them the slow way
        bpp, prev = 3, np.zeros(3 * width, np.int16)
        for y in range(height):
            kind, row = raw[y, 0], rows[y]
            for i in range(3 * width):
                a = row[i - bpp] if i >= bpp else 0
                b = prev[i]
                c = prev[i - bpp] if i >= bpp else 0
                pred = [0, a, b, (a + b) // 2, 0][kind]
                if kind == 4:
                    p = a + b - c
                    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                    pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                row[i] = (row[i] + pred) & 0xFF
            prev = row
    return rows.astype(np.uint8).reshape(height, width, 3)


def psnr(mse):
    return math.inf if mse == 0 else 10.0 * math.log10(255.0**2 / mse)


def run(cmd):
    """Wall and CPU seconds (user + sys of the child and its children: llvmpipe, ffmpeg)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def fmt(x, digits=2):
    return "∞" if math.isinf(x) else f"{x:.{digits}f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cac", default="build/apps/cac")
    ap.add_argument("--policy", help="policy.json (default: train the demo's)")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--out", default="out/video_compare")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    policy = a.policy
    if policy is None:
        train = os.path.join(a.out, "train")
        subprocess.run([a.cac, "train", "--dt", "0.01", "--seed", "1", "--out", train,
                        "--quiet"], check=True, stdout=subprocess.DEVNULL)
        policy = os.path.join(train, "policy.json")

    names = list(VARIANTS)
    times = {n: [] for n in names}
    for r in range(a.rounds):
        # Alternate the order too, so no variant always runs first after the previous one.
        order = names if r % 2 == 0 else names[::-1]
        for n in order:
            k = names.index(n)
            d = os.path.join(a.out, f"v{k}")
            cmd = [a.cac, "render", "--policy", policy, "--out", d, "--video",
                   os.path.join(d, "episode.mp4"), "--quiet"] + DEMO_FLAGS + VARIANTS[n]
            times[n].append(run(cmd))
        print(f"round {r + 1}: " + ", ".join(f"{n.split(' (')[0]} {times[n][-1][0]:.2f} s"
                                             for n in names), file=sys.stderr)

    ref_dir = os.path.join(a.out, "v0")
    frames = sorted(f for f in os.listdir(ref_dir) if f.startswith("frame_"))
    mse = {n: [] for n in names[1:]}
    for f in frames:
        ref = read_png_rgb(os.path.join(ref_dir, f)).astype(np.float64)
        for k, n in enumerate(names[1:], start=1):
            img = read_png_rgb(os.path.join(a.out, f"v{k}", f)).astype(np.float64)
            mse[n].append(float(np.mean((img - ref) ** 2)))

    load = open("/proc/loadavg").read().split()[:3]
    print(f"{len(frames)} frames, {a.rounds} alternating rounds, load average {' '.join(load)} "
          f"at the end\n")
    print("| variant | wall, median (rounds) | / reference, median of rounds | CPU, median |")
    print("|---|---|---|---|")
    ref = times[names[0]]
    for n in names:
        walls = [t[0] for t in times[n]]
        ratios = [t[0] / rt[0] for t, rt in zip(times[n], ref)]
        cpu = statistics.median(t[1] for t in times[n])
        print(f"| {n} | {statistics.median(walls):.2f} s ({', '.join(f'{w:.2f}' for w in walls)}) "
              f"| {statistics.median(ratios):.2f}× ({', '.join(f'{x:.2f}' for x in ratios)}) "
              f"| {cpu:.2f} s |")
    print("\n| variant against the reference | PSNR min | median | max | whole episode |"
          " identical frames |")
    print("|---|---|---|---|---|---|")
    for n in names[1:]:
        p = [psnr(m) for m in mse[n]]
        whole = psnr(statistics.fmean(mse[n]))
        same = sum(1 for m in mse[n] if m == 0)
        print(f"| {n} | {fmt(min(p))} dB | {fmt(statistics.median(p))} dB | {fmt(max(p))} dB "
              f"| {fmt(whole)} dB | {same}/{len(frames)} |")


if __name__ == "__main__":
    main()

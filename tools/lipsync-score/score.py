#!/usr/bin/env python3
"""Scores `mien lipsync --audio X --fps 100 --format json` against phone alignments by
the rule of issue 12: each frame's top viseme mapped to Rhubarb's shapes, exact shape and
openness frame by frame, and p/b/m (a run of touching PP cues) closed when a run with PP
on top overlaps it (±50 ms).

Usage: score.py MIEN_BINARY DIR...   (every NAME.wav with a NAME.TextGrid in each DIR)

The reference visemes come from mien itself (`--phonemes NAME.TextGrid --visemes`), so
phones map to visemes by mien's own tables.
"""
import json
import pathlib
import subprocess
import sys

SHAPE = {"sil": "X", "PP": "A", "FF": "G", "aa": "D", "E": "C", "ih": "B", "oh": "E", "ou": "F"}
for v in ("TH", "DD", "kk", "CH", "SS", "nn", "RR"):
    SHAPE[v] = "B"
FPS = 100


def openness(s):
    return 0 if s in "AX" else (2 if s in "CD" else 1)


def reference(mien, grid, wav):
    out = subprocess.run([mien, "lipsync", "--phonemes", grid, "--audio", wav, "--visemes"],
                         capture_output=True, text=True, check=True).stdout
    rows = []
    for line in out.splitlines()[1:]:
        a, b, v = line.split()
        rows.append((float(a), float(b), v))
    return rows


def frames(mien, wav):
    out = subprocess.run([mien, "lipsync", "--audio", wav, "--fps", str(FPS), "--format", "json"],
                         capture_output=True, text=True, check=True).stdout
    return [max(f["visemes"].items(), key=lambda kv: kv[1])[0] for f in json.loads(out)["frames"]]


def score(mien, grid, wav):
    ref = reference(mien, grid, wav)
    track = frames(mien, wav)
    n = exact = opened = 0
    for i, v in enumerate(track):
        t = i / FPS
        truth = next((r[2] for r in ref if r[0] <= t < r[1]), None)
        if truth is None:
            continue
        n += 1
        exact += SHAPE[truth] == SHAPE[v]
        opened += openness(SHAPE[truth]) == openness(SHAPE[v])
    pp = [i / FPS for i, v in enumerate(track) if v == "PP"]
    # Touching PP cues are one closure (TIMIT's closure and release, "bcl b").
    bil = []
    for r in ref:
        if r[2] != "PP":
            continue
        if bil and r[0] <= bil[-1][1] + 1e-9:
            bil[-1] = (bil[-1][0], max(bil[-1][1], r[1]), "PP")
        else:
            bil.append(r)
    closed = sum(any(r[0] - 0.05 <= t <= r[1] + 0.05 for t in pp) for r in bil)
    return n, exact, opened, len(bil), closed


def main():
    mien = sys.argv[1]
    total = [0] * 5
    print(f"{'clip':<24} frames  exact %  openness %  p/b/m")
    for d in sys.argv[2:]:
        for wav in sorted(pathlib.Path(d).glob("*.wav")):
            grid = wav.with_suffix(".TextGrid")
            if not grid.exists():
                continue
            s = score(mien, str(grid), str(wav))
            total = [a + b for a, b in zip(total, s)]
            print(f"{wav.stem:<24} {s[0]:>6}  {100 * s[1] / s[0]:>7.1f}  {100 * s[2] / s[0]:>10.1f}  {s[4]}/{s[3]}")
    n = total[0]
    print(f"{'all':<24} {n:>6}  {100 * total[1] / n:>7.1f}  {100 * total[2] / n:>10.1f}  {total[4]}/{total[3]}")


if __name__ == "__main__":
    main()

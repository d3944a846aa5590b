#!/usr/bin/env python3
"""Diagnoses the audio-only fallback from the frame dump of the accuracy test
(`MIEN_CONFUSION_OUT=FILE cargo test -p mien-speech --test audio_only_accuracy`): lines
"CLIP FRAME TRUTH PREDICTED REFERENCE-VISEME", the first two in Rhubarb's shape letters
(openness.py breaks the frames down by the reference viseme).

Usage: confusion.py DUMP [CLIP-PREFIX...]

Per clip and in all: the analyser's exact and openness agreement, the same for "our
voice detector alone" (the analyser's silent frames closed, every other frame B) and for
a perfect voice detector with B, and the confusion matrix (rows truth, columns
predicted), so that voice-detection error and class error can be told apart.
"""
import collections
import sys

SHAPES = "XABCDEFG"


def openness(s):
    return 0 if s in "AX" else (2 if s in "CD" else 1)


def summary(rows):
    n = len(rows)
    if n == 0:
        return None
    ex = sum(t == p for t, p in rows) / n * 100
    op = sum(openness(t) == openness(p) for t, p in rows) / n * 100
    vad = [(t, "X" if p == "X" else "B") for t, p in rows]
    vex = sum(t == p for t, p in vad) / n * 100
    vop = sum(openness(t) == openness(p) for t, p in vad) / n * 100
    perf = [(t, "X" if t == "X" else "B") for t, _ in rows]
    pex = sum(t == p for t, p in perf) / n * 100
    pop = sum(openness(t) == openness(p) for t, p in perf) / n * 100
    return n, ex, op, vex, vop, pex, pop


def matrix(rows):
    c = collections.Counter(rows)
    lines = ["truth\\pred " + " ".join(f"{s:>5}" for s in SHAPES)]
    for t in SHAPES:
        total = sum(c[(t, p)] for p in SHAPES)
        if total:
            lines.append(f"{t:>10} " + " ".join(f"{c[(t, p)]:>5}" for p in SHAPES))
    return "\n".join(lines)


def main():
    by_clip = collections.defaultdict(list)
    for line in open(sys.argv[1]):
        clip, _, t, p = line.split()[:4]
        by_clip[clip].append((t, p))
    prefixes = sys.argv[2:]
    print(f"{'clip':<18} frames  exact  open | ourVAD+B exact open | perfectVAD+B exact open")
    everything = []
    for clip in sorted(by_clip):
        if prefixes and not any(clip.startswith(x) for x in prefixes):
            continue
        rows = by_clip[clip]
        everything += rows
        n, ex, op, vex, vop, pex, pop = summary(rows)
        print(f"{clip:<18} {n:>6} {ex:>6.1f} {op:>5.1f} | {vex:>14.1f} {vop:>4.1f} | {pex:>18.1f} {pop:>4.1f}")
    n, ex, op, vex, vop, pex, pop = summary(everything)
    print(f"{'all':<18} {n:>6} {ex:>6.1f} {op:>5.1f} | {vex:>14.1f} {vop:>4.1f} | {pex:>18.1f} {pop:>4.1f}")
    print(matrix(everything))


if __name__ == "__main__":
    main()

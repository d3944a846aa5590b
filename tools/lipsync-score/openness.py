#!/usr/bin/env python3
"""Which reference frames are open, and what the audio-only fallback shows on them.

Reads the frame dump of the accuracy test
(`MIEN_CONFUSION_OUT=FILE cargo test -p mien-speech --test audio_only_accuracy`): lines
"CLIP FRAME TRUTH PREDICTED REFERENCE-VISEME", the first two in Rhubarb's shape letters.

Usage: openness.py DUMP [CLIP-PREFIX...]

Prints, per reference viseme (from mien's phone tables), its openness class (closed
{A, X}, mid {B, E, F, G, H}, open {C, D}), its frames, and the shares of them the
analyser showed closed, mid and open; then the share of vowel frames that are open, and
the openness agreement of three rules that are given the reference's silences, or its
silences and its vowels: every other frame mid-open ("perfect voice detector + B"), and
vowels open, consonants mid ("perfect vowel detector, vowels open"), so that it shows
how much a voice detector, and a vowel detector without vowel classes, could reach.
"""
import collections
import sys

VOWELS = {"aa", "E", "ih", "oh", "ou"}
NAMES = ["closed", "mid", "open"]


def openness(s):
    return 0 if s in "AX" else (2 if s in "CD" else 1)


def agreement(rows, rule):
    return sum(openness(t) == rule(t, v) for t, _, v in rows) / len(rows) * 100


def main():
    rows = []
    prefixes = sys.argv[2:]
    for line in open(sys.argv[1]):
        fields = line.split()
        if len(fields) < 5:
            sys.exit("the dump has no reference visemes: rerun the accuracy test to write it")
        clip, _, t, p, v = fields[:5]
        if prefixes and not any(clip.startswith(x) for x in prefixes):
            continue
        rows.append((t, p, v))
    if not rows:
        sys.exit("no frames")
    by_viseme = collections.defaultdict(list)
    for t, p, v in rows:
        by_viseme[v].append((t, p))
    print(f"{'reference':<10} {'class':<7} {'frames':>6}  shown closed / mid / open")
    for v in sorted(by_viseme, key=lambda v: -len(by_viseme[v])):
        frames = by_viseme[v]
        classes = collections.Counter(openness(t) for t, _ in frames)
        cls = NAMES[classes.most_common(1)[0][0]]
        shown = collections.Counter(openness(p) for _, p in frames)
        shares = " / ".join(f"{shown[k] / len(frames) * 100:5.1f}" for k in range(3))
        print(f"{v:<10} {cls:<7} {len(frames):>6}  {shares}")
    vowels = [(t, p) for t, p, v in rows if v in VOWELS]
    if vowels:
        open_share = sum(openness(t) == 2 for t, _ in vowels) / len(vowels) * 100
        print(f"vowel frames: {len(vowels)}, open {open_share:.1f} %")
    analyser = sum(openness(t) == openness(p) for t, p, _ in rows) / len(rows) * 100
    print(f"openness agreement over {len(rows)} frames: analyser {analyser:.1f} %")
    silent = lambda t: t == "X"  # noqa: E731
    rules = [
        ("perfect voice detector + B", lambda t, v: 0 if silent(t) else 1),
        (
            "perfect vowel detector, vowels open",
            lambda t, v: 0 if silent(t) else (2 if v in VOWELS else 1),
        ),
    ]
    for name, rule in rules:
        print(f"  {name}: {agreement(rows, rule):.1f} %")


if __name__ == "__main__":
    main()

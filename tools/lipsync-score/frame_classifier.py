#!/usr/bin/env python3
"""How far a learned frame classifier of openness gets, and how well it travels.

Reads frame dumps of the accuracy test (`MIEN_CONFUSION_OUT=FILE MIEN_TUNING_DIR=DIR
cargo test -p mien-speech --test audio_only_accuracy the_fallback_on_a_tuning_set`)
and the recordings they were made from, measures each frame's spectral shape (the
level of 8 bands, 100 Hz to 8 kHz, under the frame's total), its level under the clip's
95th percentile and under its loudest neighbour within 0.15 s, at five offsets from -40
to +40 ms, and fits a three-class (closed, mid, open) logistic regression on one set,
scoring its openness agreement on the others next to the analyser's own.

Usage: frame_classifier.py TRAIN_DUMP:TRAIN_ROOT TEST_DUMP:TEST_ROOT...
A ROOT holds the recordings as the dump names them: NAME.wav, or SPEAKER/UTTERANCE.wav
for a dump of a TIMIT tree (names SPEAKER_UTTERANCE). Needs numpy. Nothing here is
shipped: the fallback stays a hand-made rule (see the README's speech section).
"""
import collections
import os
import sys
import wave

import numpy as np

EDGES = [100, 300, 500, 700, 1000, 1500, 2500, 4000, 8000]


def wav_of(root, clip):
    flat = os.path.join(root, clip + ".wav")
    if os.path.exists(flat):
        return flat
    speaker, utterance = clip.split("_", 1)
    return os.path.join(root, speaker, utterance + ".wav")


def openness(shape):
    return 0 if shape in "AX" else (2 if shape in "CD" else 1)


def features(path):
    w = wave.open(path)
    if w.getnchannels() != 1 or w.getsampwidth() != 2:
        sys.exit(f"{path}: expected 16-bit mono")
    rate = w.getframerate()
    x = np.frombuffer(w.readframes(w.getnframes()), dtype=np.int16).astype(float) / 32768
    hop, win = rate // 100, int(0.03 * rate)
    n = len(x) // hop + 1
    padded = np.concatenate([np.zeros(win), x, np.zeros(win)])
    hann = np.hanning(win)
    freqs = np.fft.rfftfreq(win, 1 / rate)
    masks = [(freqs >= a) & (freqs < b) for a, b in zip(EDGES[:-1], EDGES[1:])]
    bands = []
    for i in range(n):
        start = i * hop + win - win // 2
        power = np.abs(np.fft.rfft(padded[start:start + win] * hann)) ** 2
        bands.append([10 * np.log10(power[m].sum() + 1e-10) for m in masks])
    bands = np.array(bands)
    total = 10 * np.log10((10 ** (bands / 10)).sum(1))
    local = np.array([total[i] - total[max(0, i - 15):i + 16].max() for i in range(n)])
    base = np.hstack([bands - total[:, None], (total - np.percentile(total, 95))[:, None], local[:, None]])
    return np.hstack([np.roll(base, k, axis=0) for k in (-4, -2, 0, 2, 4)])


def load(spec):
    dump, root = spec.split(":", 1)
    clips = collections.defaultdict(list)
    for line in open(dump):
        clip, frame, truth, shown = line.split()[:4]
        clips[clip].append((int(frame), openness(truth), openness(shown)))
    xs, ys, shown = [], [], []
    for clip, rows in sorted(clips.items()):
        f = features(wav_of(root, clip))
        for frame, truth, predicted in rows:
            if frame < len(f):
                xs.append(f[frame])
                ys.append(truth)
                shown.append(predicted)
    return np.array(xs), np.array(ys), np.array(shown)


def fit(x, y, iterations=600, rate=0.5, l2=1e-3):
    mu, sd = x.mean(0), x.std(0) + 1e-6
    design = lambda v: np.hstack([(v - mu) / sd, np.ones((len(v), 1))])
    a, onehot = design(x), np.eye(3)[y]
    w = np.zeros((a.shape[1], 3))
    for _ in range(iterations):
        z = a @ w
        z -= z.max(1, keepdims=True)
        p = np.exp(z)
        p /= p.sum(1, keepdims=True)
        w -= rate * (a.T @ (p - onehot) / len(a) + l2 * w)
    return lambda v: (design(v) @ w).argmax(1)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    x, y, shown = load(sys.argv[1])
    classify = fit(x, y)
    print(f"{'set':<40} frames  analyser  classifier (openness %)")
    for spec in sys.argv[1:]:
        x, y, shown = load(spec)
        tag = spec.split(":", 1)[0] + (" (trained on)" if spec == sys.argv[1] else "")
        print(f"{tag:<40} {len(y):>6}  {100 * (shown == y).mean():>8.1f}  {100 * (classify(x) == y).mean():>10.1f}")


if __name__ == "__main__":
    main()

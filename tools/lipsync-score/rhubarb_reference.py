#!/usr/bin/env python3
"""The analyser's frames scored against a second reference: the phones mapped to mouth
shapes by Rhubarb Lip Sync's own phone table (its animation rules' shape sets, as
tabulated in the reference notes: schwa {B, C}, ɚ/ɝ E, L H when 20 cs or longer, AH C
under 20 cs and D from it, diphthongs split 60/40), instead of by mien's viseme tables.

How much the openness figure owes to the reference's convention: mien's tables count
the schwa and ɚ open, Rhubarb's mid. Reads the frame dump of the accuracy test
(`MIEN_CONFUSION_OUT=FILE MIEN_TUNING_DIR=DIR cargo test -p mien-speech --test
audio_only_accuracy the_fallback_on_a_tuning_set`, or the human clips' own run) and
each clip's alignment: NAME.TextGrid (a tier named phone or phones, IPA or ARPAbet) or
SPEAKER/UTTERANCE.phn of a TIMIT tree.

Usage: rhubarb_reference.py DUMP ROOT

Prints, for the schwa read as C and as B, exact shape and openness against the first
shape of each phone's set and against any shape of it, with the perfect-voice-detector
baseline (closed in silence, B elsewhere) under the same reference.
"""
import collections
import os
import re
import sys

SILENCE = {"", "sil", "sp", "spn", "pau", "h#", "epi", "<sil>"}
# Phones with one shape (IPA and ARPAbet/TIMIT, stress digits dropped).
ONE = {
    "ɑ": "D", "ɒ": "D", "a": "D", "AA": "D", "æ": "C", "AE": "C", "ɛ": "C", "e": "C", "EH": "C",
    "ɔ": "E", "AO": "E", "o": "E", "œ": "E", "ɝ": "E", "ɚ": "E", "ɜ": "E", "ER": "E", "AXR": "E",
    "ɪ": "B", "ɨ": "B", "i": "B", "IH": "B", "IX": "B", "IY": "B",
    "ʊ": "F", "u": "F", "ʉ": "F", "y": "F", "UH": "F", "UW": "F", "UX": "F", "w": "F", "W": "F",
    "p": "A", "b": "A", "m": "A", "P": "A", "B": "A", "M": "A", "EM": "A", "PCL": "A", "BCL": "A", "PT": "A",
    "f": "G", "v": "G", "F": "G", "V": "G",
}
# Diphthongs: the first shape for 60 % of the phone, the second after.
SPLIT = {
    "eɪ": "CB", "EY": "CB", "aɪ": "CB", "aj": "CB", "AY": "CB", "oʊ": "EF", "OW": "EF",
    "aʊ": "CE", "AW": "CE", "ɔɪ": "EB", "OY": "EB",
}
# Consonants Rhubarb lets take several shapes (the first is its usual one).
SETS = {
    "θ": "BF", "ð": "BF", "TH": "BF", "DH": "BF", "t": "BF", "d": "BF", "tʲ": "BF", "ɾ": "BF",
    "T": "BF", "D": "BF", "TCL": "BF", "DCL": "BF", "DX": "BF",
    "n": "BCFH", "N": "BCFH", "EN": "BCFH", "NX": "BCFH", "l": "BEFH", "ɫ": "BEFH", "L": "BEFH", "EL": "BEFH",
    "k": "BCEFH", "ɡ": "BCEFH", "g": "BCEFH", "K": "BCEFH", "G": "BCEFH", "KCL": "BCEFH", "GCL": "BCEFH",
    "ŋ": "BCEF", "NG": "BCEF", "ENG": "BCEF",
    "tʃ": "BF", "dʒ": "BF", "ʃ": "BF", "ʒ": "BF", "CH": "BF", "JH": "BF", "SH": "BF", "ZH": "BF",
    "s": "BF", "z": "BF", "S": "BF", "Z": "BF", "ɹ": "BEF", "r": "BEF", "R": "BEF", "j": "BCF", "Y": "BCF",
    "h": "ABCDEFGH", "ɦ": "ABCDEFGH", "HH": "ABCDEFGH", "HV": "ABCDEFGH", "ʔ": "ABCDEFGH", "Q": "ABCDEFGH",
}
SCHWA = {"ə", "AX", "AX-H"}


def textgrid_tiers(path):
    text = re.sub(r"\[\d+\]", "", open(path, encoding="utf-8").read())
    tokens = re.findall(r'"(?:[^"]|"")*"|-?\d+(?:\.\d+)?(?:[eE]-?\d+)?', text)
    tokens = [t[1:-1] if t.startswith('"') else float(t) for t in tokens]
    tiers, i = {}, 0
    while i < len(tokens):
        if tokens[i] == "IntervalTier":
            name, count, j = tokens[i + 1], int(tokens[i + 4]), i + 5
            tiers[name] = [(tokens[j + 3 * k], tokens[j + 3 * k + 1], tokens[j + 3 * k + 2]) for k in range(count)]
            i = j + 3 * count
        else:
            i += 1
    return tiers


def intervals(root, clip):
    grid = os.path.join(root, clip + ".TextGrid")
    if os.path.exists(grid):
        tiers = textgrid_tiers(grid)
        name = next((n for n in ("phones", "phone") if n in tiers), None)
        if name is None:
            sys.exit(f"{grid}: no tier named phone or phones")
        return tiers[name]
    speaker, utterance = clip.split("_", 1)
    rows = [line.split() for line in open(os.path.join(root, speaker, utterance + ".phn")) if line.strip()]
    return [(int(a) / 16000, int(b) / 16000, p) for a, b, p in rows]


def shape_at(interval, t, schwa):
    start, end, phone = interval
    p = re.sub(r"\d$", "", phone.strip().replace("ː", ""))
    p = p if p in ONE or p in SPLIT or p in SETS or p in SCHWA or p in ("ʌ", "ɐ") else p.upper()
    length = end - start
    if p.lower() in SILENCE or p in SILENCE:
        return "X", "X"
    if p in ("ʌ", "ɐ", "AH"):
        s = "C" if length < 0.2 else "D"
        return s, s
    if p in SCHWA:
        return schwa, "BC"
    if p in ("l", "ɫ", "L", "EL") and length >= 0.2:
        return "H", "H"
    if p in ONE:
        return ONE[p], ONE[p]
    if p in SPLIT:
        s = SPLIT[p][0] if t < start + 0.6 * length else SPLIT[p][1]
        return s, s
    if p in SETS:
        return SETS[p][0], SETS[p]
    sys.exit(f"no Rhubarb shape for the phone {phone!r}")


def openness(s):
    return 0 if s in "AX" else (2 if s in "CD" else 1)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    shown = collections.defaultdict(dict)
    for line in open(sys.argv[1]):
        clip, frame, _, predicted = line.split()[:4]
        shown[clip][int(frame)] = predicted
    for schwa in ("C", "B"):
        n = exact = opened = exact_set = opened_set = base_exact = base_opened = 0
        for clip, frames in shown.items():
            ivs = intervals(sys.argv[2], clip)
            for frame, p in frames.items():
                t = frame / 100
                interval = next((iv for iv in ivs if iv[0] <= t < iv[1]), None)
                if interval is None:
                    continue
                first, allowed = shape_at(interval, t, schwa)
                baseline = "X" if first == "X" else "B"
                n += 1
                exact += p == first
                opened += openness(p) == openness(first)
                exact_set += p in allowed
                opened_set += openness(p) in {openness(a) for a in allowed}
                base_exact += baseline == first
                base_opened += openness(baseline) == openness(first)
        pct = lambda k: 100 * k / n
        print(f"schwa {schwa}: {n} frames; first shape: exact {pct(exact):.1f} %, openness {pct(opened):.1f} % "
              f"(baseline {pct(base_exact):.1f} / {pct(base_opened):.1f}); any shape of the set: exact "
              f"{pct(exact_set):.1f} %, openness {pct(opened_set):.1f} %")


if __name__ == "__main__":
    main()

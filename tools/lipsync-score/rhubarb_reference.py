#!/usr/bin/env python3
"""The analyser's frames scored against a second reference: the phones mapped to mouth
shapes by Rhubarb Lip Sync's own phone table (its animation rules' shape sets, as
tabulated in the reference notes: schwa {B, C}, ɚ/ɝ E, L H when 20 cs or longer, AH C
under 20 cs and D from it, diphthongs split 60/40), instead of by mien's viseme tables.

How much the openness figure owes to the reference's convention: mien's tables count
the schwa and ɚ open, Rhubarb's mid. Reads the frame dump of the accuracy test
(`MIEN_CONFUSION_OUT=FILE MIEN_TUNING_DIR=DIR cargo test -p mien-speech --test
audio_only_accuracy the_fallback_on_a_tuning_set`, or the human clips' own run) and
each clip's alignment, NAME.TextGrid or SPEAKER/UTTERANCE.phn of a TIMIT tree, as mien
reads it (`mien lipsync --phonemes FILE --cues --format json`: its phones in IPA,
ARPAbet or TIMIT's set).

Usage: rhubarb_reference.py MIEN_BINARY DUMP ROOT

Prints, for the schwa read as C and as B, exact shape and openness against the first
shape of each phone's set and against any shape of it, with the perfect-voice-detector
baseline (closed in silence, B elsewhere) under the same reference.
"""
import collections
import json
import os
import re
import subprocess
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


def intervals(mien, root, clip):
    """The clip's phones as mien reads them: (start, end, symbol) per cue."""
    path = os.path.join(root, clip + ".TextGrid")
    if not os.path.exists(path):
        speaker, utterance = clip.split("_", 1)
        path = os.path.join(root, speaker, utterance + ".phn")
    out = subprocess.run([mien, "lipsync", "--phonemes", path, "--cues", "--format", "json"],
                         capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(out.stderr.strip())
    return [(c["start_s"], c["end_s"], c["symbol"]) for c in json.loads(out.stdout)["cues"]]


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
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    mien, dump, root = sys.argv[1:]
    shown = collections.defaultdict(dict)
    for line in open(dump):
        clip, frame, _, predicted = line.split()[:4]
        shown[clip][int(frame)] = predicted
    phones = {}
    for schwa in ("C", "B"):
        n = exact = opened = exact_set = opened_set = base_exact = base_opened = 0
        for clip, frames in shown.items():
            if clip not in phones:
                phones[clip] = intervals(mien, root, clip)
            ivs = phones[clip]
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

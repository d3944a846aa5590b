#!/usr/bin/env python3
"""Makes a scoring set of Festival voices built from human recordings: each line of
`festival/LANG.txt` spoken by each of the language's voices, as OUT/VOICE/NNN.wav with
OUT/VOICE/NNN.TextGrid (a `phones` tier: the synthesiser's own segments, exact, in
ARPAbet for English and in IPA otherwise).

Festival's diphone voices (kal, ked, Italian lp and pc, Finnish lj and mv) concatenate
units cut from one speaker's recordings, and its HTS voices (slt, Catalan ona) are
statistical models trained on one speaker's speech: their spectra are nearer to human
speech than espeak-ng's formant synthesis, and their phone timing is exact. The
accuracy test scores them (`MIEN_TUNING_DIR=OUT/VOICE`).

Needs Debian's festival, festvox-kallpc16k, festvox-kdlpc16k, festvox-us-slt-hts,
festvox-italp16k, festvox-itapc16k, festvox-suopuhe-lj, festvox-suopuhe-mv and
festvox-ca-ona-hts.

Usage: festival_voices.py OUT
"""
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
VOICES = {
    "en": ["kal_diphone", "ked_diphone", "cmu_us_slt_arctic_hts"],
    "it": ["lp_diphone", "pc_diphone"],
    "fi": ["suo_fi_lj_diphone", "hy_fi_mv_diphone"],
    "ca": ["upc_ca_ona_hts"],
}
SILENCE = {"", "#", "pau", "h#", "sil"}
# The Italian, Finnish and Catalan voices' phones (SAMPA-like; a stress digit after a
# phone dropped, ":" long; Finnish @ is ä and 7 is ö) in IPA; a phone of one lower-case
# letter not listed is the same letter in IPA.
IPA = {
    "E": "ɛ", "O": "ɔ", "@": "æ", "ax": "ə", "S": "ʃ", "Z": "ʒ", "tS": "tʃ", "dZ": "dʒ",
    "ts": "ts", "dz": "dz", "J": "ɲ", "L": "ʎ", "N": "ŋ", "ng": "ŋ", "rr": "r",
    "7": "ø",
}


def ipa(phone):
    """One voice phone in IPA (stress digits dropped, ':' as length)."""
    base = re.sub(r"(?<=[^\d])\d$", "", phone)
    long = base.endswith(":")
    base = base.rstrip(":")
    if base in IPA:
        out = IPA[base]
    elif len(base) == 1 and base.isalpha() and base.islower():
        out = base
    else:
        sys.exit(f"festival_voices.py: no IPA for the phone {phone!r}")
    return out + ("ː" if long else "")


def textgrid(segments, path, english):
    """Writes (end_s, phone) segments as a TextGrid with one `phones` tier."""
    intervals, start = [], 0.0
    for end, phone in segments:
        if end <= start:
            continue
        if phone in SILENCE:
            text = ""
        else:
            text = phone.upper() if english else ipa(phone)
        intervals.append((start, end, text))
        start = end
    lines = [
        'File type = "ooTextFile"', 'Object class = "TextGrid"', "", "xmin = 0",
        f"xmax = {start}", "tiers? <exists>", "size = 1", "item []:", "    item [1]:",
        '        class = "IntervalTier"', '        name = "phones"', "        xmin = 0",
        f"        xmax = {start}", f"        intervals: size = {len(intervals)}",
    ]
    for k, (a, b, text) in enumerate(intervals):
        lines += [f"        intervals [{k + 1}]:", f"            xmin = {a}",
                  f"            xmax = {b}", f'            text = "{text}"']
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    for lang, voices in VOICES.items():
        with open(os.path.join(HERE, "festival", f"{lang}.txt"), encoding="utf-8") as f:
            texts = [t.strip() for t in f if t.strip()]
        for voice in voices:
            folder = os.path.join(out, voice)
            os.makedirs(folder, exist_ok=True)
            script = [f"(voice_{voice})"]
            for k, text in enumerate(texts):
                t = text.replace("\\", "").replace('"', "'")
                stem = os.path.join(folder, f"{k:03d}")
                script.append(f'(set! u (SynthText "{t}"))(utt.save.wave u "{stem}.wav" \'riff)'
                              f'(utt.save.segs u "{stem}.segs")')
            scm = os.path.join(folder, "lines.scm")
            # Festival reads its scripts as ISO 8859-1.
            with open(scm, "w", encoding="latin-1") as f:
                f.write("\n".join(script) + "\n")
            subprocess.run(["festival", "-b", scm], check=True, capture_output=True)
            os.remove(scm)
            for k in range(len(texts)):
                stem = os.path.join(folder, f"{k:03d}")
                segments = []
                with open(stem + ".segs", encoding="latin-1") as f:
                    for line in f:
                        w = line.split()
                        if len(w) == 3:
                            segments.append((float(w[0]), w[2]))
                textgrid(segments, stem + ".TextGrid", lang == "en")
                os.remove(stem + ".segs")
            print(f"{voice}: {len(texts)} lines in {folder}", file=sys.stderr)


if __name__ == "__main__":
    main()

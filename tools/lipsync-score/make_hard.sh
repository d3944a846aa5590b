#!/bin/sh
# Makes the harder copies of the demo voices that the README's speech table scores
# (or of every NAME.wav with a NAME.TextGrid in DIR, such as the human clips): each
# line with white noise mixed in, 26 dB quieter, and reverberant, in
# OUT/{noise,quiet,reverb}/ with the line's own TextGrid (the timing is unchanged).
# Needs sox; -R makes its noise the same on every run.
# Usage: tools/lipsync-score/make_hard.sh OUT [DIR]
set -eu
out=${1:?usage: make_hard.sh OUT [DIR]}
voices=${2:-$(dirname "$0")/../../assets/voices}
mkdir -p "$out/noise" "$out/quiet" "$out/reverb"
for wav in "$voices"/*.wav; do
    name=$(basename "$wav" .wav)
    [ -f "$voices/$name.TextGrid" ] || continue
    sox -R -m "$wav" "|sox -R $wav -p synth whitenoise vol 0.03" "$out/noise/$name.wav"
    sox -R "$wav" "$out/quiet/$name.wav" vol 0.05
    sox -R "$wav" "$out/reverb/$name.wav" reverb 50 50 80
    for v in noise quiet reverb; do cp "$voices/$name.TextGrid" "$out/$v/"; done
done

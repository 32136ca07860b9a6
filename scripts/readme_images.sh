#!/usr/bin/env bash
# Regenerates the pictures the README shows (docs/images/): the three models in their zero pose,
# one left|right frame pair of each stereo scenario, and a headless-Chromium screenshot of the
# demo's HTML check report. Needs a display (runs itself under xvfb-run when there is none),
# ImageMagick (montage) and Chromium; as root, missing Debian packages are installed.
# Usage: scripts/readme_images.sh
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ -z "${DISPLAY:-}" ]]; then
  "$here/scripts/setup.sh" "$here/build" Release
  exec xvfb-run -a -s "-screen 0 1280x1024x24" "$0" "$@"
fi
if [[ $EUID -eq 0 ]]; then
  missing=()
  command -v /usr/bin/montage >/dev/null || missing+=(imagemagick)
  command -v chromium >/dev/null || missing+=(chromium)
  if ((${#missing[@]})); then apt-get install -y --no-install-recommends "${missing[@]}"; fi
fi
mmmsim="$here/build/cli/mmmsim"
images="$here/docs/images"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$images"

for model in mmm armar3 hmc; do
  "$mmmsim" render-model "$model" --out "$images/model_$model.png" --width 360 --pixels-high 480
done

# One pair from the middle of each stereo scenario, left | right, as a JPEG (the noisy PNGs are
# ~450 kB each; the pictures only illustrate).
for scenario in "$here"/scenarios/stereo/*.json; do
  name="$(basename "$scenario" .json)"
  "$mmmsim" render "$scenario" --out "$work/$name" --quiet
  frames=$(ls "$work/$name/left" | wc -l)
  frame=$(printf '%06d.png' $((frames / 2)))
  /usr/bin/montage "$work/$name/left/$frame" "$work/$name/right/$frame" -tile 2x1 -geometry +2+0 \
    -quality 85 "$images/stereo_$name.jpg"
done

"$here/build/cli/mmmsim" scenario motion "$here/scenarios/data/touch_head.json" --out "$work/motion.txt"
"$mmmsim" check --robot armar3 --from mmm "$work/motion.txt" --report "$work/report.json" \
  --html "$work/report.html" >/dev/null || true
chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1100,1500 \
  --screenshot="$images/check_report.png" "file://$work/report.html" 2>/dev/null
echo "readme_images.sh: wrote $(ls "$images" | wc -l) pictures to $images"

#!/usr/bin/env bash
# The README's demo command: install what is missing, build, then the main job — train CAC on
# the Bullet cart-pole (dt 0.01, seed 1) and render the learned policy's episode to an MP4.
# The learner is `cac train`'s default, `cac-rbf-boot-ct` (CAC with a local code of the pole's
# state for the actor and a bootstrapped critic trace: no slow mode and no slow tail,
# docs/results.md §2, §5); the paper's preset is `--algo cac`.
# Environment: CAC_DEMO_OUT (default out/demo), CAC_BUILD_DIR (default build).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
CAC_TARGET=cac scripts/build.sh
BUILD_DIR=${CAC_BUILD_DIR:-build}
CAC="$BUILD_DIR/apps/cac"
OUT=${CAC_DEMO_OUT:-out/demo}
mkdir -p "$OUT"

echo "demo: physics validation (Bullet against closed forms)"
"$CAC" validate --out "$OUT/validate" --overwrite | tail -n 3

echo "demo: training CAC (cac-rbf-boot-ct, the default) on the cart-pole (dt 0.01 s, seed 1)"
"$CAC" train --dt 0.01 --seed 1 --out "$OUT/train" --overwrite  # the demo replaces its own last run
grep -E '"(success|epochs_to_success|wall_s)"' "$OUT/train/result.json" | tr -d ' ,' | sed 's/^/demo:   /'

echo "demo: rendering 10 s of the learned policy (exploration off)"
"$CAC" render --overwrite --policy "$OUT/train/policy.json" --out "$OUT/frames" --seconds 10 --fps 50 \
  --video "$OUT/episode.mp4" --caption "CAC-RBF-BOOT-CT DT 0.01 SEED 1"
cp "$OUT/train/learning_curve.png" "$OUT/learning_curve.png" 2>/dev/null || true

cat <<EOT
demo: done. Results in $OUT/:
  episode.mp4          the learned policy balancing the pole (10 s, 50 fps)
  frames/              its PNG frames and episode.csv (t, state, action per frame)
  learning_curve.png   balance time per epoch during training
  train/               result.json, epochs.csv, policy.json, config.json (reproduce with:
                       $CAC train --config $OUT/train/config.json --out DIR)
  validate/            validation.csv of the physics checks
EOT

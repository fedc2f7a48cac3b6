#!/usr/bin/env bash
# Fails if a module includes what its layer must not: Bullet outside sim/, GL outside render/,
# or core/ including sim/, tasks/, render/ or apps/.
set -u
root=${1:-.}
cd "$root" || exit 2
status=0
srcs() { find "$@" -type f \( -name '*.h' -o -name '*.cpp' \) 2>/dev/null; }
bullet=$(srcs core tasks render apps tests bench | xargs grep -lE '#include *[<"](bt[A-Z]|Bullet|LinearMath|BulletDynamics)' 2>/dev/null | grep -v '^tests/sim/' | grep -v '^bench/sim_' || true)
if [ -n "$bullet" ]; then echo "Bullet headers outside sim/: $bullet"; status=1; fi
gl=$(srcs core sim tasks apps | xargs grep -lE '#include *[<"]GL/' 2>/dev/null || true)
if [ -n "$gl" ]; then echo "GL headers outside render/: $gl"; status=1; fi
up=$(srcs core | xargs grep -lE '#include *"(sim|tasks|render|apps)/' 2>/dev/null || true)
if [ -n "$up" ]; then echo "core/ includes a higher layer: $up"; status=1; fi
[ $status -eq 0 ] && echo "layering ok"
exit $status

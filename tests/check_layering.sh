#!/usr/bin/env bash
# The layers and the only edges allowed between them, checked two ways: every
# #include "cac/M/..." in module X must name an allowed M, and each module's CMake target must
# link exactly its allowed cac_* modules. Also: Bullet headers only in sim/, GL headers only in
# render/, mpi.h only in the MPI plugin; and one spelling of a project include, "cac/M/...",
# as installed (a module's own header too; the Python module's and the tests' private helpers
# by their path from the including file, never upwards out of python/).
set -u
root=${1:-.}
cd "$root" || exit 2
status=0

# module: the modules it may use (itself implied). apps may use everything.
declare -A allowed=(
  [base]=""
  [core]="base"
  [sim]="base"
  [tasks]="base core sim"
  [render]="base sim"
  [apps]="base core sim tasks render"
  [python]="base core sim tasks render"
)

srcs() { find "$@" -type f \( -name '*.h' -o -name '*.cpp' \) 2>/dev/null; }

for m in "${!allowed[@]}"; do
  [ -d "$m" ] || continue
  ok=" $m ${allowed[$m]} "
  while IFS= read -r line; do
    file=${line%%:*}
    dep=$(sed -E 's@.*#include *"cac/([a-z_]+)/.*@\1@' <<<"$line")
    case "$ok" in *" $dep "*) ;; *)
      echo "layering: $file includes $dep/, but $m may use only: ${allowed[$m]:-nothing}"
      status=1 ;;
    esac
  done < <(srcs "$m" | xargs grep -HE '^#include *"cac/' 2>/dev/null)

  # The CMake link line must list the same cac_* modules (cac_warnings is not a module).
  cml="$m/CMakeLists.txt"
  [ -f "$cml" ] || continue
  # The executable and the Python module link what they use; checked by includes.
  [ "$m" = apps ] || [ "$m" = python ] && continue
  if [ "$m" = tasks ]; then
    # tasks/ is four libraries (below): together they may link only the table's modules.
    linked=$(cat tasks/*/CMakeLists.txt | tr '\n' ' ' |
      grep -oE "target_link_libraries\(cac_[a-z_]+ [^)]*\)" | grep -oE 'cac_[a-z]+' |
      grep -E '^cac_(base|core|sim|render)$' | sed 's/^cac_//' | sort -u | tr '\n' ' ')
  else
    linked=$(tr '\n' ' ' <"$cml" | grep -oE "target_link_libraries\(cac_$m [^)]*\)" |
      grep -oE 'cac_[a-z]+' | grep -vE "^cac_($m|warnings)$" | sed 's/^cac_//' | sort -u | tr '\n' ' ')
  fi
  want=$(tr ' ' '\n' <<<"${allowed[$m]}" | sed '/^$/d' | sort -u | tr '\n' ' ')
  if [ "$linked" != "$want" ]; then
    echo "layering: cac_$m links [${linked% }] but the table allows [${want% }]"
    status=1
  fi
done

# tasks/ by concern: each sub-library, the other parts of tasks/ and the modules it may use.
declare -A sub_allowed=(
  [cartpole]="base core sim"
  [cues]="base core"
  [presets]="base cartpole"
  [sweep]="base cartpole"
)
for sub in "${!sub_allowed[@]}"; do
  d="tasks/$sub"
  [ -d "$d" ] || continue
  ok=" $sub ${sub_allowed[$sub]} "
  while IFS= read -r line; do
    file=${line%%:*}
    # tasks/X/... names the sub-library X; any other module by its first folder.
    dep=$(sed -E 's@.*#include *"cac/tasks/([a-z_]+)/.*@tasks/\1@; s@.*#include *"cac/([a-z_]+)/.*@\1@' <<<"$line")
    case "$dep" in tasks/*) dep=${dep#tasks/} ;; esac
    case "$ok" in *" $dep "*) ;; *)
      echo "layering: $file includes $dep, but tasks/$sub may use only: ${sub_allowed[$sub]}"
      status=1 ;;
    esac
  done < <(srcs "$d" | xargs grep -HE '^#include *"cac/' 2>/dev/null)
  linked=$(tr '\n' ' ' <"$d/CMakeLists.txt" | grep -oE "target_link_libraries\(cac_$sub [^)]*\)" |
    grep -oE 'cac_[a-z]+' | grep -vE "^cac_($sub|warnings)$" | sed 's/^cac_//' | sort -u | tr '\n' ' ')
  want=$(tr ' ' '\n' <<<"${sub_allowed[$sub]}" | sed '/^$/d' | sort -u | tr '\n' ' ')
  if [ "$linked" != "$want" ]; then
    echo "layering: cac_$sub links [${linked% }] but the table allows [${want% }]"
    status=1
  fi
done

# The one spelling. The modules: every quoted include is "cac/M/..." of an existing folder M
# (no "core/agent.h", no "agent.h" beside it, no "../"); python/ and tests/ may also name a
# helper by its path from the including file (python/ never with "../"); nowhere the old
# "M/..." of a module, nor <cac/...> (the angle form is the consumers': tests/install/consumer/).
spelled=$(
  srcs base core sim tasks render apps | xargs grep -HnE '^ *# *include *"' 2>/dev/null |
    grep -vE ':# *include *"cac/(base|core|sim|tasks|render|apps)/[^"]+"'
  srcs python | xargs grep -HnE '^ *# *include *"\.\./' 2>/dev/null
  { srcs base core sim tasks render apps python tests bench examples
    find docs -maxdepth 1 -name '*.md'; echo README.md; } |
    xargs grep -HnE '^ *# *include *["<](base|core|sim|tasks|render|apps|tests|python)/' 2>/dev/null
  srcs base core sim tasks render apps python tests bench | grep -v '^tests/install/consumer/' |
    xargs grep -HnE '^ *# *include *<cac/' 2>/dev/null
)
if [ -n "$spelled" ]; then
  echo "$spelled" | sed 's/^/layering: spell a project include "cac\/M\/...": /'
  status=1
fi
# Every "cac/M/..." names a module folder and a file in it.
while IFS= read -r line; do
  file=${line%%:*}
  name=$(sed -E 's@.*#include *"cac/([^"]+)".*@\1@' <<<"$line")
  [ -f "$name" ] || { echo "layering: $file includes cac/$name, which is not a file of the tree"; status=1; }
done < <(srcs base core sim tasks render apps python tests bench | xargs grep -HE '^#include *"cac/' 2>/dev/null)

bullet=$(srcs base core tasks render apps python tests bench | xargs grep -lE '#include *[<"](bt[A-Z]|Bullet|LinearMath|BulletDynamics)' 2>/dev/null | grep -v '^tests/sim/' | grep -v '^bench/sim_' || true)
if [ -n "$bullet" ]; then echo "Bullet headers outside sim/: $bullet"; status=1; fi
gl=$(srcs base core sim tasks apps python | xargs grep -lE '#include *[<"]GL/' 2>/dev/null || true)
if [ -n "$gl" ]; then echo "GL headers outside render/: $gl"; status=1; fi
# MPI only in its plugin (libcac_mpi.so): the binary links no MPI library (tasks/sweep/mpi_load.h).
mpi=$(srcs base core sim tasks render apps python bench | xargs grep -lE '#include *[<"]mpi\.h' 2>/dev/null | grep -vx 'tasks/sweep/mpi_plugin.cpp' || true)
if [ -n "$mpi" ]; then echo "mpi.h outside tasks/sweep/mpi_plugin.cpp: $mpi"; status=1; fi
[ $status -eq 0 ] && echo "layering ok"
exit $status

# The shared helpers of the swing-up screens' table scripts (swing31/screen-tables.sh,
# swing11/tables.sh, swing12/tables.sh, swing12b/tables.sh, swing13/tables.sh,
# swing13b/tables.sh, swing14/tables.sh, swing15/tables.sh, swing15b/tables.sh, swing16/tables.sh,
# swing16b/tables.sh), sourced by
# them: `split`, `summarize`, `rank`, `family`, `with_bases`, `bounded_screen`, `lost_steps`
# and `confirmation`. Needs $CAC.
split() {  # split CSV DIR: one trials.csv per setting (label first in CSV) into DIR
  mkdir -p "$2"
  awk -F, -v dir="$2" 'NR == 1 { sub(/^setting,/, ""); header = $0; next }
    { s = $1; sub(/^[^,]*,/, ""); f = dir "/" s ".csv"
      if (!(f in seen)) { print header > f; seen[f] = 1 } print >> f }' "$1"
}
summarize() {  # summarize DIR SEED BASELINE LABEL...: the interval and comparison tables
  local dir=$1 seed=$2 base=$3 args=()
  shift 3
  for l in "$@"; do args+=("$l=$dir/$l.csv"); done
  "$CAC" summarize "${args[@]}" --max-epochs 2000 --seed "$seed" --baseline "$base" | sed '1d'
}
rank() {  # rank CSV N LABEL...: successes, then the median of all (failure 1e9), then the won's
  local csv=$1 n=$2
  shift 2
  awk -F, -v labs="$*" 'NR > 1 { n[$1]++; e = ($6 == 1 && $7 <= 2000) ? $7 : 1e9; v[$1, n[$1]] = e
      if (e < 1e9) { w[$1]++; won[$1] = won[$1] " " $7 } }
    function med(lab, won_only,   a, i, j, t, m, r) {
      m = 0; for (i = 1; i <= n[lab]; i++) if (!won_only || v[lab, i] < 1e9) a[++m] = v[lab, i]
      for (i = 2; i <= m; i++) { t = a[i]; for (j = i - 1; j > 0 && a[j] > t; j--) a[j + 1] = a[j]; a[j + 1] = t }
      if (m == 0) return 1e9
      r = m % 2 ? a[(m + 1) / 2] : (a[m / 2] + a[m / 2 + 1]) / 2
      return r > 2000 ? 1e9 : r }  # a mean of a won and a lost trial is beyond the cap too
    END { k = split(labs, L, " "); for (i = 1; i <= k; i++) { l = L[i]
      printf "%d|%s|%s|%d|%s|%s\n", w[l] + 0, med(l, 0), med(l, 1), i, l, won[l] } }' "$csv" |
    sort -t'|' -k1,1nr -k2,2n -k3,3n -k4,4n |
    awk -F'|' -v n="$n" '{ m = $2 >= 1e9 ? ">2000" : $2; mw = $3 >= 1e9 ? "–" : $3
      printf "| %d | `%s` | %s/%d | %s | %s |%s |\n", NR, $5, $1, n, m, mw, $6 }'
}
family() {  # family DIR CSV NAME BASE WHAT LABEL...: one family of a screen on 3411 (10 trials per
  # setting; LABEL... the base first): its summary against the base, the ranking by tuning.md's
  # rule, and the count of its new settings ("The family's four WHAT settings")
  local dir=$1 csv=$2 name=$3 base=$4 what=$5 k word
  shift 5
  k=$(($# - 1))
  case $k in 3) word=three ;; 4) word=four ;; *) word=$k ;; esac
  echo
  echo "### $name ($k settings, $((10 * k)) trials, and the base), against \`$base\`"
  summarize "$dir" 3411 "$base" "$@"
  echo
  echo "Ranked (tuning.md's rule: successes, then the median episodes over all trials, then the"
  echo "median of the won trials, then the base first and the settings' order):"
  echo
  echo "| rank | setting | won | median, all | median, won | episodes of the won trials |"
  echo "|---:|---|---:|---:|---:|---|"
  rank "$csv" 10 "$@"
  echo
  awk -F, -v labs=" ${*:2} " -v what="$what" -v word="$word" 'NR > 1 && index(labs, " " $1 " ") { n++; w += ($6 == 1 && $7 <= 2000) }
    END { printf "The family'"'"'s %s %s settings: %d/%d won.\n", word, what, w, n }' "$csv"
}
with_bases() {  # with_bases TRIALS BASES REGEX OUT: TRIALS (label first) after the rows of BASES
  # whose label matches REGEX (the bases of a screen, from an earlier phase's file), into OUT
  { head -1 "$1"
    grep -E "$3" "$2"
    tail -n +2 "$1"; } > "$4"
}
bounded_screen() {  # bounded_screen HERE WHAT SUFFIX...: a screen of phase 5's three bounded B 8
  # bases (labels BASE-SUFFIX; the bases' own rows from swing12's screen) into $tmp/screen.csv
  # and $tmp/s, then each family's tables (`family`)
  local here=$1 what=$2 fam name base labels suffix
  shift 2
  with_bases "$here/screen-trials.csv" "$here/../swing12/screen-trials.csv" \
    '^(cac-m0\.5-b8|twin-m0\.5-b8|pg-s0\.2-b8),' "$tmp/screen.csv"
  split "$tmp/screen.csv" "$tmp/s"
  for fam in "CAC:cac-m0.5-b8" "the critic-off twin:twin-m0.5-b8" "PG:pg-s0.2-b8"; do
    name=${fam%%:*} base=${fam#*:}
    labels=("$base")
    for suffix in "$@"; do labels+=("$base-$suffix"); done
    family "$tmp/s" "$tmp/screen.csv" "$name" "$base" "$what" "${labels[@]}"
  done
}
lost_steps() {  # lost_steps CSV: the steps per episode of each setting's lost trials (label first)
  echo
  echo "Steps per episode over the lost trials (all their 2000 episodes; an episode ends at the"
  echo "track or at 20 s = 2000 steps):"
  echo
  echo "| setting | lost trials | steps per episode |"
  echo "|---|---:|---:|"
  awk -F, 'NR > 1 && $6 != 1 { n[$1]++; s[$1] += $9; e[$1] += $8 }
    END { for (k in n) printf "%s|%d|%.0f\n", k, n[k], s[k] / e[k] }' "$1" |
    LC_ALL=C sort -t'|' -k1,1 | awk -F'|' '{ printf "| `%s` | %d | %s |\n", $1, $2, $3 }'
}
confirmation() {  # confirmation CSV DIR SEED SEP: a confirmation's trials (label first, split
  # into DIR): all settings against the first, each winner against its base (a label BASE SEP
  # ..., a base of the three bounded families), and the won trials' episodes
  local csv=$1 dir=$2 seed=$3 sep=$4 labels base l
  split "$csv" "$dir"
  mapfile -t labels < <(awk -F, 'NR > 1 && !seen[$1]++ { print $1 }' "$csv")
  echo
  echo "## The confirmation: root seed $seed (never tuned on), cap 2000, 20 trials each"
  summarize "$dir" "$seed" "${labels[0]}" "${labels[@]}"
  for base in cac-m0.5-b8 twin-m0.5-b8 pg-s0.2-b8; do
    [ -f "$dir/$base.csv" ] || continue
    for l in "${labels[@]}"; do
      [ "$l" != "$base" ] && [ "${l%"$sep"*}" = "$base" ] || continue
      echo
      echo "### \`$l\` against its base \`$base\` on $seed (the same trial seeds)"
      summarize "$dir" "$seed" "$base" "$base" "$l"
    done
  done
  echo
  echo "Episodes to success of the won trials:"
  awk -F, 'NR > 1 && $6 == 1 { w[$1] = w[$1] " " $7 } END { for (s in w) print "- " s ":" w[s] }' \
    "$csv" | sort
}

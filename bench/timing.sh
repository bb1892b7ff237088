# Wall-clock timing for the bench scripts (sourced): `t=$(now)`, then `since "$t"` prints the seconds since.
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.3f", b - a }'; }

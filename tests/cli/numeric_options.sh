#!/usr/bin/env bash
# numeric_options.sh NDRENDER SOURCE_DIR OUT_DIR: the rule behind `--at ""`, `compare --fail nan`
# and `--width 0`, on every numeric option of every subcommand. The options are
# read from each subcommand's --help (every INT or FLOAT option), so an option added later is
# covered too. For each, a valid run of the subcommand is given the option with NaN, ±inf, an
# empty text and garbage; each must exit 2 with exactly one stderr line
# "ndrender: error: <option> is …; expected …". The valid runs themselves must exit 0.
set -u -f
exe=$1 src=$2 out=$3
scene=$src/tests/farm/tiny_animation.json
golden=$src/tests/golden/tesseract_trail/reference
g=$src/tests/cli/data/gaussian
csv=$src/tests/experiment/data
rm -rf "$out" && mkdir -p "$out"

# "<subcommand words>|<arguments of a valid run>"
runs=(
  "render|$scene -o $out/render --list-frames"
  "frames|$scene -o $out/frames"
  "compare|$golden $golden --diff-dir $out/compare -q"
  "export gltf|$scene -o $out/x.glb"
  "export pov|$scene -o $out/pov --frames 0"
  "interp rotation|--to $src/tests/cli/data/rotation/quarter_turn_z.txt --at 0.5"
  "interp gaussian|--from $g/g0.json --to $g/g1.json --at 0.3"
  "experiment gaussian|--a $csv/a.csv --b $csv/b.csv --middle $csv/middle.csv --pca 4 --step 0.5 -o $out/experiment"
  "check|$scene"
  "bhattacharyya|$g/g0.json $g/g1.json"
)
# Few values: each run starts the executable (about 0.3 s of CPU); the parser's unit tests
# (tests/cli/number_option_test.cpp) take the many other spellings.
bad_values=(nan -inf "" 5x)

failures=0 checked=0 options=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

for run in "${runs[@]}"; do
  read -r -a sub <<<"${run%%|*}"
  read -r -a base <<<"${run#*|}"
  "$exe" "${sub[@]}" "${base[@]}" >/dev/null 2>"$out/err" || fail "${sub[*]} ${base[*]}: exit $?: $(cat "$out/err")"
  # "  --width INT ..." or "  --step FLOAT=0.05 ...": the numeric options.
  numeric=$("$exe" "${sub[@]}" --help | sed -nE 's/^ +(-[a-zA-Z], *)?(--[a-z0-9-]+) +(INT|FLOAT)\b.*/\2/p')
  for opt in $numeric; do
    options=$((options + 1))
    kept=()  # the valid run without this option's own value
    for ((i = 0; i < ${#base[@]}; ++i)); do
      if [ "${base[i]}" = "$opt" ]; then ((++i)); else kept+=("${base[i]}"); fi
    done
    for value in "${bad_values[@]}"; do
      checked=$((checked + 1))
      # --opt=VALUE keeps "-inf" from reading as an option; CLI11 reads "--opt=" as no value.
      if [ -z "$value" ]; then given=("$opt" ""); else given=("$opt=$value"); fi
      "$exe" "${sub[@]}" "${kept[@]}" "${given[@]}" >/dev/null 2>"$out/err"
      code=$?
      err=$(cat "$out/err"; printf x)
      err=${err%x}
      lines=$(printf '%s' "$err" | wc -l)
      what="${sub[*]} $opt='$value'"
      [ "$code" = 2 ] || { fail "$what: exit $code: $err"; continue; }
      [ "$lines" = 1 ] || { fail "$what: $lines lines on stderr: $err"; continue; }
      case "$err" in
        "ndrender: error: $opt is "*"; expected "*) ;;
        *) fail "$what: the line does not name the option and the range: $err" ;;
      esac
    done
  done
done
echo "checked $checked values of $options numeric options in ${#runs[@]} subcommands: $failures failures"
[ "$failures" = 0 ]

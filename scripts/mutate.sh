#!/usr/bin/env bash
# Mutation check (docs/testing.md, "Mutation check"): applies each
# single-point mutant of scripts/mutants.txt to the kernel, one at a time,
# rebuilds only the test targets it names (and, with --all-affected, every
# other test target that includes the mutated file), runs them, records
# whether a test failed (killed) or none did (survived), restores the file,
# and prints a table. Not run by CI: it rebuilds suites once per mutant.
#
# Run it in a worktree of its own: it edits kernel files while it runs (and
# always restores them, on Ctrl-C too). It refuses to start when a file it
# would mutate differs from git HEAD.
#
#   scripts/mutate.sh [--only ID[,ID...]] [--build DIR] [--keep-going]
#                     [--all-affected] [--timeout SECONDS] [--list]
set -u -o pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mutants_file=$root/scripts/mutants.txt
build=$root/build-mutate
only=""
keep_going=0
all_affected=0
timeout_seconds=900
list=0

usage() { sed -n '2,14p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

while [[ $# -gt 0 ]]; do
  case $1 in
    --only) only=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    --keep-going) keep_going=1; shift ;;
    --all-affected) all_affected=1; shift ;;
    --timeout) timeout_seconds=$2; shift 2 ;;
    --list) list=1; shift ;;
    -h | --help) usage; exit 0 ;;
    *) echo "mutate.sh: unknown option $1" >&2; usage >&2; exit 2 ;;
  esac
done
[[ $build = /* ]] || build=$PWD/$build

# --- The mutants: parallel arrays, one entry per block of mutants.txt ---
ids=() files=() froms=() tos=() suites=() whys=()
parse_mutants() {
  local line key value id="" file="" from="" to="" suite="" why=""
  flush() {
    if [[ -n $id ]]; then
      ids+=("$id") files+=("$file") froms+=("$from") tos+=("$to") suites+=("$suite") whys+=("$why")
    fi
    id="" file="" from="" to="" suite="" why=""
  }
  while IFS= read -r line || [[ -n $line ]]; do
    [[ $line =~ ^# ]] && continue
    if [[ -z $line ]]; then flush; continue; fi
    key=${line%%:*}
    value=${line#*: }
    case $key in
      id) id=$value ;;
      file) file=$value ;;
      from) from=$value ;;
      to) to=$value ;;
      suites) suite=$value ;;
      why) why=$value ;;
      *) echo "mutate.sh: $mutants_file: unknown key '$key'" >&2; exit 2 ;;
    esac
  done < "$mutants_file"
  flush
}
parse_mutants

if [[ $list -eq 1 ]]; then
  for i in "${!ids[@]}"; do printf '%-40s %-32s %s\n' "${ids[$i]}" "${files[$i]}" "${whys[$i]}"; done
  exit 0
fi

selected=()
for i in "${!ids[@]}"; do
  if [[ -z $only || ",$only," == *",${ids[$i]},"* ]]; then selected+=("$i"); fi
done
if [[ ${#selected[@]} -eq 0 ]]; then echo "mutate.sh: no mutant matches --only $only" >&2; exit 2; fi

# Occurrences of $2 in the text $1.
count_occurrences() {
  local text=$1 pattern=$2 rest
  rest=${text//"$pattern"/}
  echo $(((${#text} - ${#rest}) / ${#pattern}))
}

cd "$root" || exit 2
for i in "${selected[@]}"; do
  f=${files[$i]}
  if [[ ! -f $f ]]; then echo "mutate.sh: ${ids[$i]}: no file $f" >&2; exit 2; fi
  if ! git diff --quiet HEAD -- "$f"; then
    echo "mutate.sh: $f differs from HEAD (an interrupted run? 'git checkout -- $f' restores it); not starting" >&2
    exit 2
  fi
done

# --- Restoring, always ---
backup=""
mutated=""
restore() {
  if [[ -n $mutated && -n $backup && -f $backup ]]; then
    # A plain copy (not cp -p): the new mtime makes make rebuild what the mutant built.
    cat "$backup" > "$mutated"
    rm -f "$backup"
  fi
  mutated="" backup=""
}
interrupted() {
  local name=$mutated
  restore
  echo "mutate.sh: interrupted${name:+; $name restored}" >&2
  exit 130
}
trap interrupted INT TERM
trap 'restore' EXIT

mkdir -p "$build"
log=$build/mutate.log
results=$build/mutation-results.tsv
: > "$log"
if [[ ! -f $build/CMakeCache.txt ]]; then
  echo "configuring $build" >&2
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >> "$log" 2>&1 || { echo "mutate.sh: cmake failed (see $log)" >&2; exit 1; }
fi

# A suite is named by its file's stem (test_reference for
# tests/reference/test_reference.cpp); it lives in its folder's executable and
# is run alone by a GoogleTest filter, both read from the table olc_test
# writes (<build>/tests/suite_files.tsv: stem, executable, filter).
suite_field() {
  awk -F '\t' -v s="$1" -v f="$2" '$1 == s { print $f; exit }' "$build/tests/suite_files.tsv"
}

build_target() {
  local target
  target=$(suite_field "$1" 2)
  [[ -n $target ]] || { echo "mutate.sh: no suite $1 in $build/tests/suite_files.tsv" >> "$log"; return 1; }
  cmake --build "$build" --target "$target" -j 1 >> "$log" 2>&1
}

run_target() {
  local bin
  bin=$build/tests/$(suite_field "$1" 2)
  (cd "$build/tests" && timeout "$timeout_seconds" "$bin" --gtest_brief=1 "--gtest_filter=$(suite_field "$1" 3)") \
    >> "$log" 2>&1
}

# Baselines: each target must build and pass unmutated (cached per commit;
# a build that fails, perhaps interrupted, is not cached).
commit=$(git rev-parse HEAD)
baseline_file=$build/baseline-$commit.txt
touch "$baseline_file"
baseline() {
  local target=$1 state
  state=$(awk -v t="$target" '$1 == t { print $2 }' "$baseline_file")
  if [[ -z $state ]]; then
    echo "  baseline: $target" >&2
    build_target "$target" || return 1
    if run_target "$target"; then state=pass; else state=fail; fi
    echo "$target $state" >> "$baseline_file"
  fi
  [[ $state == pass ]]
}

# Every suite whose translation unit includes the file (for kernel .cpp
# files: every suite, they all link olc_kernel).
affected_targets() {
  local file=$1
  python3 - "$build/compile_commands.json" "$root" "$file" << 'EOF'
import json, os, re, shlex, subprocess, sys
commands, root, file = sys.argv[1], sys.argv[2], sys.argv[3]
suite_file = re.compile(r"/tests/[^/]+/(test_[^/]+)\.cpp$")
out = set()
for entry in json.load(open(commands)):
    m = suite_file.search(entry["file"])
    if not m:
        continue
    if file.endswith(".cpp"):
        out.add(m.group(1))
        continue
    args = shlex.split(entry["command"])
    keep, skip = [], False
    for a in args:
        if skip:
            skip = False
            continue
        if a in ("-o", "-MF", "-MT", "-MQ"):
            skip = True
            continue
        if a in ("-c", "-MD", "-MMD"):
            continue
        keep.append(a)
    deps = subprocess.run(keep + ["-MM"], cwd=entry["directory"], capture_output=True, text=True).stdout
    if os.path.join(root, file) in deps.replace("\\\n", " ").split():
        out.add(m.group(1))
print(" ".join(sorted(t for t in out if t != "test_sweep")))
EOF
}

printf 'id\tfile\tresult\tby\tseconds\n' > "$results"
declare -A result by seconds
for i in "${selected[@]}"; do
  id=${ids[$i]} f=${files[$i]} from=${froms[$i]} to=${tos[$i]}
  start=$(date +%s)
  echo "== $id ($f): ${whys[$i]}" | tee -a "$log" >&2
  content=$(< "$f")
  n=$(count_occurrences "$content" "$from")
  if [[ $n -ne 1 ]]; then
    result[$id]="invalid" by[$id]="original text found $n times"
    echo "   invalid: original text found $n times" >&2
    printf '%s\t%s\t%s\t%s\t%s\n' "$id" "$f" "${result[$id]}" "${by[$id]}" 0 >> "$results"
    continue
  fi
  targets=${suites[$i]:-test_reference}
  if [[ $all_affected -eq 1 ]]; then
    for t in $(affected_targets "$f"); do [[ " $targets " == *" $t "* ]] || targets+=" $t"; done
  fi
  usable=()
  for t in $targets; do
    if baseline "$t"; then usable+=("$t"); else echo "   $t fails unmutated: left out" >&2; fi
  done
  backup=$(mktemp "$build/original.XXXXXX")
  cp "$f" "$backup"
  mutated=$f
  printf '%s\n' "${content/"$from"/"$to"}" > "$f"
  result[$id]="survived" by[$id]=""
  for t in "${usable[@]}"; do
    echo "   $t" >&2
    if ! build_target "$t"; then
      result[$id]="stillborn" by[$id]="$t does not compile"
      break
    fi
    run_target "$t"
    status=$?
    if [[ $status -ne 0 ]]; then
      result[$id]="killed"
      if [[ $status -eq 124 ]]; then t+=" (timeout)"; elif [[ $status -gt 128 ]]; then t+=" (crash)"; fi
      by[$id]+="${by[$id]:+ }$t"
      [[ $keep_going -eq 1 ]] || break
    fi
  done
  [[ ${result[$id]} == survived ]] && by[$id]="${usable[*]}"
  restore
  seconds[$id]=$(($(date +%s) - start))
  echo "   ${result[$id]} ${by[$id]}" >&2
  printf '%s\t%s\t%s\t%s\t%s\n' "$id" "$f" "${result[$id]}" "${by[$id]}" "${seconds[$id]}" >> "$results"
done

echo
printf '%-38s %-10s %s\n' "mutant" "result" "killed by (survived: suites run)"
survivors=0
for i in "${selected[@]}"; do
  id=${ids[$i]}
  printf '%-38s %-10s %s\n' "$id" "${result[$id]}" "${by[$id]}"
  [[ ${result[$id]} == survived ]] && survivors=$((survivors + 1))
done
echo
echo "${#selected[@]} mutants, $survivors survived; table in $results, build log in $log"
[[ $survivors -eq 0 ]]

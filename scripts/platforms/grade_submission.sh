#!/usr/bin/env bash
# Grades what a course platform handed in and writes the platform's results file, always: a
# valid one that says why when anything fails (no files, no grader, the grader stopping).
#   grade_submission.sh PLATFORM TREE GRADER SUBMISSION RESULTS
#     PLATFORM    gradescope (results.json) or prairielearn (the grader's prairielearn.json)
#     TREE        the instructor's tree (solutions, hidden tests, autograder.conf)
#     GRADER      its built grader (TREE/build/bin/grader)
#     SUBMISSION  the platform's folder of the student's files (flat, a copy of the
#                 repository, or one .zip); a folder that is not there is an empty upload
#     RESULTS     the file to write
# The labs are $SANDBOX_LABS (e.g. 1,2), else the line labs=... of TREE/autograder.conf
# (./sandbox autograder writes it). Used by Gradescope's run_autograder and PrairieLearn's
# entrypoint; the grader contains the student's code itself (tests/grading/containment.h).
set -uo pipefail

[ $# -eq 5 ] || { echo "usage: grade_submission.sh PLATFORM TREE GRADER SUBMISSION RESULTS" >&2; exit 2; }
platform=$1 tree=$2 grader=$3 submission=$4 results=$5
case "$platform" in gradescope | prairielearn) ;; *) echo "grade_submission.sh: unknown platform '$platform'" >&2; exit 2 ;; esac

# A root-only folder in the shared temporary folder: the grader reads it as root, and its own
# scratch folders (in $TMPDIR, /tmp) stay reachable by the users it runs student code as.
work=$(mktemp -d "${TMPDIR:-/tmp}/sandbox-submission-XXXXXX") || work=""
cleanup() { [ -z "$work" ] || rm -rf "$work"; }
trap cleanup EXIT

# The results file when the submission could not be graded: score 0 on Gradescope, not
# gradable on PrairieLearn (no attempt used), with the reason.
failed() {
  local why="$1"
  echo "grade_submission.sh: $why" >&2
  mkdir -p "$(dirname "$results")"
  python3 -c '
import json, sys
platform, why, path = sys.argv[1:]
text = "The autograder could not grade this submission: " + why + "\nTell your instructor; resubmitting will not help until it is fixed."
result = ({"score": 0, "output": text, "tests": [], "extra_data": {"error": why}} if platform == "gradescope"
          else {"gradable": False, "format_errors": [why], "message": text})
with open(path, "w", encoding="utf-8") as f:
    json.dump(result, f, indent=2)
' "$platform" "$why" "$results" && exit 1
  # No python3 even: the reason stays in the log.
  if [ "$platform" = gradescope ]; then
    echo '{"score": 0, "output": "The autograder failed: tell your instructor.", "tests": []}' >"$results"
  else
    echo '{"gradable": false, "format_errors": ["the autograder failed"], "message": "The autograder failed: tell your instructor."}' >"$results"
  fi
  exit 1
}

[ -n "$work" ] || failed "no temporary folder could be made"
labs="${SANDBOX_LABS:-$(sed -n 's/^labs=//p' "$tree/autograder.conf" 2>/dev/null)}"
[[ "$labs" =~ ^[0-9]+(,[0-9]+)*$ ]] || failed "no labs to grade: $tree/autograder.conf has no line labs=1,2,... (and SANDBOX_LABS is '${SANDBOX_LABS:-}')"
[ -x "$grader" ] || failed "the grader is not built ($grader is missing: the set-up did not finish)"

# One .zip and nothing else is an upload of the zip itself: its files are searched inside it.
source="$submission"
mkdir -p "$work/empty"
[ -d "$submission" ] || source="$work/empty"
mapfile -t uploaded < <(find "$source" -mindepth 1 -maxdepth 1 2>/dev/null)
if [ ${#uploaded[@]} -eq 1 ] && [ -f "${uploaded[0]}" ] && [[ "${uploaded[0]}" == *.[zZ][iI][pP] ]]; then
  source="${uploaded[0]}"
fi

python3 "$tree/scripts/submission_files.py" --root "$tree" --labs "$labs" "$source" "$work/submission" \
  >"$work/found.json" 2>"$work/collect.err" ||
  failed "the student's files could not be collected: $(tail -n 1 "$work/collect.err")"
python3 -c 'import json, sys; print("\n".join(json.load(open(sys.argv[1]))["notes"]))' "$work/found.json" \
  >"$work/notes.txt" || failed "the collector's summary could not be read"

lab_args=()
IFS=, read -ra lab_list <<<"$labs"
for lab in "${lab_list[@]}"; do lab_args+=(--lab "$lab"); done
export SANDBOX_ROOT="$tree"
"$grader" "${lab_args[@]}" --submission "$work/submission" --notes "$work/notes.txt" --out "$work/out" \
  2>"$work/grader.err"
status=$?
cat "$work/grader.err" >&2
[ $status -eq 0 ] || failed "the grader stopped with exit code $status: $(tail -n 1 "$work/grader.err")"
file=results.json
[ "$platform" = prairielearn ] && file=prairielearn.json
[ -s "$work/out/$file" ] || failed "the grader wrote no $file"
mkdir -p "$(dirname "$results")"
cp "$work/out/$file" "$results" || failed "$results could not be written"

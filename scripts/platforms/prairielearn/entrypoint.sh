#!/usr/bin/env bash
# PrairieLearn's external grader runs this in the grader's image (the Dockerfile beside it in
# the package) for each submission: the student's files are in /grade/student, and the results
# must be in /grade/results/results.json (the folder is not made for us). Score 0..1, points
# per test, the failing tests' Expected | Yours | Difference as data URLs under 1 MB; nothing
# submitted, or anything failing, is `gradable: false` with the reason (no attempt used).
# GRADE_ROOT (default /grade) moves the paths; the instructor's tree is $SANDBOX_TREE, else
# the tree this script is in (scripts/platforms/prairielearn/), and its grader
# $SANDBOX_GRADER, else TREE/build/bin/grader. $SANDBOX_LABS (info.json's environment)
# picks the labs of one question, else the tree's autograder.conf.
set -uo pipefail

GRADE_ROOT="${GRADE_ROOT:-/grade}"
here="$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd)"
TREE="${SANDBOX_TREE:-$(cd "$here/../../.." && pwd)}"
GRADER="${SANDBOX_GRADER:-$TREE/build/bin/grader}"
RESULTS="$GRADE_ROOT/results/results.json"
# PrairieLearn's default container has 0.9 of a CPU: one llvmpipe thread.
export LP_NUM_THREADS="${LP_NUM_THREADS:-1}"

mkdir -p "$GRADE_ROOT/results" && rm -f "$RESULTS"
bash "$TREE/scripts/platforms/grade_submission.sh" prairielearn "$TREE" "$GRADER" "$GRADE_ROOT/student" "$RESULTS"
[ -s "$RESULTS" ] ||
  echo '{"gradable": false, "format_errors": ["the grader is not installed as it should be"], "message": "Tell your instructor."}' >"$RESULTS"
exit 0

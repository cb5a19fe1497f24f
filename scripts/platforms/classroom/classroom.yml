# GitHub Classroom's autograding workflow, in the shape Classroom generates, for GL Shading
# Sandbox (./sandbox autograder classroom DIR writes it as .github/workflows/classroom.yml).
# Each lab's step runs that lab's public tests through the grader (./sandbox classroom-result)
# and gives the reporter its result: the base64 of the grader's classroom.json. Before anything
# is built or installed, the checks (tests/, their reference images, the grader's sources) are
# verified against the SHA-256 hashes the package wrote here; a changed one stops the run.
name: Autograding Tests
on:
  - push
  - repository_dispatch
  - workflow_dispatch

permissions:
  checks: write
  actions: read
  contents: read

jobs:
  run-autograding-tests:
    runs-on: ubuntu-latest
    if: github.actor != 'github-classroom[bot]'
    env:
      SANDBOX_BUILD_TYPE: Release  # the grader only: no debug information to build
    steps:
      - name: Checkout code
        uses: actions/checkout@v4
@VERIFY_STEP@
      - name: Install the packages
        run: sudo ./scripts/install-deps
@LAB_STEPS@
      - name: Autograding Reporter
        uses: classroom-resources/autograding-grading-reporter@v1
        env:
@REPORTER_ENV@
        with:
          runners: @RUNNERS@

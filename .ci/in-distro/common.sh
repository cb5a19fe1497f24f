# Shared by the scripts run inside a minimal Debian (.ci/distro).

# A compiler cache kept between CI runs on this machine (.ci/distro binds it): a rebuild of
# what did not change is quick. Installed here, not by install-deps: the project needs none.
use_ccache() {
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq && apt-get install -y -qq --no-install-recommends ccache >/dev/null
  export CCACHE_DIR=/var/cache/ccache CCACHE_MAXSIZE=4G
}

# A results.json (the grader's) with every point: SCORE == MAX_SCORE > 0.
full_marks() {
  python3 - "$1" "$2" <<'PY'
import json, sys
path, what = sys.argv[1], sys.argv[2]
results = json.load(open(path, encoding="utf-8"))
score, top = results["score"], results["max_score"]
lost = [f"{t['name']}: {t.get('output', '')[:300]}" for t in results["tests"] if t["status"] != "passed"]
print(f"{what}: {score}/{top}")
if top <= 0 or score != top:
    sys.exit(f"{what}: {score}/{top}, not full marks: " + "; ".join(lost))
PY
}

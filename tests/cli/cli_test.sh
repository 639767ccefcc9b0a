#!/usr/bin/env bash
# Command-line acceptance: each bad input gets one message naming what and where, exit code 2,
# and leaves no output file; good inputs produce the documented JSON.
# Usage: cli_test.sh PATH/TO/gyrolab SOURCE_DIR
set -u
gyrolab=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passed=0

# expect_fail NAME PATTERN -- command...: exit 2, stderr matches PATTERN, no $work/out files.
expect_fail() {
  local name=$1 pattern=$2
  shift 3
  rm -rf "$work/out"
  "$@" >"$work/stdout" 2>"$work/stderr"
  local rc=$?
  if [[ $rc -ne 2 ]]; then
    echo "FAIL $name: exit code $rc, expected 2"; cat "$work/stderr"; failures=$((failures + 1)); return
  fi
  if ! grep -Eq "$pattern" "$work/stderr"; then
    echo "FAIL $name: message does not match /$pattern/:"; cat "$work/stderr"
    failures=$((failures + 1)); return
  fi
  if [[ -e "$work/out" && -n "$(ls -A "$work/out")" ]]; then
    echo "FAIL $name: left output files: $(ls "$work/out")"; failures=$((failures + 1)); return
  fi
  if [[ $(wc -l <"$work/stderr") -gt 3 ]]; then
    echo "FAIL $name: more than one message:"; cat "$work/stderr"; failures=$((failures + 1)); return
  fi
  passed=$((passed + 1))
}

expect_ok() {
  local name=$1
  shift 2
  "$@" >"$work/stdout" 2>"$work/stderr"
  local rc=$?
  if [[ $rc -ne 0 ]]; then
    echo "FAIL $name: exit code $rc"; cat "$work/stderr"; failures=$((failures + 1)); return 1
  fi
  passed=$((passed + 1))
}

# A valid currents file to derive broken ones from.
example="$src/examples/data/six_position_currents.csv"

# --- good paths -------------------------------------------------------------------------------
expect_ok version -- "$gyrolab" --version
grep -q "gyrolab 0" "$work/stdout" || { echo "FAIL version text"; failures=$((failures + 1)); }
expect_ok help -- "$gyrolab" --help
expect_ok earth_json -- "$gyrolab" earth --latitude 40.88 --heading 30 --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, math, sys
doc = json.load(open(sys.argv[1]))
assert doc["command"] == "earth" and "gyrolab" in doc
f = {x["name"]: x for x in doc["figures"]}
we = 7.292115e-5 * 180 / math.pi * 3600
lat, hdg = math.radians(40.88), math.radians(30)
assert abs(f["earth_rate_azimuth"]["value"] - we * math.sin(lat)) < 1e-9
assert abs(f["earth_rate_roll"]["value"] - we * math.cos(lat) * math.cos(hdg)) < 1e-9
assert abs(f["earth_rate_pitch"]["value"] - we * math.cos(lat) * math.sin(hdg)) < 1e-9
assert f["earth_rate_azimuth"]["unit"] == "deg/h" and f["schuler_period"]["unit"] == "min"
assert 84.0 < f["schuler_period"]["value"] < 84.8
assert 9.80 < f["normal_gravity"]["value"] < 9.81
PY
expect_ok reduce_example -- "$gyrolab" reduce six-position-rate --input "$example" --latitude 40.88 --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
names = [x["name"] for x in doc["figures"]]
assert names == ["K", "R_OAV", "MU_IA", "MU_SA", "R_SAV", "R_IAV"], names
for x in doc["figures"]:
    assert x["uncertainty"] is not None and x["uncertainty"] > 0, x
assert doc["figures"][0]["unit"] == "deg/h/mA"
PY
expect_ok run_short_json -- "$gyrolab" run "$src/tests/cli/short_six_position.toml" --json --out "$work/run"
python3 - "$work/stdout" "$work/run" <<'PY' || failures=$((failures + 1))
import json, os, sys
doc = json.load(open(sys.argv[1]))
assert doc["command"] == "run"
for x in doc["figures"]:
    assert "truth" in x, x
assert sorted(os.listdir(sys.argv[2])) == ["record.csv", "result.json"], os.listdir(sys.argv[2])
PY
# The simulated record reduces through the same command as a lab file.
expect_ok reduce_simulated -- "$gyrolab" reduce six-position-rate --input "$work/run/record.csv" --latitude 40.88

# --- bad input --------------------------------------------------------------------------------
grep -v '^#' "$example" | awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "position") p = i; print; next} $p != 3' >"$work/missing.csv"
expect_fail missing_position "missing.csv.*position.*\\(3\\)" -- "$gyrolab" reduce six-position-rate --input "$work/missing.csv" --latitude 40.88 --out "$work/out"
# replace_cell IN OUT ROW VALUE: the current_mA cell of data row ROW becomes VALUE.
replace_cell() {
  python3 - "$@" <<'PY'
import sys
src, dst, row, value = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
lines = [l for l in open(src) if not l.startswith("#")]
col = lines[0].strip().split(",").index("current_mA")
cells = lines[row].rstrip("\n").split(",")
cells[col] = value
lines[row] = ",".join(cells) + "\n"
open(dst, "w").writelines(lines)
PY
}
replace_cell "$example" "$work/text.csv" 5 abc
expect_fail non_numeric "text.csv:[0-9]+" -- "$gyrolab" reduce six-position-rate --input "$work/text.csv" --latitude 40.88 --out "$work/out"
replace_cell "$example" "$work/nan.csv" 7 nan
expect_fail nan_cell "nan.csv:[0-9]+" -- "$gyrolab" reduce six-position-rate --input "$work/nan.csv" --latitude 40.88 --out "$work/out"
expect_fail latitude_range "latitude" -- "$gyrolab" reduce six-position-rate --input "$example" --latitude 95 --out "$work/out"
expect_fail earth_latitude_range "latitude" -- "$gyrolab" earth --latitude -91
expect_fail latitude_pole "undetermined|cannot be determined|pole" -- "$gyrolab" reduce six-position-rate --input "$example" --latitude 90 --out "$work/out"
python3 - "$example" "$work/equal56.csv" <<'PY'
import sys
lines = [l for l in open(sys.argv[1]) if not l.startswith("#")]
cols = lines[0].strip().split(",")
p, c = cols.index("position"), cols.index("current_mA")
out = [lines[0]]
for l in lines[1:]:
    cells = l.strip().split(",")
    if cells[p].strip() in ("5", "6"):
        cells[c] = "12.5"
    out.append(",".join(cells) + "\n")
open(sys.argv[2], "w").writelines(out)
PY
expect_fail equal_currents_5_6 "equal56.csv.*5 and 6" -- "$gyrolab" reduce six-position-rate --input "$work/equal56.csv" --latitude 40.88 --out "$work/out"
expect_fail missing_file "nope.csv" -- "$gyrolab" reduce six-position-rate --input "$work/nope.csv" --latitude 40.88
printf '[gyro]\npreset = "navigation-grade-floated"\ndrift_bias_deg_per_hr = 0.01\n' >"$work/unknown.toml"
expect_fail unknown_key "unknown.toml:3:.*drift_bias_deg_per_hr" -- "$gyrolab" run "$work/unknown.toml" --out "$work/out"
printf '[gyro]\nfloat_inertia_g_cm2 = -1\n' >"$work/negative.toml"
expect_fail inertia_not_positive "negative.toml:.*float_inertia" -- "$gyrolab" run "$work/negative.toml" --out "$work/out"
printf '[site]\nlatitude_deg = 120\n' >"$work/site.toml"
expect_fail scenario_latitude "site.toml:.*latitude" -- "$gyrolab" run "$work/site.toml" --out "$work/out"
expect_fail unknown_command "run|reduce|earth|subcommand|Extra|extra" -- "$gyrolab" frobnicate

# --- drift analysis commands ------------------------------------------------------------------
python3 - "$work/drift.csv" <<'PY'
import math, random, sys
random.seed(3)
with open(sys.argv[1], "w") as f:
    f.write("# two hours of drift at 1 Hz, deg/h\ntime_s,rate_deg_per_h\n")
    for k in range(7200):
        f.write(f"{k},{0.01 + 0.002 * random.gauss(0, 1):.8f}\n")
PY
expect_ok drift_json -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
assert doc["command"] == "drift"
assert abs(f["mean"]["value"] - 0.01) < 5 * f["mean"]["uncertainty"], f["mean"]
assert abs(f["sigma"]["value"] / 0.002 - 1) < 0.05, f["sigma"]
assert f["mean_meru"]["unit"] == "meru" and f["integrated_drift"]["unit"] == "deg"
assert abs(f["fraction_within_1_sigma"]["value"] - 0.683) < 0.03
PY
expect_ok psd_json -- "$gyrolab" psd --input "$work/drift.csv" --data rate --units deg/h --segment 512 --json --out "$work/psd"
python3 - "$work/stdout" "$work/psd" <<'PY' || failures=$((failures + 1))
import json, os, sys
doc = json.load(open(sys.argv[1]))
assert doc["psd"]["unit"] == "(deg/h)^2/Hz" and "one-sided" in doc["psd"]["convention"]
f = {x["name"]: x for x in doc["figures"]}
# white rate noise σ = 0.002 deg/h per 1 Hz sample: one-sided density 2σ²/fs
assert abs(f["median_density"]["value"] / 8e-6 - 1) < 0.15, f["median_density"]
# and the two-sided coefficient N = σ √Δt = 0.002 deg/h/√Hz (IEEE Std 952 convention)
assert abs(f["white_noise_coefficient"]["value"] / 0.002 - 1) < 0.08, f["white_noise_coefficient"]
assert sorted(os.listdir(sys.argv[2])) == ["psd.csv", "result.json"]
PY
expect_fail drift_no_kind "data is required" -- "$gyrolab" drift --input "$work/drift.csv" --units deg/h --out "$work/out"
expect_fail drift_wrong_unit "m/s2.*another quantity" -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units m/s2 --out "$work/out"
expect_fail drift_no_column "drift.csv:2:.*--column" -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --column nope --out "$work/out"
awk 'NR != 100' "$work/drift.csv" >"$work/gap.csv"
expect_fail drift_gap "gap.csv.*gap" -- "$gyrolab" drift --input "$work/gap.csv" --data rate --units deg/h --out "$work/out"
expect_ok drift_gap_ignored -- "$gyrolab" drift --input "$work/gap.csv" --data rate --units deg/h --gaps ignore
sed '50s/,.*/,oops/' "$work/drift.csv" >"$work/text_cell.csv"
expect_fail drift_text_cell "text_cell.csv:50: column 'rate_deg_per_h' holds 'oops'" -- "$gyrolab" drift --input "$work/text_cell.csv" --data rate --units deg/h --out "$work/out"
: >"$work/empty.csv"
expect_fail drift_empty "empty.csv.*no samples" -- "$gyrolab" psd --input "$work/empty.csv" --data rate --units deg/h --rate-hz 1 --out "$work/out"

# --- allan ------------------------------------------------------------------------------------
expect_ok allan_phase -- "$gyrolab" allan --input "$src/../shared/data/stable32/phasedat/PHASE.DAT" --data phase --units s --rate-hz 1 --stats oadev,mdev,tdev --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
o = doc["statistics"]["oadev"]
# Stable32 phase_dat_oadev_octave.txt, AF 1: 999 terms, alpha 0, 2.8515e-01 2.9223e-01 2.9987e-01
assert o["terms"][0] == 999 and o["noise_alpha"][0] == 0, o
assert abs(o["deviation"][0] / 2.9223e-01 - 1) < 1e-4
assert abs(o["lower"][0] / 2.8515e-01 - 1) < 1e-3 and abs(o["upper"][0] / 2.9987e-01 - 1) < 1e-3
assert doc["statistics"]["tdev"]["unit"] == "s" and o["unit"] == "1"
for key in ("tau_s", "deviation", "lower", "upper", "terms", "noise_alpha"):
    assert len(o[key]) == len(o["tau_s"])
PY
expect_ok simulate_noise -- "$gyrolab" simulate-noise --output "$work/noise.h5" --format hdf5 --rate-hz 100 --samples 1000000 --arw 0.01 --rrw 0.5 --seed 4
expect_ok allan_fit_hdf5 -- "$gyrolab" allan --input "$work/noise.h5" --format hdf5 --column /rate_deg_per_h --data rate --units deg/h --rate-hz 100 --fit --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
n = f["angle_random_walk"]
assert n["unit"] == "deg/sqrt(h)" and abs(n["value"] - 0.01) < 3 * n["uncertainty"], n
k = f["rate_random_walk"]
assert k["unit"] == "deg/h/sqrt(h)" and abs(k["value"] - 0.5) < 3 * k["uncertainty"], k
PY
printf '1.0\n' >"$work/one.txt"
expect_fail allan_single_sample "at least 2" -- "$gyrolab" allan --input "$work/one.txt" --data rate --units deg/h --rate-hz 1 --out "$work/out"
expect_fail allan_no_kind "data is required" -- "$gyrolab" allan --input "$work/drift.csv" --units deg/h --out "$work/out"
expect_fail allan_unknown_stat "unknown statistic 'avar'" -- "$gyrolab" allan --input "$work/drift.csv" --data rate --units deg/h --stats avar --out "$work/out"
expect_ok allan_tau_dropped -- "$gyrolab" allan --input "$work/drift.csv" --data rate --units deg/h --taus 1,10,1e6
grep -q "dropped" "$work/stdout" || { echo "FAIL allan_tau_dropped: no note"; failures=$((failures + 1)); }
expect_fail allan_hdf5_missing "no dataset '/nope'" -- "$gyrolab" allan --input "$work/noise.h5" --format hdf5 --column /nope --data rate --units deg/h --rate-hz 100 --out "$work/out"
expect_fail allan_all_too_big "O\(N²\)" -- "$gyrolab" allan --input "$work/noise.h5" --format hdf5 --column /rate_deg_per_h --data rate --units deg/h --rate-hz 100 --taus all --out "$work/out"

# --- allan, streamed (out of core) -----------------------------------------------------------
# The same statistics bit for bit as in memory, for text (τ0 from the time column) and f64, in
# chunks of a few lines; no scratch file left behind; errors with the file line of a late chunk.
mkdir -p "$work/scratch"
same_statistics() {  # NAME memory.json streamed.json
  python3 - "$2" "$3" <<'PY' || { echo "FAIL $1: statistics differ"; failures=$((failures + 1)); }
import json, sys
m, s = (json.load(open(p)) for p in sys.argv[1:3])
assert m["streamed"] is False and s["streamed"] is True, (m["streamed"], s["streamed"])
for d in (m, s):
    del d["streamed"]
assert m == s
PY
}
stats=adev,oadev,mdev,tdev,hdev,ohdev,totdev,mtotdev,htotdev,theo1
expect_ok allan_text_memory -- "$gyrolab" allan --input "$work/drift.csv" --data rate --units deg/h --stats $stats --json
cp "$work/stdout" "$work/memory.json"
expect_ok allan_text_streamed -- "$gyrolab" allan --input "$work/drift.csv" --data rate --units deg/h --stats $stats --json --stream --chunk-size 100 --scratch-dir "$work/scratch"
same_statistics allan_text_streamed "$work/memory.json" "$work/stdout"
"$gyrolab" simulate-noise --output "$work/noise.f64" --format f64 --rate-hz 100 --samples 200000 --arw 0.01 --rrw 0.5 --seed 5 >/dev/null
expect_ok allan_f64_memory -- "$gyrolab" allan --input "$work/noise.f64" --format f64 --data rate --units deg/h --rate-hz 100 --stats oadev,mdev,totdev --fit --json
cp "$work/stdout" "$work/memory.json"
# --memory-limit below the file's needs switches to the streamed path by itself.
expect_ok allan_f64_auto_streamed -- "$gyrolab" allan --input "$work/noise.f64" --format f64 --data rate --units deg/h --rate-hz 100 --stats oadev,mdev,totdev --fit --json --memory-limit 1M --chunk-size 4k --scratch-dir "$work/scratch"
same_statistics allan_f64_auto_streamed "$work/memory.json" "$work/stdout"
expect_fail allan_stream_text_cell "text_cell.csv:50: column 'rate_deg_per_h' holds 'oops'" -- "$gyrolab" allan --input "$work/text_cell.csv" --data rate --units deg/h --stream --chunk-size 64 --scratch-dir "$work/scratch" --out "$work/out"
expect_fail allan_stream_gap "gap.csv.*gap" -- "$gyrolab" allan --input "$work/gap.csv" --data rate --units deg/h --stream --chunk-size 64 --scratch-dir "$work/scratch" --out "$work/out"
expect_fail allan_stream_scratch "scratch directory $work/nope" -- "$gyrolab" allan --input "$work/drift.csv" --data rate --units deg/h --stream --scratch-dir "$work/nope" --out "$work/out"
# Bounded memory: 1e7 i32 samples (40 MB; ~400 MB of samples, rates, x and prefix sums in
# memory) under a 64 MiB limit on the data segment (RLIMIT_DATA counts heap and private
# anonymous memory, not shared file mappings): the streamed path runs and matches the
# in-memory one, which cannot allocate. Skipped where even --version does not fit (sanitizers).
head -c 40000000 /dev/urandom >"$work/counts.i32"
if (ulimit -d 65536 && "$gyrolab" --version >/dev/null 2>&1); then
  expect_ok allan_i32_memory -- "$gyrolab" allan --input "$work/counts.i32" --format i32 --scale 1e-3 --data increment --units arcsec --rate-hz 400 --stats oadev,mdev --json
  cp "$work/stdout" "$work/memory.json"
  expect_ok allan_i32_streamed_in_64MiB -- bash -c "ulimit -d 65536 && exec \"\$0\" \"\$@\"" "$gyrolab" allan --input "$work/counts.i32" --format i32 --scale 1e-3 --data increment --units arcsec --rate-hz 400 --stats oadev,mdev --json --stream --scratch-dir "$work/scratch"
  same_statistics allan_i32_streamed_in_64MiB "$work/memory.json" "$work/stdout"
  if (ulimit -d 65536 && "$gyrolab" allan --input "$work/counts.i32" --format i32 --scale 1e-3 --data increment --units arcsec --rate-hz 400 --stats oadev,mdev >/dev/null 2>&1); then
    echo "FAIL allan_i32_memory_in_64MiB: the in-memory path fit in 64 MiB, so the limit proves nothing"
    failures=$((failures + 1))
  fi
else
  echo "skip allan_i32_streamed_in_64MiB: the program does not start under ulimit -d"
fi
rm -f "$work/counts.i32" "$work/noise.f64"
if [[ -n "$(ls -A "$work/scratch")" ]]; then
  echo "FAIL allan_stream: scratch files left: $(ls "$work/scratch")"; failures=$((failures + 1))
fi

echo "$passed passed, $failures failed"
[[ $failures -eq 0 ]]

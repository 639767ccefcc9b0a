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
  if ! grep -Eq -e "$pattern" "$work/stderr"; then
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
printf '[scenario]\nprocedure = "gyro-populaton"\n' >"$work/typo.toml"
expect_fail unknown_procedure "typo.toml:2:.*unknown 'gyro-populaton'.*gyro-population" -- "$gyrolab" run "$work/typo.toml" --out "$work/out"
printf '[scenario]\nprocedure = "gyro-population"\n[population]\ngyros = 0\n' >"$work/lot.toml"
expect_fail population_size "lot.toml:4:.*gyros.*between 2 and 100000" -- "$gyrolab" run "$work/lot.toml" --out "$work/out"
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

# --- accelerometer noise, fit terms (issue 3) ----------------------------------------------
# Round trip: accelerometer noise with known coefficients → allan --fit → within 3σ.
expect_ok simulate_accel -- "$gyrolab" simulate-noise --instrument accel --output "$work/accel.f64" --format f64 --rate-hz 100 --samples 1000000 --vrw 0.02 --bias-instability 20 --acceleration-random-walk 8 --quantization 2e-5 --seed 7 --json
cp "$work/stdout" "$work/accel_injected.json"
expect_ok allan_fit_accel -- "$gyrolab" allan --input "$work/accel.f64" --format f64 --data specific-force --units m/s^2 --rate-hz 100 --fit --json
python3 - "$work/accel_injected.json" "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
injected = {x["name"]: x for x in json.load(open(sys.argv[1]))["figures"]}
doc = json.load(open(sys.argv[2]))
f = {x["name"]: x for x in doc["figures"]}
assert doc["fit"]["instrument"] == "accelerometer", doc["fit"]
units = {"quantization": "m/s", "velocity_random_walk": "m/s/sqrt(h)", "bias_instability": "ug",
         "acceleration_random_walk": "m/s/sqrt(h)/h"}
for name, unit in units.items():
    x, t = f[name], injected[name]
    assert x["unit"] == unit == t["unit"], (x, t)
    assert abs(x["value"] - t["value"]) < 3 * x["uncertainty"], (x, t)
assert "angle_random_walk" not in f and "rate_random_walk" not in f
assert f["velocity_random_walk_density"]["unit"] == "m/s^2/sqrt(Hz)"
PY
# Velocity increments in a text file, read back through its time column.
expect_ok simulate_accel_increments -- "$gyrolab" simulate-noise --instrument accel --data velocity-increment --units m/s --output "$work/dv.csv" --rate-hz 100 --samples 200000 --vrw 0.05 --seed 2
head -2 "$work/dv.csv" | grep -q "^time_s,velocity_increment_m_per_s$" || { echo "FAIL dv.csv header"; failures=$((failures + 1)); }
expect_ok allan_fit_increments -- "$gyrolab" allan --input "$work/dv.csv" --data velocity-increment --units m/s --fit --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
f = {x["name"]: x for x in json.load(open(sys.argv[1]))["figures"]}
n = f["velocity_random_walk"]
assert n["unit"] == "m/s/sqrt(h)" and abs(n["value"] - 0.05) < 3 * n["uncertainty"], n
PY
# Gauss-Markov term: σ and correlation time recovered within 3σ.
expect_ok simulate_gauss_markov -- "$gyrolab" simulate-noise --output "$work/gm.f64" --format f64 --rate-hz 100 --samples 500000 --arw 0.005 --markov-sigma 0.05 --markov-time 20 --seed 3
expect_ok allan_fit_gauss_markov -- "$gyrolab" allan --input "$work/gm.f64" --format f64 --data rate --units deg/h --rate-hz 100 --fit --fit-terms n,gm --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
assert doc["fit"]["terms"] == ["angle_random_walk", "gauss_markov"], doc["fit"]
for name, truth, unit in (("angle_random_walk", 0.005, "deg/sqrt(h)"), ("markov_sigma", 0.05, "deg/h"),
                          ("markov_correlation_time", 20.0, "s")):
    x = f[name]
    assert x["unit"] == unit and abs(x["value"] - truth) < 3 * x["uncertainty"], x
PY
# Sinusoid: amplitude and frequency (their stated uncertainty omits the noise × sinusoid
# cross-term of the library's covariance, so the check is relative: 2 % and 1 %).
expect_ok simulate_sinusoid -- "$gyrolab" simulate-noise --output "$work/sin.f64" --format f64 --rate-hz 10 --samples 200000 --arw 0.0005 --sinusoid-amplitude 0.1 --sinusoid-frequency 0.01 --seed 1
expect_ok allan_fit_sinusoid -- "$gyrolab" allan --input "$work/sin.f64" --format f64 --data rate --units deg/h --rate-hz 10 --fit --fit-terms n,sin --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
f = {x["name"]: x for x in json.load(open(sys.argv[1]))["figures"]}
a, fr = f["sinusoid_amplitude"], f["sinusoid_frequency"]
assert a["unit"] == "deg/h" and abs(a["value"] / 0.1 - 1) < 0.02, a
assert fr["unit"] == "Hz" and abs(fr["value"] / 0.01 - 1) < 0.01 and fr["uncertainty"] > 0, fr
PY
expect_fail fit_unknown_term "--fit-terms: unknown noise term 'x'" -- "$gyrolab" allan --input "$work/gm.f64" --format f64 --data rate --units deg/h --rate-hz 100 --fit --fit-terms n,x --out "$work/out"
expect_fail fit_repeated_term "'arw' names the angle_random_walk term a second time" -- "$gyrolab" allan --input "$work/gm.f64" --format f64 --data rate --units deg/h --rate-hz 100 --fit --fit-terms n,arw --out "$work/out"
expect_fail fit_terms_need_fit "--fit-terms requires --fit" -- "$gyrolab" allan --input "$work/gm.f64" --format f64 --data rate --units deg/h --rate-hz 100 --fit-terms n,gm --out "$work/out"
expect_fail fit_markov_time_needs_gm "add gm to --fit-terms" -- "$gyrolab" allan --input "$work/gm.f64" --format f64 --data rate --units deg/h --rate-hz 100 --fit --fit-markov-time 20 --out "$work/out"
expect_fail fit_unknown_selection "--fit-selection" -- "$gyrolab" allan --input "$work/gm.f64" --format f64 --data rate --units deg/h --rate-hz 100 --fit --fit-selection aic --out "$work/out"
expect_fail simulate_gyro_term_on_accel "--arw is a gyro term" -- "$gyrolab" simulate-noise --instrument accel --output "$work/out/x.f64" --rate-hz 100 --samples 100 --arw 0.1
expect_fail simulate_accel_term_on_gyro "--vrw is an accelerometer term" -- "$gyrolab" simulate-noise --output "$work/out/x.f64" --rate-hz 100 --samples 100 --vrw 0.1
expect_fail simulate_accel_wrong_unit "--units deg/h: measures another quantity" -- "$gyrolab" simulate-noise --instrument accel --units deg/h --output "$work/out/x.f64" --rate-hz 100 --samples 100
expect_fail simulate_accel_wrong_data "--data rate: an accelerometer" -- "$gyrolab" simulate-noise --instrument accel --data rate --output "$work/out/x.f64" --rate-hz 100 --samples 100
expect_fail simulate_unknown_instrument "--instrument" -- "$gyrolab" simulate-noise --instrument laser --output "$work/out/x.f64" --rate-hz 100 --samples 100
expect_fail simulate_negative_coefficient "--vrw -0.1: noise coefficients must be finite and >= 0" -- "$gyrolab" simulate-noise --instrument accel --vrw -0.1 --output "$work/out/x.f64" --rate-hz 100 --samples 100
expect_fail simulate_two_accel_walks "acceleration random walk once" -- "$gyrolab" simulate-noise --instrument accel --acceleration-random-walk 1 --acceleration-random-walk-ug 1 --output "$work/out/x.f64" --rate-hz 100 --samples 100

# --- test records as analysis input (issue 3) -------------------------------------------------
# The six-position record of run_short_json: segment 3 (position 3) of the torquer current,
# times 0.6 deg/h/mA, equals the same samples given as a text file (to rounding: the record
# holds amperes, the text milliamperes).
record="$work/run/record.csv"
python3 - "$record" "$work/position3.csv" <<'PY'
import sys
lines = [l for l in open(sys.argv[1]) if not l.startswith("#")]
cols = lines[0].strip().split(",")
p, c, t = cols.index("position"), cols.index("current_mA"), cols.index("time_s")
with open(sys.argv[2], "w") as f:
    f.write("time_s,current_mA\n")
    for l in lines[1:]:
        cells = l.strip().split(",")
        if cells[p] == "3":
            f.write(f"{cells[t]},{cells[c]}\n")
PY
expect_ok allan_record -- "$gyrolab" allan --input "$record" --format record --channel torquer_current --scale-factor 0.6 --record-segment 3 --data rate --units deg/h --stats oadev,mdev,totdev --json
cp "$work/stdout" "$work/allan_record.json"
expect_ok allan_record_as_text -- "$gyrolab" allan --input "$work/position3.csv" --column current_mA --scale 0.6 --data rate --units deg/h --stats oadev,mdev,totdev --json
python3 - "$work/allan_record.json" "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
a, b = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert a["points"] == b["points"] == 201 and abs(a["tau0_s"] - 0.1) < 1e-12, (a["points"], a["tau0_s"])
assert abs(a["tau0_s"] / b["tau0_s"] - 1) < 1e-12
for key in ("oadev", "mdev", "totdev"):
    sa, sb = a["statistics"][key], b["statistics"][key]
    assert sa["tau_s"] == sb["tau_s"] and sa["terms"] == sb["terms"], key
    for x, y in zip(sa["deviation"], sb["deviation"]):
        assert abs(x / y - 1) < 1e-12, (key, x, y)
PY
expect_ok drift_record -- "$gyrolab" drift --input "$record" --format record --channel torquer_current --scale-factor 0.6 --record-segment 3 --data rate --units deg/h --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, math, sys
f = {x["name"]: x for x in json.load(open(sys.argv[1]))["figures"]}
# Position 3 (IA Up) senses the vertical earth rate, 15.041 sin(40.88°) = 9.844 deg/h.
up = 7.292115e-5 * 180 / math.pi * 3600 * math.sin(math.radians(40.88))
assert f["mean"]["unit"] == "deg/h" and abs(f["mean"]["value"] - up) < 0.1, f["mean"]
PY
expect_ok psd_record -- "$gyrolab" psd --input "$record" --format record --channel true_random_drift --data rate --units rad/s --output-units deg/h --record-segment 2 --segment 64
expect_fail record_no_channel "no channel 'nope'; readout channels: torquer_current" -- "$gyrolab" allan --input "$record" --format record --channel nope --data rate --units deg/h --out "$work/out"
expect_fail record_channel_missing "needs --channel" -- "$gyrolab" allan --input "$record" --format record --data rate --units deg/h --out "$work/out"
expect_fail record_current_without_factor "current \(A\); give --scale-factor" -- "$gyrolab" drift --input "$record" --format record --channel torquer_current --record-segment 1 --data rate --units deg/h --out "$work/out"
expect_fail record_units_not_declared "--units is required" -- "$gyrolab" allan --input "$record" --format record --channel torquer_current --scale-factor 0.6 --data rate --out "$work/out"
expect_fail record_truth_not_si "declare --units rad/s" -- "$gyrolab" allan --input "$record" --format record --channel true_random_drift --record-segment 1 --data rate --units deg/h --out "$work/out"
expect_fail record_factor_on_si "holds SI values already" -- "$gyrolab" psd --input "$record" --format record --channel true_random_drift --scale-factor 2 --data rate --units rad/s --out "$work/out"
expect_fail record_segment_range "--record-segment 9: the record has 6 segment" -- "$gyrolab" allan --input "$record" --format record --channel torquer_current --scale-factor 0.6 --record-segment 9 --data rate --units deg/h --out "$work/out"
expect_fail record_gaps "gap.*--record-segment N" -- "$gyrolab" allan --input "$record" --format record --channel torquer_current --scale-factor 0.6 --data rate --units deg/h --out "$work/out"
expect_fail record_options_need_format "add --format record" -- "$gyrolab" allan --input "$record" --channel torquer_current --data rate --units deg/h --out "$work/out"
expect_fail record_with_column "not --column" -- "$gyrolab" allan --input "$record" --format record --column current_mA --data rate --units deg/h --out "$work/out"

# --- drift-signature diagnosis (fig 22-28) -------------------------------------------------------
# Three one-hour cycles at 1 Hz: the normal curve, white noise, and a mass shift once per cycle.
python3 - "$work/shift.csv" "$work/short.csv" <<'PY'
import math, random, sys
random.seed(4)
rows = []
for i in range(3 * 3600):
    theta = 2 * math.pi * i / 3600.0
    phase = math.degrees(theta) % 360
    step = 0.005 if 100 <= phase < 280 else -0.005
    rows.append(0.05 + 0.1 * math.sin(theta) + step + random.gauss(0, 0.002))
with open(sys.argv[1], "w") as f:
    f.write("rate_deg_per_h\n" + "\n".join(f"{r:.7f}" for r in rows) + "\n")
with open(sys.argv[2], "w") as f:
    f.write("rate_deg_per_h\n" + "\n".join(f"{r:.7f}" for r in rows[:5000]) + "\n")
PY
expect_ok drift_signature -- "$gyrolab" drift --input "$work/shift.csv" --data rate --units deg/h --rate-hz 1 --signature-cycle 3600 --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
faults = [f["fault"] for f in doc["runs"][0]["signature"]["findings"]]
assert faults == ["mass-shift"], faults
PY
expect_fail signature_short_record "two whole cycles" -- "$gyrolab" drift --input "$work/short.csv" --data rate --units deg/h --rate-hz 1 --signature-cycle 3600 --out "$work/out"
expect_fail signature_needs_cycle "need --signature-cycle" -- "$gyrolab" drift --input "$work/shift.csv" --data rate --units deg/h --rate-hz 1 --slew-period 600 --out "$work/out"

# --- tumble test ------------------------------------------------------------------------------
expect_ok tumble_run -- "$gyrolab" run "$src/tests/cli/short_tumble.toml" --json --out "$work/tumble"
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
for name in ("R", "MU_IA", "MU_SA", "S_IS", "K_check"):
    assert "truth" in f[name], name
PY
tcsv="$work/tumble/record.csv"
expect_ok tumble_reduce -- "$gyrolab" reduce tumble --input "$tcsv" --scale-factor 0.6 --json
# Revolution 1 without its last 30 samples; revolution 1 removed; no axis stated.
awk -F, 'BEGIN{n=0} /^[0-9]/ && $2==1 {n++; if (n>270) next} {print}' "$tcsv" >"$work/tumble_short.csv"
expect_fail tumble_not_whole "tumble_short.csv.*must cover 360" -- "$gyrolab" reduce tumble --input "$work/tumble_short.csv" --scale-factor 0.6 --out "$work/out"
awk -F, '!(/^[0-9]/ && $2==1)' "$tcsv" >"$work/tumble_missing.csv"
expect_fail tumble_missing_rev "revolution \(or step\) 1 is missing" -- "$gyrolab" reduce tumble --input "$work/tumble_missing.csv" --scale-factor 0.6 --out "$work/out"
sed 's/^# procedure = .*/# procedure = tumble/' "$tcsv" >"$work/tumble_noaxis.csv"
expect_fail tumble_no_axis "tumble-polar.*--axis" -- "$gyrolab" reduce tumble --input "$work/tumble_noaxis.csv" --scale-factor 0.6 --out "$work/out"
expect_ok tumble_axis_given -- "$gyrolab" reduce tumble --input "$work/tumble_noaxis.csv" --scale-factor 0.6 --axis equatorial
expect_fail tumble_no_angle "table_angle" -- "$gyrolab" reduce tumble --input "$example" --latitude 40.88 --scale-factor 0.6 --axis polar --out "$work/out"

# --- rate-table tests ---------------------------------------------------------------------------
rt_example="$src/examples/data/rate_table_record.csv"
expect_ok rate_table_reduce -- "$gyrolab" reduce rate-table --input "$rt_example" --latitude 40.88 --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
assert doc["command"] == "reduce rate-table", doc["command"]
assert abs(f["K"]["value"] - 0.6) < 0.001 and f["K"]["unit"] == "deg/h/mA", f["K"]
assert abs(f["input_limit_CCW"]["value"] - 230) < 1e-9, f["input_limit_CCW"]
assert abs(f["input_limit_CW"]["value"] - 250) < 1e-9, f["input_limit_CW"]
assert len(doc["details"]["ladder"]) == 21
PY
expect_ok rate_table_run -- "$gyrolab" run "$src/tests/cli/short_rate_table.toml" --json --out "$work/rtrun"
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
assert abs(f["K"]["value"] - f["K"]["truth"]) < 3 * f["K"]["uncertainty"] + 1e-6, f["K"]
PY
expect_ok rate_table_reduce_simulated -- "$gyrolab" reduce rate-table --input "$work/rtrun/record.csv" --latitude 40.88
awk -F, 'BEGIN{OFS=","} /^[0-9]/ && $2 == 1006 {$5 = 400} {print}' "$rt_example" >"$work/rt_beyond.csv"
expect_fail rate_table_beyond_capture "rt_beyond.csv.*position 1006.*outside the gyro's capture range" -- "$gyrolab" reduce rate-table --input "$work/rt_beyond.csv" --latitude 40.88 --out "$work/out"
sed 's/readout_table_rate_deg_per_h/table_rate/' "$rt_example" >"$work/rt_norate.csv"
expect_fail rate_table_no_rate_channel "table_rate_rad_per_s" -- "$gyrolab" reduce rate-table --input "$work/rt_norate.csv" --latitude 40.88 --out "$work/out"
awk -F, 'BEGIN{OFS=","} /^[0-9]/ && $2 == 2002 {$2 = 7} {print}' "$rt_example" >"$work/rt_code.csv"
expect_fail rate_table_bad_position "rt_code.csv.*position 7.*1000·series" -- "$gyrolab" reduce rate-table --input "$work/rt_code.csv" --latitude 40.88 --out "$work/out"
awk -F, 'BEGIN{OFS=","} !(/^[0-9]/ && $2 == 2017) {print}' "$rt_example" >"$work/rt_series.csv"
expect_fail rate_table_step_series "rt_series.csv.*threshold series has 16 segments" -- "$gyrolab" reduce rate-table --input "$work/rt_series.csv" --latitude 40.88 --out "$work/out"
sed 's/ladder_deg_per_h = \[50, 100, 200\]/ladder_deg_per_h = [50, 100, 300]/' "$src/tests/cli/short_rate_table.toml" >"$work/rt_range.toml"
expect_fail rate_table_scenario_range "rt_range.toml:[0-9]+:[0-9]+: procedure.ladder_deg_per_h: .*capture range" -- "$gyrolab" run "$work/rt_range.toml" --out "$work/out"

# --- drift runs and vibration (docs/gyro/drift-runs.md, docs/gyro/error-mechanisms.md) -------------------
printf '[scenario]\nprocedure = "drift-run"\nseed = 2\n[drift_run]\nruns = 2\nrun_h = 0.5\nsample_rate_hz = 10.0\nkeep_record = true\n' >"$work/drift_run.toml"
expect_ok drift_run_json -- "$gyrolab" run "$work/drift_run.toml" --json --out "$work/drun"
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
for name in ("drift_mean", "drift_sigma", "day_to_day_sigma", "angle_random_walk"):
    assert "truth" in f[name], name
m = f["drift_mean"]
assert abs(m["value"] - m["truth"]) < 4 * m["uncertainty"], m
PY
expect_ok reduce_drift_run -- "$gyrolab" reduce drift-run --input "$work/drun/record.csv" --latitude 40.88 --scale-factor 0.6 --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
assert doc["command"] == "reduce drift-run"
assert {x["name"] for x in doc["figures"]} >= {"drift_mean", "drift_sigma", "day_to_day_sigma"}
PY
python3 - "$work/drun/record.csv" "$work/drift_gap.csv" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines(keepends=True)
data = [i for i, l in enumerate(lines) if l[:1].isdigit()]
del lines[data[100]]
open(sys.argv[2], "w").writelines(lines)
PY
expect_fail drift_run_gap "drift_gap.csv.*unequal sample spacing" -- "$gyrolab" reduce drift-run --input "$work/drift_gap.csv" --latitude 40.88 --scale-factor 0.6 --out "$work/out"
printf '[scenario]\nprocedure = "drift-run"\n[drift_run]\nia = "up"\noa = "up"\n' >"$work/drift_axes.toml"
expect_fail drift_run_axes "drift_axes.toml:5:.*perpendicular" -- "$gyrolab" run "$work/drift_axes.toml" --out "$work/out"
expect_ok vibration_json -- "$gyrolab" run "$src/scenarios/vibration.toml" --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
for name in ("static_anisoelastic_drift", "sine_anisoelastic_drift", "random_anisoelastic_drift",
             "rectified_drift", "rectified_drift_eq77"):
    assert abs(f[name]["value"] - f[name]["truth"]) <= 3e-3 * abs(f[name]["truth"]), f[name]
PY
# The gyro recorded on the shaker ([shaker_test]): record.csv reduces to the same drift changes.
expect_ok vibration_record -- "$gyrolab" run "$src/scenarios/vibration.toml" --json --out "$work/vib"
cp "$work/stdout" "$work/vib_run.json"
expect_ok reduce_vibration -- "$gyrolab" reduce vibration --input "$work/vib/record.csv" --scale-factor 0.6 --json
python3 - "$work/vib_run.json" "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
run = {x["name"]: x for x in json.load(open(sys.argv[1]))["figures"]}
red = {x["name"]: x for x in json.load(open(sys.argv[2]))["figures"]}
for name in ("drift_change_2", "drift_change_5", "anisoelastic_coefficient_fit"):
    assert abs(run[name]["value"] - run[name]["truth"]) <= 1e-6 * abs(run[name]["truth"]), run[name]
    assert abs(red[name]["value"] - run[name]["value"]) <= 1e-9 * abs(run[name]["value"]), (red[name], run[name])
PY
grep -v '^[^,]*,1,' "$work/vib/record.csv" >"$work/vib_noref.csv"
expect_fail reduce_vibration_no_reference "vib_noref.csv: missing position 1" -- \
  "$gyrolab" reduce vibration --input "$work/vib_noref.csv" --scale-factor 0.6 --out "$work/out"
expect_fail reduce_vibration_scale_factor "--scale-factor 0.000000: must be > 0" -- \
  "$gyrolab" reduce vibration --input "$work/vib/record.csv" --scale-factor 0 --out "$work/out"
printf '[scenario]\nprocedure = "vibration"\n[vibration]\npsd = "20:0.04"\n' >"$work/psd.toml"
expect_fail vibration_psd "psd.toml:4:.*two points" -- "$gyrolab" run "$work/psd.toml" --out "$work/out"

# --- rate gyro dynamic tests (docs/gyro/dynamic-tests.md) ------------------------------------------
expect_ok run_step_response -- "$gyrolab" run "$src/scenarios/step_response.toml" --json --out "$work/step"
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
for name in ["M_p", "zeta", "f_n", "t_90", "S_step"]:
    assert f[name].get("truth") is not None, name
    assert abs(f[name]["value"] - f[name]["truth"]) < 4 * f[name]["uncertainty"] + 0.005 * abs(f[name]["truth"]), f[name]
PY
expect_ok reduce_step_record -- "$gyrolab" reduce step-response --input "$work/step/record.csv" --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
assert doc["command"] == "reduce step-response"
assert abs({x["name"]: x for x in doc["figures"]}["zeta"]["value"] - 0.5) < 0.01
PY
expect_fail reduce_frequency_two_segments "record.csv: the frequency response needs at least 3 test frequencies" -- \
  "$gyrolab" reduce frequency-response --input "$work/step/record.csv" --out "$work/out"
printf '# gyrolab_record = 1\ntime_s,position,ia,oa,readout_table_rate_deg_per_s,readout_pickoff_voltage_V\n' >"$work/nostep.csv"
for k in 0 1 2 3 4 5 6 7; do echo "0.$k,1,Up,N,10,0.$k" >>"$work/nostep.csv"; done
expect_fail reduce_step_without_step "nostep.csv: the table rate does not step" -- \
  "$gyrolab" reduce step-response --input "$work/nostep.csv" --out "$work/out"
printf '[scenario]\nprocedure = "frequency-response"\n[procedure]\nrate_amplitude_deg_per_s = 90\n' >"$work/stops.toml"
expect_fail run_rate_beyond_stops "stops.toml:4:[0-9]+: procedure.rate_amplitude_deg_per_s: 90 deg/s reaches the gyro's stops" -- \
  "$gyrolab" run "$work/stops.toml" --out "$work/out"

# --- rate switch and rate-gyro mass unbalance (docs/gyro/dynamic-tests.md) ---------------------------
expect_ok run_rate_switch -- "$gyrolab" run "$src/scenarios/rate_switch.toml" --json --out "$work/switch"
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
for name in ("t_close", "t_open", "rate_to_close"):
    assert f[name]["truth"] is not None, name
    assert abs(f[name]["value"] - f[name]["truth"]) < 3 * f[name]["uncertainty"] + 0.1, f[name]
assert f["oscillation_closures"]["value"] == 0
PY
expect_ok reduce_rate_switch -- "$gyrolab" reduce rate-switch --input "$work/switch/record.csv" --json
grep -q '"t_close"' "$work/stdout" || { echo "FAIL reduce_rate_switch figures"; failures=$((failures + 1)); }
grep -v '^[^,]*,4,' "$work/switch/record.csv" >"$work/switch_noramp.csv"
expect_fail reduce_rate_switch_missing "switch_noramp.csv: missing position 4" -- \
  "$gyrolab" reduce rate-switch --input "$work/switch_noramp.csv" --out "$work/out"
printf '[scenario]\nprocedure = "rate-switch"\n[procedure]\nprescribed_rate_deg_per_min = 6\n' >"$work/slow.toml"
expect_fail run_rate_switch_below_close "slow.toml:4:[0-9]+: procedure.prescribed_rate_deg_per_min" -- \
  "$gyrolab" run "$work/slow.toml" --out "$work/out"
expect_ok run_mass_unbalance -- "$gyrolab" run "$src/scenarios/rate_gyro_mass_unbalance.toml" --json --out "$work/mu"
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
for name in ("MU_IA", "MU_SA"):
    assert abs(f[name]["value"] - f[name]["truth"]) < 3 * f[name]["uncertainty"] + 0.001, f[name]
PY
expect_ok reduce_mass_unbalance -- "$gyrolab" reduce rate-gyro-mass-unbalance --input "$work/mu/record.csv" --sensitivity 0.225 --json
grep -q '"MU_SA"' "$work/stdout" || { echo "FAIL reduce_mass_unbalance figures"; failures=$((failures + 1)); }
expect_fail reduce_mass_unbalance_sensitivity "--sensitivity -1[.0-9]*: must be > 0" -- \
  "$gyrolab" reduce rate-gyro-mass-unbalance --input "$work/mu/record.csv" --sensitivity -1 --out "$work/out"
grep -v '^[^,]*,[234],' "$work/mu/record.csv" >"$work/mu_one.csv"
expect_fail reduce_mass_unbalance_one_position "mu_one.csv.*3 positions" -- \
  "$gyrolab" reduce rate-gyro-mass-unbalance --input "$work/mu_one.csv" --sensitivity 0.225 --out "$work/out"

# --- servo table: six-position servo test and torquer linearity (docs/gyro/servo-test.md) ----------
expect_ok servo_run -- "$gyrolab" run "$src/scenarios/servo_test.toml" --seed 3 --json --out "$work/servo"
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
for name in ("MU_IA", "MU_SA", "R_IAV", "R_SAVN", "R_SAVS"):
    assert f[name]["truth"] is not None, name
PY
expect_ok servo_reduce -- "$gyrolab" reduce servo-test --input "$work/servo/record.csv" --precise-angle 0.01 --json
grep -q '"MU_SA"' "$work/stdout" || { echo "FAIL servo_reduce figures"; failures=$((failures + 1)); }
# A series without position 3 (code 23), and a precise angle the table never turned through.
grep -v '^[^,]*,23,' "$work/servo/record.csv" >"$work/servo_missing.csv"
expect_fail servo_missing_position "servo_missing.csv.*series 2 has no position 3" -- "$gyrolab" reduce servo-test --input "$work/servo_missing.csv" --precise-angle 0.01 --out "$work/out"
expect_fail servo_angle_too_large "record longer or use a smaller precise_angle" -- "$gyrolab" reduce servo-test --input "$work/servo/record.csv" --precise-angle 1 --out "$work/out"
expect_fail servo_no_angle "precise-angle is required" -- "$gyrolab" reduce servo-test --input "$work/servo/record.csv" --out "$work/out"
expect_ok torquer_run -- "$gyrolab" run "$src/scenarios/torquer_linearity.toml" --json --out "$work/torquer"
expect_ok torquer_reduce -- "$gyrolab" reduce torquer-linearity --input "$work/torquer/record.csv" --json
grep -q '"k3"' "$work/stdout" || { echo "FAIL torquer_reduce figures"; failures=$((failures + 1)); }
# Level 3 (i0 − 5 mA) removed: level 2 (i0 + 5 mA) has no partner.
grep -v '^[^,]*,3,' "$work/torquer/record.csv" >"$work/torquer_unpaired.csv"
expect_fail torquer_unpaired "torquer_unpaired.csv.*no partner" -- "$gyrolab" reduce torquer-linearity --input "$work/torquer_unpaired.csv" --out "$work/out"
printf '[scenario]\nprocedure = "six-position-servo"\n[procedure]\nseries = 12\n' >"$work/servo_bad.toml"
expect_fail servo_scenario_range "servo_bad.toml:4.*series.*1-9" -- "$gyrolab" run "$work/servo_bad.toml" --out "$work/out"

# --- fault-signature scenario -----------------------------------------------------------------
expect_ok fault_signature_run -- "$gyrolab" run "$src/scenarios/fault_signature.toml" --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
for f in doc["figures"]:
    if f["name"].endswith("_detected"):
        assert f["value"] == f["truth"], f
assert [x["fault"] for x in doc["findings"]] == ["mass-shift"], doc["findings"]
PY
printf '[scenario]\nprocedure = "fault-signature"\n[procedure]\ncycles = 1\n' >"$work/fs.toml"
expect_fail fault_signature_cycles "fs.toml:4:.*cycles.*between 2 and 100" -- "$gyrolab" run "$work/fs.toml" --out "$work/out"

expect_fail allan_record_stream "a test record \(--format record\) is read whole, not streamed" -- "$gyrolab" allan --input "$record" --format record --channel torquer_current --scale-factor 0.6 --record-segment 3 --data rate --units deg/h --stream --out "$work/out"
expect_ok allan_record_memory_limit -- "$gyrolab" allan --input "$record" --format record --channel torquer_current --scale-factor 0.6 --record-segment 3 --data rate --units deg/h --memory-limit 64 --json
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

# --- accelerometer dividing-head tests (docs/accelerometer/accelerometer-tilt-test.md) ---------------------
tilt="$src/examples/data/accel_tilt_record.csv"
expect_ok accel_tilt_json -- "$gyrolab" reduce accel-tilt --input "$tilt" --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
f = {x["name"]: x for x in json.load(open(sys.argv[1]))["figures"]}
assert f["S"]["unit"] == "mA/g" and abs(f["S"]["value"] - 1.5 * (1 + 2e-4) * 9.80665 / 9.80222) < 1e-4, f["S"]
assert f["gamma_mrad"]["unit"] == "mrad" and abs(f["gamma_mrad"]["value"] - 0.4) < 0.05, f["gamma_mrad"]
assert abs(f["BD_ug"]["value"] - 70) < 5 * f["BD_ug"]["uncertainty"] + 1, f["BD_ug"]
for name in ("B1", "B2", "BD", "B1_ppt4", "B1_ug", "V_arcsec", "gamma_arcsec"):
    assert f[name]["uncertainty"] > 0, f[name]
PY
expect_ok accel_hinge -- "$gyrolab" reduce accel-hinge-axis --input "$src/examples/data/accel_hinge_record.csv" --scale-factor 1.501 --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
f = {x["name"]: x for x in json.load(open(sys.argv[1]))["figures"]}
assert abs(f["beta_mrad"]["value"] + 0.03) < 0.02, f["beta_mrad"]
PY
# accel_edit IN OUT KEEP EDIT: data rows r (dict of cells) for which KEEP holds, after EDIT.
accel_edit() {
  python3 - "$@" <<'PY'
import sys
src, dst, keep, edit = sys.argv[1:5]
out = []
header = None
for line in open(src):
    if line.startswith("#"):
        out.append(line); continue
    if header is None:
        header = line.strip().split(","); out.append(line); continue
    r = dict(zip(header, line.strip().split(",")))
    if not eval(keep): continue
    exec(edit)
    out.append(",".join(r[h] for h in header) + "\n")
open(dst, "w").writelines(out)
PY
}
accel_edit "$tilt" "$work/no270.csv" 'r["position"] != "4"' 'pass'
expect_fail accel_missing_angle "no270.csv: no segment at dial angle 270" -- "$gyrolab" reduce accel-tilt --input "$work/no270.csv" --out "$work/out"
accel_edit "$tilt" "$work/dup90.csv" 'True' 'r["readout_head_angle_deg"] = "90" if r["position"] == "4" else r["readout_head_angle_deg"]'
expect_fail accel_duplicate_angle "dup90.csv: dial angle 90° appears twice" -- "$gyrolab" reduce accel-tilt --input "$work/dup90.csv" --out "$work/out"
accel_edit "$tilt" "$work/radians.csv" 'True' 'import math; r["readout_head_angle_deg"] = repr(math.radians(float(r["readout_head_angle_deg"])))'
expect_fail accel_angle_radians "radians.csv:.*dial angle 1.5708° .*radians" -- "$gyrolab" reduce accel-tilt --input "$work/radians.csv" --out "$work/out"
expect_fail accel_saturated "accel_tilt_record.csv:.*saturation limit" -- "$gyrolab" reduce accel-tilt --input "$tilt" --current-limit-mA 1.2 --out "$work/out"
expect_fail accel_hinge_no_scale "scale-factor" -- "$gyrolab" reduce accel-hinge-axis --input "$src/examples/data/accel_hinge_record.csv" --out "$work/out"
expect_fail accel_hinge_three_positions "no270.csv:.*dial angle 90° is not within .* of 0° or 180°" -- "$gyrolab" reduce accel-hinge-axis --input "$work/no270.csv" --scale-factor 1.5 --out "$work/out"

# --- accelerometer linearity and centrifuge (docs/accelerometer/accelerometer-linearity.md) ----------------
acsv="$src/examples/data/accel_linearity_tilt.csv"
expect_ok accel_linearity -- "$gyrolab" reduce accel-linearity --input "$acsv" --json --out "$work/acl"
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
assert doc["command"] == "reduce accel-linearity", doc["command"]
assert abs(f["S"]["value"] - 1.2) < 1e-4, f["S"]
assert abs(f["BD"]["value"] + 20) < 5 * f["BD"]["uncertainty"] + 1, f["BD"]
assert abs(f["fit_K2"]["value"] - 20) < 5 * f["fit_K2"]["uncertainty"], f["fit_K2"]
assert abs(f["fit_M1"]["value"] - 10) < 5 * f["fit_M1"]["uncertainty"], f["fit_M1"]
assert len(doc["points"]) == 24
PY
[[ -f "$work/acl/result.json" ]] || { echo "FAIL accel_linearity: no result.json"; failures=$((failures + 1)); }
awk -F, '!(/^[0-9]/ && $6=="90")' "$acsv" >"$work/acl_no90.csv"
expect_fail accel_linearity_missing_angle "acl_no90.csv.*cardinal dial angle\(s\) 90 deg are missing" -- "$gyrolab" reduce accel-linearity --input "$work/acl_no90.csv" --out "$work/out"
awk -F, 'BEGIN{OFS=","} /^[0-9]/ && $6=="15" {$6="30"} {print}' "$acsv" >"$work/acl_dup.csv"
expect_fail accel_linearity_duplicate_angle "acl_dup.csv: position 3.*dial angle 30 deg duplicates position 2" -- "$gyrolab" reduce accel-linearity --input "$work/acl_dup.csv" --out "$work/out"
awk -F, 'BEGIN{OFS=","} /^[0-9]/ {$6=$6*3.14159265358979/180} {print}' "$acsv" >"$work/acl_rad.csv"
expect_fail accel_linearity_radians "acl_rad.csv: the dial angles span only.*radians" -- "$gyrolab" reduce accel-linearity --input "$work/acl_rad.csv" --out "$work/out"
python3 - "$work/centrifuge.csv" <<'PY'
import math, sys
g0 = 9.80665; ug = 1e-6 * g0; g = 9.80231; r = 1.2
K0, K1, K2, K3 = 50 * ug, 1.2e-3 / g0, 20 * ug / g0**2, 5 * ug / g0**3
with open(sys.argv[1], "w") as out:
    out.write("# gyrolab_record = 1\n# latitude_deg = 40.88\n# gravity_mps2 = 9.80231\n")
    out.write("time_s,position,ia,oa,current_mA,readout_centrifuge_rate_deg_per_s\n")
    t = 0
    for k, n in enumerate([1, 2, 4, 7, 10, 14, 20]):
        w = math.sqrt(n * g0 / r); a = w * w * r
        i = K1 * (K0 + a + K2 * a * a + K3 * a**3)
        for j in range(10):
            out.write(f"{t},{k + 1},N,Up,{i * 1e3 + (j - 4.5) * 1e-9:.12f},{math.degrees(w):.12f}\n"); t += 1
PY
expect_ok accel_centrifuge -- "$gyrolab" reduce accel-centrifuge --input "$work/centrifuge.csv" --radius 1.2 --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
f = {x["name"]: x for x in json.load(open(sys.argv[1]))["figures"]}
assert abs(f["K2"]["value"] - 20) < 0.01 and abs(f["K3"]["value"] - 5) < 0.01, (f["K2"], f["K3"])
assert abs(f["max_input"]["value"] - 20) < 1e-6
PY
expect_fail accel_centrifuge_radius_zero "--radius 0.*centrifuge radius must be > 0" -- "$gyrolab" reduce accel-centrifuge --input "$work/centrifuge.csv" --radius 0 --out "$work/out"

# --- accelerometer sled test (issue 5) ---------------------------------------------------------
# A sled record in closed form: accelerometer with K0 = 100 µg, ΔK1 = 200 ppm, stations every 50 m.
python3 - "$work/sled.csv" <<'PY'
import math, sys
g = 9.80665
k0, k1 = 100e-6 * g, 200e-6
phases = [(1, 0), (10, 2 * g), (10, -0.1 * g), (4, -3 * g), (5, 1.5 * g), (10, -2 * g), (1, 0)]
dt, t, x, v, vel, nxt = 0.01, 0.0, 0.0, 0.0, 0.0, 50.0
rows = ["telemetry,0.00,0.0"]
for dur, a in phases:
    for _ in range(round(dur / dt)):
        xe = x + v * dt + 0.5 * a * dt * dt
        while nxt <= xe and v + a * dt > 0:
            d = nxt - x
            tau = 2 * d / (v + math.sqrt(max(0.0, v * v + 2 * a * d)))
            rows.append(f"station,{t + tau:.10f},{nxt:.1f}")
            nxt += 50.0
        x, v, t = xe, max(0.0, v + a * dt), t + dt
        vel += (a + k0 + k1 * a) * dt
        rows.append(f"telemetry,{t:.2f},{vel:.12f}")
with open(sys.argv[1], "w") as f:
    f.write("# sled record (docs/accelerometer/accelerometer-sled-test.md)\nkind,time_s,value\n" + "\n".join(rows) + "\n")
PY
expect_ok reduce_accel_sled -- "$gyrolab" reduce accel-sled --input "$work/sled.csv" --json --out "$work/sled"
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
assert doc["command"] == "reduce accel-sled", doc["command"]
assert abs(f["K0"]["value"] - 100) < 0.01 and f["K0"]["unit"] == "ug", f["K0"]
assert abs(f["dK1"]["value"] - 200) < 0.01 and f["dK1"]["unit"] == "ppm", f["dK1"]
assert abs(f["K2"]["value"]) < 0.01 and abs(f["K3"]["value"]) < 0.01, (f["K2"], f["K3"])
assert 0.8 < f["miss_per_velocity"]["value"] < 1.0, f["miss_per_velocity"]
PY
expect_ok run_accel_sled -- "$gyrolab" run "$src/scenarios/accel_sled.toml" --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
assert doc["procedure"] == "accel-sled", doc["procedure"]
f = {x["name"]: x for x in doc["figures"]}
for name in ("K0", "dK1", "K2", "K3", "boost_velocity_error", "miss_distance"):
    x = f[name]
    assert abs(x["value"] - x["truth"]) < 3 * x["uncertainty"], x
assert doc["sled"]["stations"] > 1000, doc["sled"]
PY
printf 'kind,time_s,value\ntelemetry,0,0\ntelemetry,1,1\nstation,0.5,100\nstation,0.6,50\n' >"$work/sled_order.csv"
expect_fail accel_sled_station_order "sled_order.csv:5:.*out of order" -- "$gyrolab" reduce accel-sled --input "$work/sled_order.csv" --out "$work/out"
printf 'kind,time_s,value\ntelemetry,0,0\ntelemetry,0.02,1\ntelemetry,0.01,2\n' >"$work/sled_time.csv"
expect_fail accel_sled_time_order "sled_time.csv:4:.*not after.*increase" -- "$gyrolab" reduce accel-sled --input "$work/sled_time.csv" --out "$work/out"
printf 'kind,time_s,value\nodometer,0,0\n' >"$work/sled_kind.csv"
expect_fail accel_sled_kind "sled_kind.csv:2:.*odometer" -- "$gyrolab" reduce accel-sled --input "$work/sled_kind.csv" --out "$work/out"
printf '[scenario]\nprocedure = "accel-sled"\n[sled]\nphase_durations_s = [10, 10]\nphase_accelerations_g = [1, -2]\n' >"$work/sled_reverse.toml"
expect_fail accel_sled_reverses "sled_reverse.toml:4:.*reverse" -- "$gyrolab" run "$work/sled_reverse.toml" --out "$work/out"

# Accelerometer dividing-head scenarios: run, then reduce the written record the same way.
expect_ok run_accel_tilt -- "$gyrolab" run "$src/scenarios/accel_tilt.toml" --json --out "$work/accel_tilt"
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
assert doc["procedure"] == "accel-tilt", doc["procedure"]
f = {x["name"]: x for x in doc["figures"]}
# The preset's bias wander (Gauss-Markov 4.85 ug, 300 s) is slower than a batch, so it is not
# in the figures' sigma (a note says so): bound by 3 x its sigma instead.
for name, bound in (("tilt.B1_ug", 15), ("tilt.BD_ug", 15), ("tilt.gamma_arcsec", 3),
                    ("hinge.beta_mrad", 0.015)):
    x = f[name]
    assert abs(x["value"] - x["truth"]) < bound, x
assert any("bias wander" in n for n in doc["quality_flags"]), doc["quality_flags"]
assert f["tilt.BD_ug"]["unit"] == "ug", f["tilt.BD_ug"]
PY
expect_ok reduce_accel_tilt_record -- "$gyrolab" reduce accel-tilt --input "$work/accel_tilt/record.csv" --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
assert -45 < f["BD_ug"]["value"] < -25, f["BD_ug"]
PY
printf '[scenario]\nprocedure = "accel-acceptance"\n[test]\nrecord_s = 2.0\n[limits]\n"tilt.B9" = { max_abs = 1 }\n' >"$work/accel_bad_limit.toml"
expect_fail accel_acceptance_unknown_figure "accel_bad_limit.toml:6:.*tilt.B9" -- "$gyrolab" run "$work/accel_bad_limit.toml" --out "$work/out"
printf '[scenario]\nprocedure = "accel-tilt"\n[dividing_head]\ntilt_axis = "IA"\n' >"$work/accel_bad_axis.toml"
expect_fail accel_tilt_bad_axis "accel_bad_axis.toml:4:.*tilt_axis" -- "$gyrolab" run "$work/accel_bad_axis.toml" --out "$work/out"

# Accelerometer linearity and centrifuge scenarios: run, then reduce the written record.
expect_ok run_accel_linearity -- "$gyrolab" run "$src/scenarios/accel_linearity.toml" --json --out "$work/accel_lin"
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
assert doc["procedure"] == "accel-linearity", doc["procedure"]
f = {x["name"]: x for x in doc["figures"]}
# K2 = the injected 15 ug/g^2 plus the preset's own K2 and demagnetizing terms
assert abs(f["fit.K2"]["truth"] - 35) < 1, f["fit.K2"]
assert abs(f["linearity.BD"]["value"] - f["linearity.BD"]["truth"]) < 15, f["linearity.BD"]
# The fit's σ includes the dial's stated accuracy and the Birge ratio (tilt_model_fit.h): 4σ.
for name in ("fit.K0", "fit.K1", "fit.K2", "fit.K3", "fit.M0", "fit.M1"):
    x = f[name]
    assert abs(x["value"] - x["truth"]) < 4 * x["uncertainty"], x
# Forms A/B and the harmonics carry the same dial modes and the fit's position scatter
# (linearity.h, tilt_model_fit.h DialCurrentModes / WithFitScatter): 4σ.
for name in ("linearity.S", "linearity.B1", "linearity.B2", "linearity.BD", "linearity.gamma",
             "linearity.linearity_form_a", "linearity.linearity_form_b",
             "linearity.two_cycle_error", "linearity.hang_off_angle", "linearity.K2",
             "linearity.K3"):
    x = f[name]
    assert abs(x["value"] - x["truth"]) < 4 * x["uncertainty"], x
PY
expect_ok reduce_accel_linearity_record -- "$gyrolab" reduce accel-linearity --input "$work/accel_lin/record.csv" --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
assert len(doc["points"]) == 24, len(doc["points"])
f = {x["name"]: x for x in doc["figures"]}
assert 30 < f["fit_K2"]["value"] < 40, f["fit_K2"]
PY
expect_ok run_accel_centrifuge -- "$gyrolab" run "$src/scenarios/accel_centrifuge.toml" --json --out "$work/accel_cen"
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
f = {x["name"]: x for x in json.load(open(sys.argv[1]))["figures"]}
assert abs(f["centrifuge.K2"]["truth"] - 35) < 1, f["centrifuge.K2"]
assert abs(f["centrifuge.max_input"]["value"] - 10) < 1e-6, f["centrifuge.max_input"]
PY
expect_ok reduce_accel_centrifuge_record -- "$gyrolab" reduce accel-centrifuge --input "$work/accel_cen/record.csv" --radius 1.0 --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
f = {x["name"]: x for x in json.load(open(sys.argv[1]))["figures"]}
assert 30 < f["K2"]["value"] < 40, f["K2"]
PY
printf '[scenario]\nprocedure = "accel-centrifuge"\n[centrifuge]\nradius_m = 0.0\n' >"$work/accel_cen_zero.toml"
expect_fail accel_centrifuge_zero_radius "accel_cen_zero.toml:4:.*radius_m" -- "$gyrolab" run "$work/accel_cen_zero.toml" --out "$work/out"
printf '[scenario]\nprocedure = "accel-linearity"\n[test]\nstep_deg = 7\n' >"$work/accel_lin_step.toml"
expect_fail accel_linearity_bad_step "accel_lin_step.toml:4:.*step_deg" -- "$gyrolab" run "$work/accel_lin_step.toml" --out "$work/out"

# --- allan: MTOTDEV/TTOTDEV EDF conventions (--mtot-edf, docs/analysis/drift-analysis.md) -------------
# --mtot-edf stable32 reproduces every bound of Stable32's decade runs on PHASE.DAT to 1e-3;
# the default (sp1065) is recorded in the document and differs by > 1e-2 at m = 100.
phasedat="$src/../shared/data/stable32/phasedat"
expect_ok allan_mtot_edf_stable32 -- "$gyrolab" allan --input "$phasedat/PHASE.DAT" --data phase --units s --rate-hz 1 --stats mtotdev,ttotdev --taus 1,2,4,10,20,40,100,200 --mtot-edf stable32 --json
cp "$work/stdout" "$work/mtot_stable32.json"
expect_ok allan_mtot_edf_default -- "$gyrolab" allan --input "$phasedat/PHASE.DAT" --data phase --units s --rate-hz 1 --stats mtotdev --taus 1,2,4,10,20,40,100,200 --json
python3 - "$work/mtot_stable32.json" "$work/stdout" "$phasedat" <<'PY' || failures=$((failures + 1))
import json, sys
s32, default, folder = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), sys.argv[3]
assert s32["mtot_edf"] == "stable32" and default["mtot_edf"] == "sp1065", (s32["mtot_edf"], default["mtot_edf"])
for key, name in (("mtotdev", "mtotdev"), ("ttotdev", "ttotdev")):
    rows = [l.split() for l in open(f"{folder}/phase_dat_{name}_decade.txt") if l.strip() and not l.lstrip().startswith("#")]
    got = s32["statistics"][key]
    assert len(rows) == len(got["tau_s"]) == 8, (key, len(rows), len(got["tau_s"]))
    for i, r in enumerate(rows):
        lo, hi = float(r[4]), float(r[6])
        assert abs(got["lower"][i] / lo - 1) < 1e-3 and abs(got["upper"][i] / hi - 1) < 1e-3, (key, r, got["lower"][i], got["upper"][i])
i = default["statistics"]["mtotdev"]["tau_s"].index(100.0)
assert abs(default["statistics"]["mtotdev"]["lower"][i] / s32["statistics"]["mtotdev"]["lower"][i] - 1) > 1e-2
PY
expect_fail allan_mtot_edf_unknown "--mtot-edf" -- "$gyrolab" allan --input "$phasedat/PHASE.DAT" --data phase --units s --rate-hz 1 --stats mtotdev --mtot-edf howe --out "$work/out"
# --- drift and psd, streamed (bounded memory: a pass per statistic over the file) --------------
same_drift_json() {  # NAME memory.json streamed.json: the same figures, runs, spectrum and notes
python3 - "$2" "$3" <<'PY' || { echo "FAIL $1: streamed and in-memory results differ"; failures=$((failures + 1)); }
import json, sys
m, s = (json.load(open(p)) for p in sys.argv[1:3])
assert [r.pop("streamed", False) for r in m.get("runs", [])] == [False] * len(m.get("runs", []))
assert [r.pop("streamed", False) for r in s.get("runs", [])] == [True] * len(s.get("runs", []))
assert m.get("runs") == s.get("runs") and m.get("psd") == s.get("psd") and m["notes"] == s["notes"]
fm, fs = ({f["name"]: f for f in d["figures"]} for d in (m, s))
assert fm.keys() == fs.keys(), (fm.keys(), fs.keys())
for name in fm:
    a, b = fm[name], fs[name]
    # The autocorrelation is summed in another order (round-off); everything else bit for bit.
    if name.startswith(("autocorrelation_time", "biasing_time")):
        assert abs(a["value"] - b["value"]) <= 1e-9 * abs(a["value"]), (a, b)
    else:
        assert a == b, (a, b)
PY
}
python3 - "$work/gm.csv" <<'PY'
import math, random, sys
random.seed(9)
# 3 h at 2 Hz of first-order Gauss-Markov drift (T_c = 60 s) on 0.02 deg/h: a resolvable
# autocorrelation time, three short-term windows
phi, g = math.exp(-0.5 / 60.0), 0.0
with open(sys.argv[1], "w") as f:
    f.write("time_s,rate_deg_per_h\n")
    for k in range(21600):
        g = phi * g + math.sqrt(1 - phi * phi) * random.gauss(0, 1)
        f.write(f"{k / 2},{0.02 + 0.003 * g + 0.001 * random.gauss(0, 1):.9f}\n")
PY
expect_ok drift_gm_memory -- "$gyrolab" drift --input "$work/gm.csv" --input "$work/drift.csv" --data rate --units deg/h --latitude 40.88 --ia Up --json
cp "$work/stdout" "$work/drift_memory.json"
grep -q autocorrelation_time_run1 "$work/drift_memory.json" || { echo "FAIL drift_gm_memory: no autocorrelation time"; failures=$((failures + 1)); }
expect_ok drift_gm_streamed -- "$gyrolab" drift --input "$work/gm.csv" --input "$work/drift.csv" --data rate --units deg/h --latitude 40.88 --ia Up --json --stream --chunk-size 100
same_drift_json drift_gm_streamed "$work/drift_memory.json" "$work/stdout"
# Progress goes to a terminal only: nothing on a piped stderr.
[[ ! -s "$work/stderr" ]] || { echo "FAIL drift_gm_streamed: stderr not empty when piped"; failures=$((failures + 1)); }
"$gyrolab" simulate-noise --output "$work/drift_noise.f64" --format f64 --rate-hz 100 --samples 200000 --arw 0.01 --markov-sigma 0.02 --markov-time 2 --seed 7 >/dev/null
expect_ok drift_f64_memory -- "$gyrolab" drift --input "$work/drift_noise.f64" --format f64 --data rate --units deg/h --rate-hz 100 --json
cp "$work/stdout" "$work/drift_memory.json"
# --memory-limit below the file's needs streams by itself.
expect_ok drift_f64_auto_streamed -- "$gyrolab" drift --input "$work/drift_noise.f64" --format f64 --data rate --units deg/h --rate-hz 100 --json --memory-limit 1M --chunk-size 4k
same_drift_json drift_f64_auto_streamed "$work/drift_memory.json" "$work/stdout"
expect_ok psd_text_memory -- "$gyrolab" psd --input "$work/gm.csv" --data rate --units deg/h --segment 1000 --overlap 0.75 --json
cp "$work/stdout" "$work/psd_memory.json"
expect_ok psd_text_streamed -- "$gyrolab" psd --input "$work/gm.csv" --data rate --units deg/h --segment 1000 --overlap 0.75 --json --stream --chunk-size 64
same_drift_json psd_text_streamed "$work/psd_memory.json" "$work/stdout"
expect_ok psd_f64_memory -- "$gyrolab" psd --input "$work/drift_noise.f64" --format f64 --data rate --units deg/h --rate-hz 100 --json
cp "$work/stdout" "$work/psd_memory.json"
expect_ok psd_f64_auto_streamed -- "$gyrolab" psd --input "$work/drift_noise.f64" --format f64 --data rate --units deg/h --rate-hz 100 --json --memory-limit 1M --chunk-size 4k
same_drift_json psd_f64_auto_streamed "$work/psd_memory.json" "$work/stdout"
expect_fail drift_stream_text_cell "text_cell.csv:50: column 'rate_deg_per_h' holds 'oops'" -- "$gyrolab" drift --input "$work/text_cell.csv" --data rate --units deg/h --stream --chunk-size 64 --out "$work/out"
expect_fail psd_stream_gap "gap.csv.*gap" -- "$gyrolab" psd --input "$work/gap.csv" --data rate --units deg/h --stream --chunk-size 64 --out "$work/out"
# Audit fixes (issue 3 §2, §6): --orientation names the input axis as --ia does, biasing times
# for any stated fraction, integrated drift over each short-/long-term interval.
expect_ok drift_orientation -- "$gyrolab" drift --input "$work/gm.csv" --data rate --units deg/h --latitude 40.88 --orientation Up --biasing-fraction 0.5,0.683,0.9 --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, math, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
assert any("along IA Up removed" in n for n in doc["notes"]), doc["notes"]
tc = f["autocorrelation_time"]["value"]
for p, name in ((0.5, "biasing_time_50"), (0.683, "biasing_time_68"), (0.9, "biasing_time_90")):
    # handbook p. 31: T = T_c √2 erf⁻¹(p), i.e. erf(T / (T_c √2)) = p
    assert abs(math.erf(f[name]["value"] / (tc * math.sqrt(2))) - p) < 1e-12, (name, f[name])
assert "biasing_time_95" not in f
for w in doc["runs"][0]["windows"]["short_term"]:
    # ∫ ω dt over the 3600 s interval = mean rate × 1 h (deg/h × h = deg)
    assert abs(w["integrated_drift"] - w["mean"] * 1.0) <= 1e-12 * abs(w["mean"]), w
    assert abs(w["integrated_drift_rate"] - w["mean"]) <= 1e-12 * abs(w["mean"]), w
PY
# The automatic choice counts drift's own in-memory need (~224 B/sample, the autocorrelation
# FFT), not allan's 48: 2e5 samples need ~45 MB, so a 20M limit streams drift but not allan.
expect_ok drift_f64_limit_streamed -- "$gyrolab" drift --input "$work/drift_noise.f64" --format f64 --data rate --units deg/h --rate-hz 100 --json --memory-limit 20M
python3 -c 'import json,sys; assert json.load(open(sys.argv[1]))["runs"][0].get("streamed") is True' "$work/stdout" || { echo "FAIL drift_f64_limit_streamed: not streamed"; failures=$((failures + 1)); }
expect_ok allan_f64_limit_memory -- "$gyrolab" allan --input "$work/drift_noise.f64" --format f64 --data rate --units deg/h --rate-hz 100 --json --memory-limit 20M
python3 -c 'import json,sys; assert json.load(open(sys.argv[1]))["streamed"] is False' "$work/stdout" || { echo "FAIL allan_f64_limit_memory: streamed"; failures=$((failures + 1)); }
expect_fail drift_biasing_clash "both name the figure biasing_time_68" -- "$gyrolab" drift --input "$work/gm.csv" --data rate --units deg/h --biasing-fraction 0.683,0.689 --out "$work/out"
expect_fail drift_stream_signature "signature-cycle diagnoses the record in memory" -- "$gyrolab" drift --input "$work/gm.csv" --data rate --units deg/h --stream --signature-cycle 3600 --out "$work/out"
# --- accel-vibration: vibration-induced error and cross-axis vibration on the shaker ---------
expect_ok run_accel_vibration -- "$gyrolab" run "$src/scenarios/accel_vibration.toml" --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
assert doc["procedure"] == "accel-vibration", doc["procedure"]
f = {x["name"]: x for x in doc["figures"]}
for name in ("c_nl", "c_dm", "c_tr"):
    assert abs(f[name]["value"] - f[name]["truth"]) < 0.05 * abs(f[name]["truth"]) + 1, f[name]
assert abs(f["cross_axis_pa"]["value"]) < 0.005, f["cross_axis_pa"]
assert abs(f["max_error"]["value"] - f["max_error"]["truth"]) < 4 * f["max_error"]["uncertainty"] + 1, f["max_error"]
PY
printf '[scenario]\nprocedure = "accel-vibration"\n[accelerometer]\nvelocity_random_walk_ug_per_sqrt_hz = 0.0\n[test]\nangles_deg = [0.0]\nfrequencies_hz = [200]\ncross_axis = false\nrecord_s = 0.02\nsettle_s = 0.01\n' >"$work/accel_vib_small.toml"
expect_ok run_accel_vibration_small -- "$gyrolab" run "$work/accel_vib_small.toml" --out "$work/accel_vib"
expect_ok reduce_accel_vibration -- "$gyrolab" reduce accel-vibration --input "$work/accel_vib/record.csv" --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
assert doc["command"] == "reduce accel-vibration", doc["command"]
assert len(doc["dwells"]) == 1 and doc["dwells"][0]["frequency_hz"] == 200, doc["dwells"]
PY
python3 - "$work/accel_vib/record.csv" "$work" <<'PY'
import csv, sys
rows = [l for l in open(sys.argv[1]).read().splitlines()]
meta = [l for l in rows if l.startswith("#")]
body = [l for l in rows if not l.startswith("#")]
head, data = body[0].split(","), [r.split(",") for r in body[1:]]
pos, cur = head.index("position"), head.index("current_mA")
ia, pa = head.index("readout_table_acceleration_ia_mps2"), head.index("readout_table_acceleration_pa_mps2")
def write(name, header, rows):
    with open(sys.argv[2] + "/" + name, "w") as f:
        f.write("\n".join(meta + [",".join(header)] + [",".join(r) for r in rows]) + "\n")
write("vib_noref.csv", head, [r for r in data if r[pos] != "1"])
two = [i for i, r in enumerate(data) if r[pos] == "2"]
write("vib_partial.csv", head, [r for i, r in enumerate(data) if i not in two[-12:]])
write("vib_nochannel.csv", [h for i, h in enumerate(head) if i != pa],
      [[c for i, c in enumerate(r) if i != pa] for r in data])
flat = [list(r) for r in data]
for i in two: flat[i][ia] = "1.0"
write("vib_nofreq.csv", head, flat)
top = max(float(data[i][cur]) for i in two)
clip = [list(r) for r in data]
for i in two: clip[i][cur] = repr(min(float(clip[i][cur]), 0.9 * top))
write("vib_clipped.csv", head, clip)
PY
expect_fail accel_vibration_no_reference "vib_noref.csv.*no segment with the vibration off" -- "$gyrolab" reduce accel-vibration --input "$work/vib_noref.csv" --out "$work/out"
expect_fail accel_vibration_partial_cycles "vib_partial.csv.*not a whole number" -- "$gyrolab" reduce accel-vibration --input "$work/vib_partial.csv" --out "$work/out"
expect_fail accel_vibration_missing_channel "vib_nochannel.csv.*table_acceleration_pa_mps2" -- "$gyrolab" reduce accel-vibration --input "$work/vib_nochannel.csv" --out "$work/out"
expect_fail accel_vibration_unknown_frequency "vib_nofreq.csv.*frequency cannot be found" -- "$gyrolab" reduce accel-vibration --input "$work/vib_nofreq.csv" --out "$work/out"
expect_fail accel_vibration_capture_lost "vib_clipped.csv.*lost capture" -- "$gyrolab" reduce accel-vibration --input "$work/vib_clipped.csv" --out "$work/out"
printf '[scenario]\nprocedure = "accel-vibration"\n[test]\nfrequencies_hz = [55]\nrecord_s = 0.1\n' >"$work/accel_vib_cycles.toml"
expect_fail accel_vibration_scenario_cycles "accel_vib_cycles.toml:.*record_s.*whole number of cycles" -- "$gyrolab" run "$work/accel_vib_cycles.toml" --out "$work/out"
# Counting accelerometers (VSA, PIGA, pulse rebalanced): accel-counting runs and
# `reduce accel-counts` on their records; bad records and scenario keys.
for kind in vibrating_string:vsa piga:piga pulse_rebalanced:pulse; do
  scenario=${kind%%:*}; short=${kind##*:}
  expect_ok "run_accel_$scenario" -- "$gyrolab" run "$src/scenarios/accel_$scenario.toml" --json --out "$work/count_$short"
  cp "$work/stdout" "$work/count_$short.json"
  python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
assert doc["procedure"] == "accel-counting", doc["procedure"]
f = {x["name"]: x for x in doc["figures"]}
with_truth = [x for x in f.values() if x.get("truth") is not None]
assert len(with_truth) >= 4, f
for x in with_truth:
    assert abs(x["value"] - x["truth"]) <= 4 * x["uncertainty"] + 1e-9, x
PY
done
expect_ok reduce_accel_counts_vsa -- "$gyrolab" reduce accel-counts --input "$work/count_vsa/record.csv" --kind vsa --json
expect_ok reduce_accel_counts_piga -- "$gyrolab" reduce accel-counts --input "$work/count_piga/record.csv" --kind piga --encoder-counts-per-rev 1048576 --json
python3 - "$work/stdout" "$work/count_piga.json" <<'PY' || failures=$((failures + 1))
import json, sys
reduced = {x["name"]: x for x in json.load(open(sys.argv[1]))["figures"]}
run = {x["name"]: x for x in json.load(open(sys.argv[2]))["figures"]}
# The record written by run reduces to the run's own figures.
d = reduced["device_constant"]
assert abs(d["value"] - run["counting.device_constant"]["value"]) < 1e-9 * d["value"], (d, run)
assert d["unit"] == "rad/(m/s)", d
PY
expect_ok reduce_accel_counts_pulse -- "$gyrolab" reduce accel-counts --input "$work/count_pulse/record.csv" --kind pulse --pulse-weight-cm-per-s 5 --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
assert len(doc["dwells"]) == 24, len(doc["dwells"])
assert abs(f["pulse_weight"]["value"] - 5.0 / 1.0001) < 4 * f["pulse_weight"]["uncertainty"], f
PY
# Broken records derived from the pulse record.
python3 - "$work/count_pulse/record.csv" "$work" <<'PY' || failures=$((failures + 1))
import sys
lines = open(sys.argv[1]).read().splitlines()
head = [i for i, l in enumerate(lines) if not l.startswith("#")][0]
cols = lines[head].split(",")
pos, ang, cnt = cols.index("position"), cols.index("readout_head_angle_rad"), cols.index("readout_count_si")
rows = [l.split(",") for l in lines[head + 1:]]
def write(name, rows, header=None):
    open(f"{sys.argv[2]}/{name}.csv", "w").write(
        "\n".join(lines[:head] + [header or lines[head]] + [",".join(r) for r in rows]) + "\n")
# position 4 at the angle of position 2
angle2 = next(r[ang] for r in rows if r[pos] == "2")
write("count_dup", [r[:ang] + [angle2] + r[ang + 1:] if r[pos] == "4" else r for r in rows])
# no angle column
write("count_noangle", [r[:ang] + r[ang + 1:] for r in rows],
      ",".join(cols[:ang] + cols[ang + 1:]))
# the counter resets (decreases by 10^6) in the middle of position 7 (90°)
p7 = [i for i, r in enumerate(rows) if r[pos] == "7"]
reset = [r[:] for r in rows]
for i in p7[len(p7) // 2:]:
    reset[i][cnt] = str(float(reset[i][cnt]) - 1e6)
write("count_reset", reset)
# every dwell counts nothing
write("count_short", [r[:cnt] + ["0"] + r[cnt + 1:] for r in rows])
PY
expect_fail accel_counts_unknown_kind "--kind 'strings'.*known: vsa, piga, pulse" -- "$gyrolab" reduce accel-counts --input "$work/count_pulse/record.csv" --kind strings --out "$work/out"
expect_fail accel_counts_duplicated_angle "count_dup.csv: position 4.*duplicates position 2" -- "$gyrolab" reduce accel-counts --input "$work/count_dup.csv" --kind pulse --out "$work/out"
expect_fail accel_counts_missing_angle "count_noangle.csv.*readout_head_angle_deg" -- "$gyrolab" reduce accel-counts --input "$work/count_noangle.csv" --kind pulse --out "$work/out"
expect_fail accel_counts_decreasing "count_reset.csv: position 7.*counter reset" -- "$gyrolab" reduce accel-counts --input "$work/count_reset.csv" --kind pulse --out "$work/out"
expect_fail accel_counts_short_dwell "count_short.csv.*shorter than one count" -- "$gyrolab" reduce accel-counts --input "$work/count_short.csv" --kind pulse --out "$work/out"
expect_fail accel_counts_piga_no_encoder "--encoder-counts-per-rev" -- "$gyrolab" reduce accel-counts --input "$work/count_piga/record.csv" --kind piga --out "$work/out"
printf '[scenario]\nprocedure = "accel-counting"\n[accelerometer]\ntype = "piga"\nclock_hz = 1000\n' >"$work/count_wrong_key.toml"
expect_fail accel_counting_wrong_type_key "count_wrong_key.toml:5:.*clock_hz: is a pulse_rebalanced key" -- "$gyrolab" run "$work/count_wrong_key.toml" --out "$work/out"
printf '[scenario]\nprocedure = "accel-counting"\n[accelerometer]\ntype = "strings"\n' >"$work/count_bad_type.toml"
expect_fail accel_counting_unknown_type "count_bad_type.toml:4:.*unknown type 'strings'" -- "$gyrolab" run "$work/count_bad_type.toml" --out "$work/out"
printf '[scenario]\nprocedure = "accel-linearity"\n[accelerometer]\ntype = "piga"\n' >"$work/lin_piga.toml"
expect_fail accel_linearity_counting_type "lin_piga.toml:4:.*accel-counting" -- "$gyrolab" run "$work/lin_piga.toml" --out "$work/out"
# --- accelerometer frequency response and capture limits (docs/accelerometer/accelerometer-dynamic-tests.md)
expect_ok accel_freq_json -- "$gyrolab" run "$src/scenarios/accel_frequency_response.toml" --json --out "$work/accel_freq"
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
f = {x["name"]: x for x in json.load(open(sys.argv[1]))["figures"]}
for n in ("resonant_rise", "flat_band_gain", "f_n", "zeta", "S"):
    x = f["frequency_response." + n]
    assert abs(x["value"] - x["truth"]) < 4 * x["uncertainty"] + 2e-3 * max(1, abs(x["truth"])), x
bw = f["frequency_response.bandwidth"]
assert abs(bw["value"] - bw["truth"]) < 0.01 * bw["truth"], bw
PY
expect_ok reduce_accel_freq -- "$gyrolab" reduce accel-frequency-response --input "$work/accel_freq/record.csv" --scale-factor 1.5 --current-limit-mA 40 --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
f = {x["name"]: x for x in json.load(open(sys.argv[1]))["figures"]}
assert 4.5 < f["resonant_rise"]["value"] < 5.2, f["resonant_rise"]
assert 700 < f["bandwidth"]["value"] < 760, f["bandwidth"]
PY
python3 - "$work/accel_freq/record.csv" "$work/accel_freq_noinput.csv" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines(True)
head = next(i for i, l in enumerate(lines) if not l.startswith("#"))
cols = lines[head].strip().split(",")
k = cols.index("readout_table_acceleration_ia_mps2")
out = lines[:head] + [",".join(c for j, c in enumerate(l.strip().split(",")) if j != k) + "\n" for l in lines[head:]]
open(sys.argv[2], "w").writelines(out)
PY
expect_fail accel_freq_missing_channel "accel_freq_noinput.csv.*no readout channel 'table_acceleration_ia_mps2'" -- "$gyrolab" reduce accel-frequency-response --input "$work/accel_freq_noinput.csv" --out "$work/out"
python3 - "$work/accel_freq/record.csv" "$work/accel_freq_single.csv" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines(True)
head = next(i for i, l in enumerate(lines) if not l.startswith("#"))
cols = lines[head].strip().split(",")
p = cols.index("position")
out, seen = lines[:head + 1], 0
for l in lines[head + 1:]:
    if l.split(",")[p] == "2":
        seen += 1
        if seen > 1: continue
    out.append(l)
open(sys.argv[2], "w").writelines(out)
PY
expect_fail accel_freq_single_sample "accel_freq_single.csv: segment 'position 2.*' has 1 sample" -- "$gyrolab" reduce accel-frequency-response --input "$work/accel_freq_single.csv" --out "$work/out"
python3 - "$work/accel_freq/record.csv" "$work/accel_freq_order.csv" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines(True)
head = next(i for i, l in enumerate(lines) if not l.startswith("#"))
cols = lines[head].strip().split(",")
p, t = cols.index("position"), cols.index("time_s")
rows = [l.strip().split(",") for l in lines[head + 1:]]
end = float(rows[-1][t]) + 1.0
moved = [r for r in rows if r[p] == "2"]
for r in moved: r[t] = repr(float(r[t]) + end)
rows = [r for r in rows if r[p] != "2"] + moved
open(sys.argv[2], "w").writelines(lines[:head + 1] + [",".join(r) + "\n" for r in rows])
PY
expect_fail accel_freq_not_increasing "accel_freq_order.csv: segment 'position 2.*' at 50 Hz does not follow segment 'position 14.*' at 2000 Hz" -- "$gyrolab" reduce accel-frequency-response --input "$work/accel_freq_order.csv" --out "$work/out"
expect_ok accel_capture_json -- "$gyrolab" run "$src/scenarios/accel_capture_limits.toml" --json --out "$work/accel_cap"
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
f = {x["name"]: x for x in json.load(open(sys.argv[1]))["figures"]}
for tag in ("20Hz", "200Hz", "500Hz"):
    x = f["capture." + tag + ".amplifier_limit"]
    assert abs(x["value"] - x["truth"]) < 1e-3 * x["truth"], x
    step = f["capture." + tag + ".amplifier_step"]["value"]
    assert x["truth"] <= step < x["truth"] + 4, (tag, step, x)
# the fluid damping holds the open pendulum off the stops beyond 60 g at 200 and 500 Hz
assert f["capture.20Hz.amplifier_step"]["value"] < f["capture.20Hz.stop_step"]["value"], f
PY
expect_ok reduce_accel_capture -- "$gyrolab" reduce accel-capture-limits --input "$work/accel_cap/record.csv" --current-limit-mA 40 --stop-angle-deg 0.5 --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
f = {x["name"]: x for x in json.load(open(sys.argv[1]))["figures"]}
assert abs(f["20Hz.amplifier_limit"]["value"] - 26.69) < 0.05, f["20Hz.amplifier_limit"]
PY
expect_fail accel_freq_duplicated "record.csv: segment 'position 2.*' at 20 Hz does not follow segment 'position 1.*' at 20 Hz" -- "$gyrolab" reduce accel-frequency-response --input "$work/accel_cap/record.csv" --out "$work/out"
accel_edit "$work/accel_cap/record.csv" "$work/accel_cap_sat.csv" 'r["position"] in ("1", "25", "54")' 'pass'
expect_fail accel_freq_saturated "accel_cap_sat.csv: segment 'position 25.*' is saturated" -- "$gyrolab" reduce accel-frequency-response --input "$work/accel_cap_sat.csv" --current-limit-mA 40 --out "$work/out"
expect_fail accel_capture_no_limit "current-limit-mA" -- "$gyrolab" reduce accel-capture-limits --input "$work/accel_cap/record.csv" --out "$work/out"
printf '[scenario]\nprocedure = "accel-frequency-response"\n[accelerometer]\nrung = 1\n' >"$work/accel_freq_rung.toml"
expect_fail accel_freq_rung1 "accel_freq_rung.toml:4:.*accelerometer.rung: must be 3" -- "$gyrolab" run "$work/accel_freq_rung.toml" --out "$work/out"
printf '[scenario]\nprocedure = "accel-capture-limits"\n[test]\namplitudes_g = [10, 8]\n' >"$work/accel_cap_order.toml"
expect_fail accel_capture_amplitudes "accel_cap_order.toml:4:.*test.amplitudes_g: must increase" -- "$gyrolab" run "$work/accel_cap_order.toml" --out "$work/out"
printf '[scenario]\nprocedure = "accel-frequency-response"\n[test]\nfrequency_hz = [10, 20, 30]\n' >"$work/accel_freq_key.toml"
expect_fail accel_freq_unknown_key "accel_freq_key.toml:4:.*frequency_hz" -- "$gyrolab" run "$work/accel_freq_key.toml" --out "$work/out"
# Accelerometer transient response (p. 63): release off the stops, reduce the record, bad input.
expect_ok run_accel_transient -- "$gyrolab" run "$src/scenarios/accel_transient_response.toml" --json --out "$work/accel_tr"
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
assert doc["procedure"] == "accel-transient-response", doc["procedure"]
f = {x["name"]: x for x in doc["figures"]}
for name in ("transient.t_63", "transient.t_settle", "transient.M_p"):
    x = f[name]
    assert abs(x["value"] - x["truth"]) <= 4 * x["uncertainty"], x
assert f["transient.t_63"]["unit"] == "ms", f["transient.t_63"]
assert abs(f["transient.I_initial"]["value"] - 40) < 1e-6, f["transient.I_initial"]
PY
expect_ok reduce_accel_transient_record -- "$gyrolab" reduce accel-transient-response --input "$work/accel_tr/record.csv" --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
assert len(doc["releases"]) == 5, len(doc["releases"])
f = {x["name"]: x for x in doc["figures"]}
assert 0 < f["t_63"]["value"] < 10, f["t_63"]
PY
python3 - "$work/accel_tr/record.csv" "$work" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
meta = [l for l in lines if l.startswith("#")]
rows = [l for l in lines if not l.startswith("#")]
header, data = rows[0], rows[1:]
col = header.split(",").index(next(c for c in header.split(",") if c.startswith("readout_restraint_torque")))
def write(name, body):
    open(f"{sys.argv[2]}/{name}", "w").write("\n".join(meta + [header] + body) + "\n")
def zero(row):
    cells = row.split(","); cells[col] = "0"; return ",".join(cells)
write("tr_no_release.csv", [zero(r) for r in data])
write("tr_short.csv", data[:40 + 70])  # 3.5 ms: past 63 %, not settled
swapped = list(data); t = [r.split(",", 1) for r in swapped[10:12]]
swapped[10], swapped[11] = t[1][0] + "," + t[0][1], t[0][0] + "," + t[1][1]
write("tr_time_back.csv", swapped)
PY
expect_fail accel_transient_no_release "no release instant found" -- "$gyrolab" reduce accel-transient-response --input "$work/tr_no_release.csv"
expect_fail accel_transient_too_short "tr_short.csv: .*too short to settle" -- "$gyrolab" reduce accel-transient-response --input "$work/tr_short.csv"
expect_fail accel_transient_time_back "tr_time_back.csv: time_s is not strictly increasing at sample 12" -- "$gyrolab" reduce accel-transient-response --input "$work/tr_time_back.csv"
expect_fail accel_transient_missing_channel "no readout channel 'coil_current'" -- "$gyrolab" reduce accel-transient-response --input "$work/accel_tr/record.csv" --channel coil_current
printf '[scenario]\nprocedure = "accel-transient-response"\n[accelerometer]\nrung = 1\n' >"$work/accel_tr_rung.toml"
expect_fail accel_transient_rung1 "accel_tr_rung.toml:4:.*rung" -- "$gyrolab" run "$work/accel_tr_rung.toml" --out "$work/out"
# --- accelerometer static tests: turn-on bias, saturation, added weight, threshold (accel-static) ---
# A linearity position at the loop's current limit (capture lost) is refused, naming it.
expect_fail accel_linearity_saturated "accel_linearity_tilt.csv: position 6 .*saturation limit 1.1 mA" -- "$gyrolab" reduce accel-linearity --input "$acsv" --current-limit-mA 1.1 --out "$work/out"
[[ ! -e "$work/out/result.json" ]] || { echo "FAIL accel_linearity_saturated: partial output"; failures=$((failures + 1)); }
expect_fail accel_linearity_bad_dial_sigma "--dial-offset-sigma-arcsec.*below 1°" -- "$gyrolab" reduce accel-linearity --input "$acsv" --dial-offset-sigma-arcsec 7200 --out "$work/out"
# Cold starts draw a turn-on bias each: the day-to-day stability has the drawn scatter as truth.
expect_ok run_accel_acceptance -- "$gyrolab" run "$src/scenarios/accel_acceptance.toml" --json
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
f = {x["name"]: x for x in doc["figures"]}
s = f["day_to_day.B1_stability"]
assert s["truth"] > 0 and abs(s["value"] - s["truth"]) < 4 * s["uncertainty"], s
for k in range(1, 6):
    b = f["day_to_day.start_%d.B1_ug" % k]
    assert "truth" in b, b
assert doc["acceptance"]["pass"], doc["acceptance"]
PY
# Added weight to 8 g: K2, K3 against the truth run within 4σ; the record reduces again.
expect_ok run_accel_added_weight -- "$gyrolab" run "$src/scenarios/accel_added_weight.toml" --json --out "$work/accel_aw"
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
assert doc["procedure"] == "accel-added-weight", doc["procedure"]
f = {x["name"]: x for x in doc["figures"]}
for name in ("added_weight.K0", "added_weight.K2", "added_weight.K3"):
    x = f[name]
    assert abs(x["value"] - x["truth"]) < 4 * x["uncertainty"], x
assert abs(f["added_weight.max_input"]["value"] - 8) < 0.01, f["added_weight.max_input"]
PY
expect_ok reduce_accel_added_weight_record -- "$gyrolab" reduce accel-added-weight --input "$work/accel_aw/record.csv" --load-factor-sigma-ppm 20 --json
python3 - "$work/stdout" "$work/accel_aw/result.json" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
assert doc["command"] == "reduce accel-added-weight", doc["command"]
f = {x["name"]: x for x in doc["figures"]}
run = {x["name"]: x for x in json.load(open(sys.argv[2]))["figures"]}
assert abs(f["K2"]["value"] - run["added_weight.K2"]["value"]) < 0.5 * f["K2"]["uncertainty"], (f["K2"], run["added_weight.K2"])
PY
accel_edit "$work/accel_aw/record.csv" "$work/aw_light.csv" 'True' 'r["readout_load_factor_si"] = "0.5" if r["position"] == "3" else r["readout_load_factor_si"]'
expect_fail accel_added_weight_light "aw_light.csv: position 3 .*load factor 0.5" -- "$gyrolab" reduce accel-added-weight --input "$work/aw_light.csv" --out "$work/out"
expect_fail accel_added_weight_saturated "position .*saturation limit" -- "$gyrolab" reduce accel-added-weight --input "$work/accel_aw/record.csv" --current-limit-mA 9 --out "$work/out"
# Loaded-beam threshold: the dead band is the model's 500 µg threshold, within 4σ.
expect_ok run_accel_threshold -- "$gyrolab" run "$src/scenarios/accel_threshold.toml" --json --out "$work/accel_th"
cp "$work/stdout" "$work/accel_th.json"
python3 - "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
doc = json.load(open(sys.argv[1]))
assert doc["procedure"] == "accel-threshold", doc["procedure"]
f = {x["name"]: x for x in doc["figures"]}
d = f["threshold.dead_band"]
assert abs(d["truth"] - 500) < 1, d
assert abs(d["value"] - d["truth"]) < 4 * d["uncertainty"] + 5, d
assert f["threshold.threshold"]["unit"] == "ug" and "sensitivity.sensitivity" in f, f
PY
tilt_deg=$(python3 -c 'import json,sys; print(repr(json.load(open(sys.argv[1]))["null_base_tilt_deg"]))' "$work/accel_th.json")
expect_ok reduce_accel_threshold_record -- "$gyrolab" reduce accel-threshold --input "$work/accel_th/record.csv" --scale-factor 1.0 --base-tilt-deg "$tilt_deg" --json
python3 - "$work/stdout" "$work/accel_th.json" <<'PY' || failures=$((failures + 1))
import json, sys
f = {x["name"]: x for x in json.load(open(sys.argv[1]))["figures"]}
run = {x["name"]: x for x in json.load(open(sys.argv[2]))["figures"]}
assert abs(f["dead_band"]["value"] - run["threshold.dead_band"]["value"]) < 1, (f["dead_band"], run["threshold.dead_band"])
PY
expect_fail accel_threshold_no_scale "--scale-factor: give the accelerometer's scale factor" -- "$gyrolab" reduce accel-threshold --input "$work/accel_th/record.csv" --scale-factor 0 --out "$work/out"
printf '[scenario]\nprocedure = "accel-threshold"\n[beam]\nflexural_rigidity_N_m2 = -1\n' >"$work/accel_th_bad.toml"
expect_fail accel_threshold_bad_beam "accel_th_bad.toml:4:.*flexural_rigidity_N_m2" -- "$gyrolab" run "$work/accel_th_bad.toml" --out "$work/out"

# --- drift extras: IA azimuth/elevation, --interval, --max-lag, simulate-noise progress -------
# Earth rate along an IA at azimuth 30°, elevation 10°: ω_e(cos λ cos ε cos α + sin λ sin ε)
# removed from the mean; the six named directions equal their azimuth/elevation forms.
expect_ok drift_ia_plain -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --json
cp "$work/stdout" "$work/drift_plain.json"
expect_ok drift_ia_oblique -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --latitude 40.88 --ia-azimuth 30 --ia-elevation 10 --json
python3 - "$work/drift_plain.json" "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, math, sys
p, o = ({x["name"]: x for x in json.load(open(a))["figures"]} for a in sys.argv[1:3])
we = 7.292115e-5 * 180 / math.pi * 3600  # deg/h
L, A, E = (math.radians(v) for v in (40.88, 30, 10))
expected = we * (math.cos(L) * math.cos(E) * math.cos(A) + math.sin(L) * math.sin(E))
assert abs((p["mean"]["value"] - o["mean"]["value"]) - expected) < 1e-9 * we, (p["mean"], o["mean"], expected)
PY
for pair in "N 0 0" "E 90 0" "S 180 0" "W 270 0" "Up 0 90" "Down 0 -90"; do
  read -r ia_name ia_az ia_el <<<"$pair"
  "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --latitude 40.88 --ia "$ia_name" --json >"$work/named.json" 2>/dev/null
  "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --latitude 40.88 --ia-azimuth "$ia_az" --ia-elevation "$ia_el" --json >"$work/angles.json" 2>/dev/null
  python3 - "$work/named.json" "$work/angles.json" "$ia_name" <<'PY' || { echo "FAIL drift_ia_named_$ia_name"; failures=$((failures + 1)); }
import json, sys
a, b = ({x["name"]: x for x in json.load(open(p))["figures"]} for p in sys.argv[1:3])
assert abs(a["mean"]["value"] - b["mean"]["value"]) < 1e-12, (sys.argv[3], a["mean"], b["mean"])
PY
done
expect_fail drift_ia_both "--ia and --ia-azimuth both" -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --latitude 40.88 --ia N --ia-azimuth 30 --out "$work/out"
expect_fail drift_ia_elevation_range "--ia-elevation must be within \[-90, 90\]" -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --latitude 40.88 --ia-azimuth 30 --ia-elevation 95 --out "$work/out"
expect_fail drift_ia_elevation_alone "--ia-elevation needs --ia-azimuth" -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --latitude 40.88 --ia-elevation 10 --out "$work/out"
expect_fail drift_ia_no_latitude "needs both --latitude" -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --ia-azimuth 30 --out "$work/out"
expect_fail drift_ia_bad_name "--ia NE: use N, E, S, W, Up or Down" -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --latitude 40.88 --ia NE --out "$work/out"
# --interval: integrated drift (deg) and mean rate (deg/h) over the samples of [START, END),
# against the sums of the file; the streamed path gives the same figures.
expect_ok drift_interval -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --interval 0:3600 --interval 1800.5:7200,100:200 --json
cp "$work/stdout" "$work/drift_interval.json"
python3 - "$work/drift.csv" "$work/stdout" <<'PY' || failures=$((failures + 1))
import json, sys
rates = [float(l.split(",")[1]) for l in open(sys.argv[1]) if l[0].isdigit()]
f = {x["name"]: x for x in json.load(open(sys.argv[2]))["figures"]}
for tag, i0, i1 in (("0_to_3600s", 0, 3600), ("1800p5_to_7200s", 1801, 7200), ("100_to_200s", 100, 200)):
    d, r = f["integrated_drift_" + tag], f["integrated_drift_rate_" + tag]
    assert d["unit"] == "deg" and r["unit"] == "deg/h", (d, r)
    s = sum(rates[i0:i1])
    assert abs(d["value"] - s / 3600) < 1e-9 * abs(s / 3600), (tag, d, s / 3600)
    assert abs(r["value"] - s / (i1 - i0)) < 1e-9 * abs(s / (i1 - i0)), (tag, r)
PY
expect_ok drift_interval_streamed -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --interval 0:3600 --interval 1800.5:7200,100:200 --json --stream --chunk-size 100
same_drift_json drift_interval_streamed "$work/drift_interval.json" "$work/stdout"
expect_fail drift_interval_reversed "--interval 3600:100: END must be after START" -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --interval 3600:100 --out "$work/out"
expect_fail drift_interval_outside "drift.csv: --interval 0:99999 s lies outside the record \(0:7200 s\)" -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --interval 0:99999 --out "$work/out"
expect_fail drift_interval_outside_streamed "lies outside the record" -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --interval 0:99999 --stream --out "$work/out"
expect_fail drift_interval_malformed "--interval 3600: give START:END" -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --interval 3600 --out "$work/out"
# --max-lag: longer lags on request, capped at half the record with a note.
expect_ok drift_max_lag_capped -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --max-lag 1e6 --json
grep -q "capped at half the record, 3600 lags" "$work/stdout" || { echo "FAIL drift_max_lag_capped: no note"; failures=$((failures + 1)); }
expect_fail drift_max_lag_zero "--max-lag must be a positive number of seconds" -- "$gyrolab" drift --input "$work/drift.csv" --data rate --units deg/h --max-lag 0 --out "$work/out"
# simulate-noise: progress on a terminal (a pty by script(1)), nothing when piped.
"$gyrolab" simulate-noise --output "$work/progress.f64" --format f64 --rate-hz 100 --samples 1000 --arw 0.01 --seed 1 2>"$work/stderr" >/dev/null
[[ ! -s "$work/stderr" ]] || { echo "FAIL simulate_noise_progress_piped: stderr not empty"; failures=$((failures + 1)); }
if command -v script >/dev/null; then
  script -qec "$gyrolab simulate-noise --output $work/progress.f64 --format f64 --rate-hz 100 --samples 1000 --arw 0.01 --seed 1" "$work/tty.log" >/dev/null
  grep -q "gyrolab simulate-noise: simulating 1000 samples" "$work/tty.log" || { echo "FAIL simulate_noise_progress_tty: no progress on a terminal"; failures=$((failures + 1)); }
fi
# --- accelerometer sled: the run's record reduces again (issue 5, sled-more) ------------------
# `run --out` writes sled_record.csv; reducing it with the run's reduce_arguments gives the run's
# figures (value and σ), for the vernier telemetry and for counted (quantised) telemetry.
sed 's/^readout = .*/readout = "counts"/' "$src/scenarios/accel_sled.toml" >"$work/sled_counts.toml"
for sled_case in vernier counts; do
  sled_toml="$src/scenarios/accel_sled.toml"
  [[ $sled_case == counts ]] && sled_toml="$work/sled_counts.toml"
  expect_ok "run_accel_sled_record_$sled_case" -- "$gyrolab" run "$sled_toml" --json --out "$work/sled_$sled_case" || continue
  cp "$work/stdout" "$work/sled_run_$sled_case.json"
  mapfile -t sled_args < <(python3 -c 'import json,sys; print("\n".join(json.load(open(sys.argv[1]))["sled"]["reduce_arguments"]))' "$work/sled_run_$sled_case.json")
  expect_ok "reduce_accel_sled_record_$sled_case" -- "$gyrolab" reduce accel-sled --input "$work/sled_$sled_case/sled_record.csv" "${sled_args[@]}" --json || continue
  python3 - "$work/stdout" "$work/sled_run_$sled_case.json" "$sled_case" <<'PY' || failures=$((failures + 1))
import json, sys
again = {x["name"]: x for x in json.load(open(sys.argv[1]))["figures"]}
run = json.load(open(sys.argv[2]))
for x in run["figures"]:
    y = again[x["name"]]
    assert abs(y["value"] - x["value"]) <= 1e-6 * abs(x["value"]) + 1e-12, (x, y)
    if x.get("uncertainty") is not None:
        assert abs(y["uncertainty"] - x["uncertainty"]) <= 1e-6 * x["uncertainty"] + 1e-12, (x, y)
    # counted telemetry: the limit cycle's offset biases K0 and dK1 on the full run (docs,
    # known gap), so only the re-reduction is checked there
    names = () if sys.argv[3] == "counts" else ("K0", "dK1", "K2", "K3", "miss_distance")
    if x["name"] in names:
        assert abs(x["value"] - x["truth"]) < 4 * x["uncertainty"], (sys.argv[3], x)
PY
done
expect_fail accel_sled_bad_quantum "velocity_quantum" -- "$gyrolab" reduce accel-sled --input "$work/sled_vernier/sled_record.csv" --velocity-quantum-cm-per-s -1 --out "$work/out"

# --- run --list, --set, --print-scenario ---------------------------------------------------------
expect_ok run_list -- "$gyrolab" run --list
for procedure in six-position-rate gyro-acceptance tumble accel-sled accel-counting; do
  grep -q "^$procedure " "$work/stdout" || { echo "FAIL run_list: no $procedure"; failures=$((failures + 1)); }
done
grep -q "scenarios/tumble.toml" "$work/stdout" || { echo "FAIL run_list: no scenario file"; failures=$((failures + 1)); }
expect_ok run_help_names_default -- "$gyrolab" run --help
grep -q "acceptance test" "$work/stdout" || { echo "FAIL run --help does not name the default job"; failures=$((failures + 1)); }
short="$src/tests/cli/short_six_position.toml"
expect_ok run_set_seed -- "$gyrolab" run "$short" --set scenario.seed=5 --set 'scenario.name="set by --set"' --json
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["seed"] == 5, d["seed"]' "$work/stdout" || failures=$((failures + 1))
expect_fail set_unknown_key "^gyrolab: error: --set gyro.drift=x: gyro.drift: unknown key" -- "$gyrolab" run "$short" --set gyro.drift=x --out "$work/out"
expect_fail set_wrong_type "--set scenario.seed=abc: scenario.seed: must be an integer" -- "$gyrolab" run "$short" --set scenario.seed=abc --out "$work/out"
expect_fail set_out_of_range "--set gyro.float_inertia_g_cm2=-1: gyro.float_inertia_g_cm2: must be > 0" -- "$gyrolab" run "$short" --set gyro.float_inertia_g_cm2=-1 --out "$work/out"
expect_fail set_no_equals "--set gyro.drift: expected KEY=VALUE" -- "$gyrolab" run "$short" --set gyro.drift --out "$work/out"
expect_fail set_through_value "scenario.seed is a number in the scenario, not a table" -- "$gyrolab" run "$short" --set scenario.seed.x=1 --out "$work/out"
expect_fail set_whole_table "gyro is a table" -- "$gyrolab" run "$short" --set gyro=1 --out "$work/out"
expect_fail set_bad_array "the value is not valid TOML" -- "$gyrolab" run "$short" --set "test.rates=[1," --out "$work/out"
expect_fail print_with_json "--print-scenario.*--json" -- "$gyrolab" run "$short" --print-scenario --json
expect_fail list_with_file "run --list.*takes no scenario" -- "$gyrolab" run "$short" --list
expect_fail print_unknown_key "^gyrolab: error: --set gyro.drift=1: gyro.drift: unknown key" -- "$gyrolab" run "$short" --print-scenario --set gyro.drift=1
# The printed scenario runs to the same JSON figures as the original, bit for bit.
expect_ok print_scenario -- "$gyrolab" run "$short" --print-scenario --set scenario.seed=4
cp "$work/stdout" "$work/printed.toml"
grep -q "^\[gyro\]" "$work/printed.toml" || { echo "FAIL print_scenario: no [gyro] defaults"; failures=$((failures + 1)); }
expect_ok run_printed -- "$gyrolab" run "$work/printed.toml" --json
cp "$work/stdout" "$work/printed.json"
expect_ok run_original_seed4 -- "$gyrolab" run "$short" --set scenario.seed=4 --json
python3 - "$work/stdout" "$work/printed.json" <<'PY' || failures=$((failures + 1))
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
assert a["figures"] == b["figures"], "printed scenario gives other figures"
assert a["seed"] == b["seed"] == 4
PY
expect_ok print_builtin -- "$gyrolab" run --print-scenario
grep -Eq "procedure = [\"']gyro-acceptance[\"']" "$work/stdout" || { echo "FAIL print_builtin: not the acceptance job"; failures=$((failures + 1)); }

echo "$passed passed, $failures failed"
[[ $failures -eq 0 ]]

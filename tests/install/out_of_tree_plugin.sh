#!/usr/bin/env bash
# Adding a closure as a user would: install bedload under a prefix, scaffold a
# drag closure with tools/new_plugin, build and test it out of tree against the
# install, then run the settling-sphere workflow with it through the installed
# program. The settling velocity must equal Newton's closed form
# v = sqrt(4/3 (rho_p/rho_f - 1) g d / C_D) to 1e-9.
# Usage: out_of_tree_plugin.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
source_dir=$1 build_dir=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
"$source_dir/tools/new_plugin" drag_closure drag_newton --dir "$work/drag_newton"
cmake -S "$work/drag_newton" -B "$work/drag_newton/build" -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/drag_newton/build" -j 2 > "$work/build.log"
ctest --test-dir "$work/drag_newton/build" --output-on-failure
sed -e 's/plugins: \[drag_dallavalle, drag_stokes, stage_settling_sphere\]/plugins: [drag_newton, stage_settling_sphere]/' \
    -e 's/type: dallavalle_richardson_zaki/type: drag_newton/' \
    -e 's/params: {a: 0.4, b: 24.4, hindrance_exponent: 3.1}/params: {drag_coefficient: 0.44}/' \
    "$source_dir/workflows/settling_sphere.yaml" > "$work/newton.yaml"
grep -q "type: drag_newton" "$work/newton.yaml"
BEDLOAD_PLUGIN_PATH="$work/drag_newton/build" "$work/prefix/bin/bedload" run "$work/newton.yaml" --out "$work/run" \
  --set end_time=1.0
/usr/bin/python3 - "$work/run/summary.json" <<'PY'
import json, math, sys
summary = json.load(open(sys.argv[1]))
expected = math.sqrt(4.0 / 3.0 * 1.5 * 9.81 * 3e-3 / 0.44)
measured = summary["settling_velocity"]
ok = abs(measured - expected) <= 1e-9 * expected
print(f"out-of-tree drag_newton: settling velocity {measured:.9g} m/s, closed form {expected:.9g} m/s")
print(f"out of tree plugin: {int(ok)} passed, {int(not ok)} failed")
sys.exit(0 if ok else 1)
PY

# A contact law the same way: a frictionless Hooke spring in the binary collision,
# elastic (restitution 1) with the contact time pi sqrt(m_eff / k_n) to 1e-3.
"$source_dir/tools/new_plugin" contact_law contact_hooke --dir "$work/contact_hooke"
cmake -S "$work/contact_hooke" -B "$work/contact_hooke/build" -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure_hooke.log"
cmake --build "$work/contact_hooke/build" -j 2 > "$work/build_hooke.log"
ctest --test-dir "$work/contact_hooke/build" --output-on-failure
/usr/bin/python3 - "$source_dir/workflows/binary_collision.yaml" "$work/hooke.yaml" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
text = text.replace("plugins: [contact_spring_dashpot,", "plugins: [contact_hooke,")
text = re.sub(r"  contacts:\n(    .*\n)+", "  contacts: {kind: contact_law, type: contact_hooke, params: {normal_stiffness: 2.0e4}}\n", text, count=1)
open(sys.argv[2], "w").write(text)
PY
BEDLOAD_PLUGIN_PATH="$work/contact_hooke/build" "$work/prefix/bin/bedload" run "$work/hooke.yaml" --out "$work/run_hooke"
/usr/bin/python3 - "$work/run_hooke/summary.json" <<'PY'
import json, math, sys
summary = json.load(open(sys.argv[1]))
mass = 2500.0 * math.pi * 3e-3**3 / 6.0
expected = math.pi * math.sqrt(0.5 * mass / 2.0e4)
ok = abs(summary["measured_restitution"] - 1.0) < 1e-3 and abs(summary["contact_duration"] - expected) < 1e-3 * expected
print(f"out-of-tree contact_hooke: restitution {summary['measured_restitution']:.6f}, "
      f"duration {summary['contact_duration']:.6g} s, closed form {expected:.6g} s")
print(f"out of tree contact law: {int(ok)} passed, {int(not ok)} failed")
sys.exit(0 if ok else 1)
PY

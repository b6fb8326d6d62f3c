#!/usr/bin/env bash
# Installs the build tree to a temporary prefix, builds plugins/example_controller against the
# installed SDK only (no source tree on the include path), and runs a scene that loads it.
set -euo pipefail
build="$1"; src="$2"; testplugins="$3"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
test -f "$tmp/prefix/lib/cmake/Stuntman/StuntmanConfig.cmake"
test -f "$tmp/prefix/include/stuntman/plugin.hpp"
cp -r "$src/plugins/example_controller" "$tmp/example"
cmake -S "$tmp/example" -B "$tmp/example-build" -G Ninja -DCMAKE_PREFIX_PATH="$tmp/prefix" >/dev/null
cmake --build "$tmp/example-build" >/dev/null
test -f "$tmp/example-build/libexample_pose_hold.so"

# A mass held at 1 m by the example's PD servo against gravity; without it, it would fall 4.9 m in 1 s.
cat > "$tmp/scene.yaml" <<'YAML'
world: {timestep: 0.001, control_step: 0.01, duration: 1}
systems: [{name: m, type: point_mass, mass: 1, height: 1}]
simulators: [{name: sim, type: point_mass_rk4, systems: [m]}]
actuators: [{name: hold, type: example_pose_hold, systems: [m], kp: 2000, kd: 60}]
timeline: [{at: 0.5, do: "stiffen 4000"}]
YAML
out="$(STUNTMAN_PLUGIN_PATH="$tmp/example-build:$testplugins" "$tmp/prefix/bin/stuntman" run "$tmp/scene.yaml" --final-state)"
echo "$out"
echo "$out" | grep -q "stiffen 4000"
# Static sag of the PD hold is m g / kp = 9.81/4000 = 2.5 mm: q must be within 1 cm of 1 m.
q="$(echo "$out" | sed -n 's/^state m q = \[\([-0-9.e+]*\).*/\1/p')"
awk -v q="$q" 'BEGIN { exit !(q > 0.99 && q < 1.0) }'
echo "out-of-tree plugin: ok (q = $q)"

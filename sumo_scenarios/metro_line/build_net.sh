#!/usr/bin/env bash
# Regenerate metro.net.xml from the plain-XML sources with the netconvert of the eclipse-sumo
# pip wheel (no system SUMO / SUMO_HOME needed). The connections file keeps only the moves a
# train makes, and the pockets' turn-arounds (the reversal) need --no-turnarounds false.
# The sources are written by `python tools/make_two_way.py sumo_scenarios/metro_line
# --metro-line` (from the project root); this script rebuilds only the net.
# Usage: ./build_net.sh [python]   (default: $PYTHON, else python3; it needs sumolib and eclipse-sumo)
set -euo pipefail
cd "$(dirname "$0")"
PY="${1:-${PYTHON:-python3}}"
[[ "$PY" == */* && "$PY" != /* ]] && PY="$OLDPWD/$PY"  # a relative interpreter path, from where it was called
NETCONVERT="$("$PY" -c "import sumolib; print(sumolib.checkBinary('netconvert'))")"
export SUMO_HOME="${SUMO_HOME:-$("$PY" -c "import sumo; print(sumo.SUMO_HOME)")}"
"$NETCONVERT" --node-files metro.nod.xml --edge-files metro.edg.xml --connection-files metro.con.xml \
    --output-file metro.net.xml --no-turnarounds false --offset.disable-normalization true \
    --output.street-names false --no-internal-links false

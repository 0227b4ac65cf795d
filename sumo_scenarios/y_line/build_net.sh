#!/usr/bin/env bash
# Regenerate y.net.xml from the plain-XML sources with the netconvert binary of the
# eclipse-sumo pip wheel (no system SUMO / SUMO_HOME needed).
# Usage: ./build_net.sh [python]   (default: $PYTHON, else python3; it needs sumolib and eclipse-sumo)
set -euo pipefail
cd "$(dirname "$0")"
PY="${1:-${PYTHON:-python3}}"
NETCONVERT="$("$PY" -c "import sumolib; print(sumolib.checkBinary('netconvert'))")"
export SUMO_HOME="${SUMO_HOME:-$("$PY" -c "import sumo; print(sumo.SUMO_HOME)")}"
"$NETCONVERT" --node-files y.nod.xml --edge-files y.edg.xml \
    --output-file y.net.xml --no-turnarounds true --offset.disable-normalization true \
    --output.street-names false --no-internal-links false

#!/usr/bin/env bash
# Regenerate metro.net.xml from the plain-XML sources with the netconvert binary of the
# eclipse-sumo pip wheel (no system SUMO / SUMO_HOME needed).
# Usage: ./build_net.sh [python]   (default: $PYTHON, else python3; it needs sumolib and eclipse-sumo)
set -euo pipefail
cd "$(dirname "$0")"
PY="${1:-${PYTHON:-python3}}"
NETCONVERT="$("$PY" -c "import sumolib; print(sumolib.checkBinary('netconvert'))")"
export SUMO_HOME="${SUMO_HOME:-$("$PY" -c "import sumo; print(sumo.SUMO_HOME)")}"
"$NETCONVERT" --node-files metro.nod.xml --edge-files metro.edg.xml \
    --output-file metro.net.xml --no-turnarounds true --offset.disable-normalization true \
    --output.street-names false --no-internal-links false

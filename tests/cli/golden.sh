#!/bin/bash
# Golden outputs (tests/golden/): the hashes of a fixed set of runs and a whole sweep store.
# $1 = swarmforage binary, $2 = repository root.
exec bash "$2/tests/golden/golden.sh" check "$1"

#!/usr/bin/env bash
# Leak check of the FMU library: runs the abuse test's instantiate/free cycles (FMI 2 CS and
# ME, FMI 3 CS; an FMU state saved, serialized, deserialized and freed in each; every fifth
# instance set up, entered into initialization and refused a step) under
#   valgrind --leak-check=full
# and prints valgrind's leak summary. Exit status 3 if any block is definitely or indirectly
# lost. Usage: scripts/leak_check.sh [CYCLES]   (default 1000)
# The test binary is $FLEXROTOR_ABUSE_TEST if set (the test suite passes its own), else it is
# built (release, into $CARGO_TARGET_DIR or ./target).
set -euo pipefail
cd "$(dirname "$0")/.."
cycles=${1:-1000}
if ! command -v valgrind >/dev/null; then
    echo "leak_check.sh: valgrind is not installed (scripts/setup_test_env.sh installs it)" >&2
    exit 2
fi
bin=${FLEXROTOR_ABUSE_TEST:-}
if [ -z "$bin" ]; then
    bin=$(cargo test --release -p flexrotor-fmu --test abuse --no-run --message-format=json 2>/dev/null |
        python3 -c 'import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m["target"]["name"] == "abuse" and m.get("executable"):
        print(m["executable"])')
fi
echo "leak check: $cycles cycles of $bin"
FLEXROTOR_LEAK_CYCLES=$cycles valgrind --leak-check=full --errors-for-leak-kinds=definite,indirect --error-exitcode=3 \
    "$bin" --exact instantiate_free_cycles_for_the_leak_check --ignored --test-threads=1 2>&1 |
    grep -E "^==[0-9]+== +(HEAP SUMMARY|in use at exit|total heap usage|LEAK SUMMARY|definitely lost|indirectly lost|possibly lost|still reachable|suppressed|ERROR SUMMARY|All heap blocks)|test result" 
exit "${PIPESTATUS[0]}"

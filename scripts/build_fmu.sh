#!/usr/bin/env bash
# Builds the flexrotor FMUs (release) into <target>/fmu/, where <target> is $CARGO_TARGET_DIR
# or ./target:
#   FlexRotor.fmu       FMI 2.0 Co-Simulation + Model Exchange, binaries/linux64/
#   FlexRotor-fmi3.fmu  FMI 3.0 Co-Simulation, binaries/x86_64-linux/
# Both hold the same shared library (fmu/ crate), the modelDescription.xml generated from the
# variable table (fmu/src/variables.rs) and the rotor case files in resources/.
# Packs with Python's zipfile (no zip tool needed). Prints the two FMU paths.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
target=${CARGO_TARGET_DIR:-$root/target}

cargo build --release --quiet -p flexrotor-fmu --lib --bin model-description
library=$target/release/libflexrotor_fmu.so
out=$target/fmu
mkdir -p "$out"
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
"$target/release/model-description" "$stage/xml" 2>/dev/null

package() { # package <fmu name> <model description file> <platform folder>
    local dir=$stage/$1
    mkdir -p "$dir/binaries/$3" "$dir/resources" "$dir/documentation"
    cp "$stage/xml/$2" "$dir/modelDescription.xml"
    cp "$library" "$dir/binaries/$3/FlexRotor.so"
    # The release profile keeps line tables for backtraces; the FMU ships without them.
    if command -v strip >/dev/null; then strip --strip-debug "$dir/binaries/$3/FlexRotor.so"; fi
    for case in "$root"/cases/*.toml; do
        grep -q '^\[rotor\]' "$case" && cp "$case" "$dir/resources/"
    done
    cp "$root/docs/fmu.md" "$dir/documentation/"
    rm -f "$out/$1"
    (cd "$dir" && python3 -m zipfile -c "$out/$1" modelDescription.xml binaries resources documentation)
    echo "$out/$1"
}
package FlexRotor.fmu FlexRotor-fmi2.xml linux64
package FlexRotor-fmi3.fmu FlexRotor-fmi3.xml x86_64-linux

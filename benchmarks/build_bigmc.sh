#!/usr/bin/env bash
# Build BigMC (github.com/bigmc/bigmc, the C++ checker of BigMC's models) as the
# benchmark peer of bench_explore.py.  Give it a checkout of BigMC's source (measured
# at commit 930e2b5, "BigMC version 20120807"); it builds with -O2, as a release would,
# and prints the binary's path, for BIGMC=… python benchmarks/bench_explore.py dining.
#
#   benchmarks/build_bigmc.sh /path/to/bigmc-checkout
#
# Needs: sudo apt-get install -y build-essential autoconf automake libtool bison flex pkg-config libreadline-dev
# (configure finds no pthread support there: the build checks with one thread, as ours does by default.)
set -euo pipefail
src=${1:?usage: $0 BIGMC_SOURCE_DIR}
cd "$src"
./autogen.sh >/dev/null
./configure CXXFLAGS='-O2' CFLAGS='-O2' >/dev/null
make -j"$(nproc)" -C src >/dev/null  # (the manual needs makeinfo: only the checker is built)
echo "$(pwd)/src/bigmc"

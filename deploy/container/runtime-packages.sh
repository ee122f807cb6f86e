#!/bin/sh
# Prints the Debian packages that hold the shared libraries the given binaries load, one per
# line: what the runtime image installs, derived from the binaries instead of kept by hand.
set -eu
for bin in "$@"; do
  ldd "$bin" | awk '/=> \// {print $3}'
done | sort -u | while read -r lib; do
  dpkg -S "$lib" 2>/dev/null || dpkg -S "$(realpath "$lib")"
done | cut -d: -f1 | sort -u

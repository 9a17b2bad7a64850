#!/usr/bin/env bash
# Compiles vkmorph from nothing into DIR with ccache off and prints each object's compile CPU time (user + system
# seconds), the slowest first, then the total. Arguments after DIR go to cmake, e.g.
#
#   tools/reports/compile-times.sh /tmp/ct -DVKMORPH_BUILD_TESTS=OFF -DCMAKE_BUILD_TYPE=Release \
#       "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" [-DVKMORPH_UNITY_BUILD=OFF]
#
# TARGET (default: all) names the target to build. CPU time, unlike wall time, barely moves on a busy machine.
set -euo pipefail
[ -x /usr/bin/time ] || { echo "compile-times.sh: needs /usr/bin/time (Debian package time)" >&2; exit 2; }
[ $# -ge 1 ] || { echo "usage: compile-times.sh DIR [cmake arguments...]" >&2; exit 2; }
root=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(realpath -m "$1")
shift
rm -rf "$dir"
mkdir -p "$dir"
log="$dir/compile-times.log"
launcher="$dir/time-compile.sh"
cat > "$launcher" <<LAUNCH
#!/usr/bin/env bash
out=; prev=
for a in "\$@"; do [ "\$prev" = -o ] && out=\$a; prev=\$a; done
exec /usr/bin/time -f "%U %S \$out" -a -o "$log" "\$@"
LAUNCH
chmod +x "$launcher"
cmake -S "$root" -B "$dir" -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" "$@" >/dev/null
cmake --build "$dir" -j "$(nproc)" --target "${TARGET:-all}" >/dev/null
awk '{ printf "%7.2f  %s\n", $1 + $2, $3 }' "$log" | sort -rn
awk '{ total += $1 + $2 } END { printf "%7.2f  total, %d objects\n", total, NR }' "$log"

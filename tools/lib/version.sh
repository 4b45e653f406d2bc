# Sourced by the shell tools: divepilot_version_line NAME prints the line every binary's and
# Python tool's --version prints (cmake/WriteVersion.cmake, tools/lib/divepilot_tools/version.py):
# "NAME X.Y.Z (git <describe>)", the project VERSION of the top CMakeLists.txt and git describe.
divepilot_version_line() {
  local root v d
  root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
  v="$(sed -n 's/^project(divepilot VERSION \([0-9][0-9.]*\).*/\1/p' "$root/CMakeLists.txt")"
  d="$(git -C "$root" describe --always --dirty --tags 2>/dev/null)" || d=""
  echo "$1 ${v:-unknown} (git ${d:-unknown})"
}

#!/usr/bin/env bash
# Install the Debian 12 packages wearplace needs.
#
#   scripts/install-deps.sh          build and run: compiler, CMake and the libraries (Open MPI too)
#   scripts/install-deps.sh --test   the above plus test oracles and tools (KDL, MuJoCo,
#                                    GoogleTest, Google Benchmark, Chromium, Selenium, and
#                                    clang with libFuzzer for tests/fuzz, PyYAML)
#
# Idempotent: when every package is present it prints nothing and changes nothing.
# Needs root (or sudo) only when something is missing.
set -euo pipefail

profile=run
for arg in "$@"; do
  case "$arg" in
    --test) profile=test ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "install-deps.sh: unknown option '$arg' (use --test or nothing)" >&2; exit 2 ;;
  esac
done

run_pkgs=(
  build-essential cmake pkg-config ccache git
  libeigen3-dev libsimbody-dev liburdfdom-dev libconsole-bridge-dev libtinyxml-dev
  libassimp-dev libembree-dev libfcl-dev libosmesa6-dev libpng-dev
  libyaml-cpp-dev nlohmann-json3-dev libkainjow-mustache-dev libcli11-dev
  libfmt-dev libspdlog-dev libtbb-dev libnlopt-dev
  libocct-data-exchange-dev libocct-ocaf-dev libocct-visualization-dev
  openmpi-bin libopenmpi-dev
)
test_pkgs=(
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  liborocos-kdl-dev libmujoco-dev
  chromium chromium-driver python3-selenium python3-yaml
  clang libclang-rt-14-dev
)
pkgs=("${run_pkgs[@]}")
[ "$profile" = test ] && pkgs+=("${test_pkgs[@]}")

# which packages are not installed yet
missing=()
for p in "${pkgs[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps.sh: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi

echo "install-deps.sh: installing ${#missing[@]} package(s): ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps.sh: done"

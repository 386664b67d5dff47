#!/usr/bin/env bash
# One-step set-up for a fresh Debian 12 machine: installs the dependencies with apt,
# configures and builds hdisim in ./build, then either runs the main job (`run`) or
# the whole test suite (`test`): in the Release build, then again in a sanitizer
# build (./build-sanitize, ASan + UBSan, no benchmarks) so that a memory error or
# undefined behaviour fails the suite. The README's two commands call this script;
# CI (.ci/run) runs `test`.
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-run}
case "$mode" in run|test|build) ;; *) echo "usage: $0 [run|test|build]" >&2; exit 2 ;; esac

packages=(g++ cmake make pkg-config
          libeigen3-dev libsuitesparse-dev libboost-dev libboost-filesystem-dev libtomlplusplus-dev
          libgtest-dev libbenchmark-dev libfftw3-dev libhdf5-dev nlohmann-json3-dev libnlopt-dev
          python3-matplotlib python3-numpy python3-h5py
          pybind11-dev python3-dev python3-pytest python3-meshio
          snakemake slurm-wlm munge)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "== installing: ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc)
echo "== configuring and building (build/, $jobs jobs)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"

case "$mode" in
  run)
    echo "== main job: the seed's initial-excitation run (Fig. 3) of the femto micro-trailing-pad slider"
    echo "   in partial contact, on the 129 x 129 grid (within 4 % of 257 x 257 at steady state): first its"
    echo "   modes about the steady state (seconds), then 0.4 ms of flight in 25 ns steps refined around the"
    echo "   pad's impacts (about 23,000 sub-steps, about 3 minutes on an idle 2-core machine; Ctrl-C stops it"
    echo "   with a checkpoint and prints the command that continues it)"
    build/bin/hdisim modes configs/femto_mtp.toml --set grid.nx=129 --set grid.ny=129   # into out/femto_mtp/modes
    build/bin/hdisim run configs/femto_mtp.toml --set grid.nx=129 --set grid.ny=129     # into out/femto_mtp/run
    ;;
  test)
    echo "== test suite (Release, build/)"
    ctest --test-dir build --output-on-failure -j"$jobs"
    echo "== configuring and building the sanitizer build (build-sanitize/: ASan + UBSan, no benchmarks)"
    cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Sanitize -DHDISIM_BUILD_BENCH=OFF >/dev/null
    cmake --build build-sanitize -j"$jobs"
    echo "== test suite (Sanitize, build-sanitize/)"
    ctest --test-dir build-sanitize --output-on-failure -j"$jobs"
    ;;
esac

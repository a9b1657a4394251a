#!/usr/bin/env bash
# Builds the Debian packages into dist/ (doc/packaging.md): a Release build of its own in
# build-package with the prefix /usr, without tests, benchmarks and examples, through ccache when
# it is installed; cpack's DEB generator; then lintian on every package, fatal on an error.
# Idempotent. Install the result with `apt install ./dist/*.deb` (as root).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
source scripts/compiler_cache.sh
cmake -S . -B build-package -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr \
  -DPCL_FRONTIER_BUILD_TESTS=OFF -DPCL_FRONTIER_BUILD_BENCHMARKS=OFF \
  -DPCL_FRONTIER_BUILD_EXAMPLES=OFF "${cache_flags[@]}"
cmake --build build-package -j"$(nproc)"
rm -rf build-package/dist dist
(cd build-package && cpack -G DEB)
mkdir -p dist
mv build-package/dist/*.deb dist/
# lintian exits non-zero on an error; its warnings are listed and justified in doc/packaging.md.
lintian --tag-display-limit 0 --fail-on error dist/*.deb
ls -1 dist/

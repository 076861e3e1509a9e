#!/usr/bin/env bash
# Fresh Debian 12 machine -> dependencies installed, package built, whole test
# suite run (Release), then the sanitizer subset (AddressSanitizer + UBSan).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh
scripts/build.sh Release
(cd build/release && ctest --output-on-failure --no-tests=error -j "$(nproc)" --timeout 900)
scripts/build.sh Sanitize
(cd build/sanitize && ctest --output-on-failure --no-tests=error -j "$(nproc)" --timeout 900)

#!/usr/bin/env bash
# Copies every scene under scenes/ (and the bad inputs under tests/bad-input/) into
# the corpus folders of both fuzz targets.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
for target in parse render; do
    mkdir -p "fuzz/corpus/$target"
    find scenes tests/bad-input -name '*.pov' 2>/dev/null | while read -r f; do
        # The two bunnies are large: the render target gets only the small scenes.
        if [[ $target == render && $(stat -c %s "$f") -gt 100000 ]]; then continue; fi
        cp "$f" "fuzz/corpus/$target/$(echo "$f" | tr / _)"
    done
done

#!/usr/bin/env bash
# Rewrites the table in docs/scenario-schema.md from `tethersim schema`.
set -euo pipefail
cd "$(dirname "$0")/.."
doc=docs/scenario-schema.md
head=$(sed '/^| key | type |/,$d' "$doc")
{ printf '%s\n' "$head"; ./build/tethersim schema; } > "$doc.tmp"
mv "$doc.tmp" "$doc"

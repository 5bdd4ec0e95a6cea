#!/usr/bin/env bash
# Regenerates the README's scene reference from the schema (plugin/src/scene/scene_keys.hpp):
# the text between <!-- scene-reference:begin --> and <!-- scene-reference:end -->.
# Usage: tools/update_reference.sh [path/to/flock2]   (default build/tools/flock2)
set -euo pipefail
cd "$(dirname "$0")/.."
flock2=${1:-build/tools/flock2}
ref=$(mktemp)
"$flock2" reference > "$ref"
awk -v ref="$ref" '
  /^<!-- scene-reference:end -->/ { skip = 0 }
  !skip { print }
  /^<!-- scene-reference:begin -->/ { while ((getline line < ref) > 0) print line; skip = 1 }
' README.md > README.md.new
mv README.md.new README.md
rm -f "$ref"
echo "README.md: scene reference updated"

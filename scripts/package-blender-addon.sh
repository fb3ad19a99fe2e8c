#!/usr/bin/env bash
# Packages the Blender add-on (blender/wisp_import) as a zip that Blender's
# Preferences > Add-ons > Install... takes: build/wisp_import.zip, or the
# path given as the first argument.
set -euo pipefail
cd "$(dirname "$0")/.."
zip="${1:-build/wisp_import.zip}"
case $zip in /*) ;; *) zip="$PWD/$zip" ;; esac
mkdir -p "$(dirname "$zip")"
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
# Only the add-on's sources: no __pycache__ from a run in the tree.
mkdir "$stage/wisp_import"
cp blender/wisp_import/*.py "$stage/wisp_import/"
rm -f "$zip"
(cd "$stage" && cmake -E tar cf "$zip" --format=zip wisp_import)
echo "wisp: Blender add-on in $zip (Blender: Edit > Preferences > Add-ons > Install...)" >&2

#!/usr/bin/env bash
# Rebuilds crates/cli/studio/web/vendor/three.module.js, the one three.js file the studio
# page embeds: three and its GLTFLoader from the npm registry, bundled into one ES module by
# esbuild. The result is committed, so `cargo build` never needs npm or a network; run this
# only to move to another three.js release (change THREE_VERSION) and commit the new file.
set -euo pipefail
cd "$(dirname "$0")/.."
THREE_VERSION=0.187.0
ESBUILD_VERSION=0.28.2
work=target/studio-vendor
out=crates/cli/studio/web/vendor/three.module.js
mkdir -p "$work"
npm install --no-save --no-audit --no-fund --prefix "$work" "three@$THREE_VERSION" "esbuild@$ESBUILD_VERSION"
cat > "$work/entry.js" <<'JS'
export * from "three";
export { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
JS
"$work/node_modules/.bin/esbuild" "$work/entry.js" --bundle --format=esm --minify \
  --legal-comments=inline --outfile="$out"
{
  echo "// three.js $THREE_VERSION (MIT, https://threejs.org) with its GLTFLoader, bundled by tools/studio-vendor.sh."
  cat "$out"
} > "$out.tmp"
mv "$out.tmp" "$out"
echo "wrote $out ($(wc -c < "$out") bytes)"

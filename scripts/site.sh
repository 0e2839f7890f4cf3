#!/usr/bin/env bash
# QMS's site: the web app at the root and the user guide (docs/, mdBook) under guide/, in one
# folder, target/site/ (what .github/workflows/pages.yml publishes); every link in it checked
# offline (scripts/check_links.py). Installs what is missing (the web tools, wasm-opt, mdBook).
# Usage: bash scripts/site.sh [--reuse-dist]
#   --reuse-dist: take the app from dist/ as `trunk build --release` last wrote it (the test
#   command builds it just before) instead of building it again.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh

if [ "${1:-}" = "--reuse-dist" ]; then
  [ -f dist/index.html ] || die "no dist/index.html: run trunk build --release first, or drop --reuse-dist"
else
  step "web tools and wasm-opt"
  web_tools
  wasm_opt_tool
  step "the web app (trunk build --release -> dist/)"
  trunk build --release
fi

step "mdBook"
book_tool

step "the site: the app at target/site/, the guide at target/site/guide/"
rm -rf target/site
mkdir -p target/site
cp -R dist/. target/site/
mdbook build docs --dest-dir "$PWD/target/site/guide"

step "links: every relative link in the site points to a file and a heading that exist"
python3 scripts/check_links.py target/site
echo "the site is in target/site/ (serve it with any static file server, e.g. python3 -m http.server -d target/site)"

#!/usr/bin/env bash
# QMS: every test CI runs. Installs what it needs that is missing (Debian packages, the
# rustfmt/clippy components, the wasm32 target, wasm-bindgen-cli and trunk, the npm test
# packages, mdBook), then: rustfmt, clippy (native and wasm32), the no-GUI-core check, cargo test
# with and without default features (the user guide's generated and checked pages among the
# tests), the web build, the site (the app and the guide, links checked), the browser tests
# (WebGPU, WebGL2, every screen, the site), the desktop test, and the native-vs-wasm32
# trajectory comparison. Usage: bash scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
need_cargo

# The web bundle's size budget: the wasm the page loads, KiB (measured: docs/performance.md; 6656
# before the timeline, links and video, which added 306 KiB; 6784 before the Identification
# window, the narrow layout and the guide, which added 168 KiB; 6912 before the app's one text
# font, which took 294 KiB off: 6,748,852 bytes, 6591 KiB); 6656 before the controller
# interface, the geometric and PID controllers with their gain tables and panels, and the
# registry of users' controllers, which took the wasm from 6,781,838 to 6,914,071 bytes; since then
# 6,942,211 (the body-frame dynamics, the page's check for WebGPU and WebGL2 before the app starts,
# the guide's link to the user guide; not broken down); 6784 before a long link's replay in
# slices with its window, the phone tabs' tap tracker, the phone's one-row status line and the
# address's length check (issue 26), which took it from 6,941,754 to 6,946,859 bytes; 6790 before
# any vehicle (issue 43: a scenario's `vehicle` checked by name in the page, the rotor test stand
# for any vehicle), which took it from 6,947,453 to 6,953,647 bytes (the URDF reader is not in
# the page: it reads no vehicle files yet).
WASM_BUDGET_KB=6800

step "toolchain: rustfmt and clippy components"
rust_components

step "system packages"
# fonts-dejavu-core: the figures' font. mesa-vulkan-drivers, libvulkan1, libgl1-mesa-dri,
# libegl1: Mesa's CPU renderers (lavapipe, llvmpipe) for the GPU tests. chromium: the browser
# tests. xvfb, xauth and the X client libraries: the desktop test's window. nodejs, npm: the
# test driver (playwright-core).
packages=(mesa-vulkan-drivers libvulkan1 libgl1-mesa-dri libegl1 chromium xvfb xauth
  libxkbcommon-x11-0 libx11-xcb1 libxcursor1 libxi6 libxrandr2)
[ -n "${QMS_FONT:-}" ] || packages+=(fonts-dejavu-core)
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)
apt_install "${packages[@]}"
runtime_dir

step "web tools: wasm32 target, wasm-bindgen-cli, trunk; mdBook for the user guide"
web_tools
book_tool

step "npm packages for the end-to-end tests and wasm-opt (e2e/package-lock.json)"
(cd e2e && npm ci --no-audit --no-fund --loglevel=error)
wasm_opt_tool

step "rustfmt check"
cargo fmt --all -- --check

step "clippy, default features (-D warnings)"
# With the example in the same invocation its dependencies resolve to the library's features
# (alone it would check wgpu, egui and the library again without the dev-dependencies' ones).
cargo clippy --all-targets --locked -p qms -p own-controller -- -D warnings
cargo clippy --locked -p qms-python -- -D warnings

step "clippy, core only (--no-default-features, -D warnings)"
cargo clippy --all-targets --locked --no-default-features -- -D warnings

step "clippy, wasm32 (the web app and the wasm core check, -D warnings)"
cargo clippy --locked --target wasm32-unknown-unknown -- -D warnings
cargo clippy --locked -p wasm-core --target wasm32-unknown-unknown -- -D warnings
cargo clippy --locked -p own-controller --target wasm32-unknown-unknown -- -D warnings

step "no import circles between modules (scripts/module_arrows.py)"
python3 scripts/module_arrows.py --self-test
python3 scripts/module_arrows.py

step "the core depends on no GUI crate"
gui=$(cargo tree --locked --no-default-features -e normal --prefix none | grep -E '^(egui|eframe|wgpu|winit)[ -]' || true)
if [ -n "$gui" ]; then
  echo "the core (--no-default-features) pulls in GUI crates:" >&2
  echo "$gui" >&2
  exit 1
fi
echo "none"

step "tests, default features, and your own controller (examples/own_controller builds and flies the paper scenario)"
# One invocation: the two packages' dependencies resolve to the same features, so the example
# links the library the tests built (on its own, `-p own-controller` resolves them without the
# library's dev-dependencies' features and compiled 18 crates again, the library among them:
# the step took 141 s of a clean-clone run).
cargo test --locked -p qms -p own-controller

step "Python package: pip install ./python (maturin, abi3), then its tests (pytest)"
# The README's install line, with the test extra; the tests compare with the `qms` the Rust
# tests just built.
python3 -m pip install --quiet --disable-pip-version-check "./python[test]"
QMS_BIN="$PWD/target/debug/qms" python3 -m pytest -q python/tests

# The desktop test and the native side of the wasm comparison use the binary the tests just
# built (the test profile: opt-level 2, the same floating-point results as a release build),
# before the core-only tests rebuild it without the app: no separate release build.
qms_bin=target/debug/qms

step "desktop test: the native app under Xvfb, --screenshot (target/e2e/desktop.png)"
node e2e/desktop.mjs "$qms_bin" target/e2e

step "native vs wasm32: the core in Node flies the paper scenario, calm and windy, bit for bit as qms run does"
# The web build's profile (opt-level 2, fat LTO): the core as the page runs it.
cargo build --profile web --locked -p wasm-core --target wasm32-unknown-unknown
wasm-bindgen --target nodejs --out-dir target/wasm-core target/wasm32-unknown-unknown/web/wasm_core.wasm
node e2e/wasm-core.mjs target/wasm-core "$qms_bin" target/e2e assets/scenarios/paper.toml \
  assets/scenarios/paper-windy.toml

step "tests, core only (--no-default-features): the library's unit tests without the app"
# The integration tests run the same core code with or without the app feature (only the
# app, its tests and the binary's app stub are behind it): they ran above with the default
# features, and clippy's core-only pass compiled every target without the app (the binary's
# stub included, which has no tests: building it would compile the library once more for
# nothing). Here the library's unit tests run without it.
cargo test --locked --no-default-features --lib

step "web build (trunk build --release -> dist/: the web profile, wasm-opt -O2)"
trunk build --release

step "web bundle size budget (a size is deterministic: over the budget fails)"
wasm_budget_bytes=$((WASM_BUDGET_KB * 1024))
wasm_file=$(ls dist/*.wasm)
wasm_bytes=$(stat -c %s "$wasm_file")
wasm_gz_bytes=$(gzip -9 -c "$wasm_file" | wc -c)
echo "$wasm_file: $wasm_bytes bytes ($((wasm_bytes / 1024)) KiB), gzip -9: $wasm_gz_bytes bytes; budget $wasm_budget_bytes bytes"
if [ "$wasm_bytes" -gt "$wasm_budget_bytes" ]; then
  echo "the web bundle's wasm is $wasm_bytes bytes, over its budget of $wasm_budget_bytes bytes (WASM_BUDGET_KB in scripts/test.sh)" >&2
  exit 1
fi

step "the site: the app and the user guide (mdBook) in target/site/, every link checked (scripts/site.sh)"
python3 scripts/check_links.py --self-test
bash scripts/site.sh --reuse-dist

step "browser tests: headless Chromium on WebGPU and on WebGL2, every screen, the site (screenshots in target/e2e/)"
node e2e/browser.mjs target/site target/e2e

step "all checks passed in ${SECONDS} s"

#!/usr/bin/env bash
# QMS: the core's speed in WebAssembly next to native (a measurement, not a test: it reports and
# never fails on speed, so the test command does not run it). Builds the core for wasm32 with
# the web build's profile (opt-level 2, fat LTO, no debug assertions), the command line natively
# with the same profile, and flies the 100 s paper scenario with RIC in both, interleaved
# (e2e/wasm-bench.mjs; the report in target/e2e/wasm-bench.json). Needs Node and the tools
# scripts/test.sh installs. Usage: bash scripts/wasm-bench.sh [ROUNDS]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
need_cargo
web_tools
rounds=${1:-5}

step "the core for wasm32 in Node (the web profile)"
cargo build --profile web --locked -p wasm-core --target wasm32-unknown-unknown
wasm-bindgen --target nodejs --out-dir target/wasm-core target/wasm32-unknown-unknown/web/wasm_core.wasm

step "the command line natively, with the same profile"
cargo build --profile web --locked --no-default-features --bin qms

step "the paper scenario with RIC, $rounds rounds, wasm32 and native interleaved"
node e2e/wasm-bench.mjs target/wasm-core target/web/qms target/e2e assets/scenarios/paper.toml "$rounds"

#!/usr/bin/env bash
# QMS: the whole test suite. Installs what it needs that is missing, then runs every check
# CI runs. Usage: bash scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n== %s\n' "$*"; }

step "toolchain: rustfmt and clippy components"
if ! command -v cargo >/dev/null 2>&1; then
  echo "cargo is not on PATH: install Rust (rustup) first" >&2
  exit 1
fi
for component in rustfmt clippy; do
  if ! rustup component list --installed 2>/dev/null | grep -q "^${component}"; then
    echo "installing the ${component} component"
    rustup component add "${component}"
  fi
done

step "system packages: a TrueType font for the figures, Mesa's CPU renderers for the GPU tests"
# fonts-dejavu-core: the figures' font. mesa-vulkan-drivers + libvulkan1: lavapipe, the
# software Vulkan adapter the offscreen render test draws on (no GPU needed).
need=()
[ -f /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf ] || [ -n "${QMS_FONT:-}" ] || need+=(fonts-dejavu-core)
ls /usr/share/vulkan/icd.d/lvp_icd.*.json >/dev/null 2>&1 || need+=(mesa-vulkan-drivers)
ldconfig -p 2>/dev/null | grep -q 'libvulkan.so.1' || need+=(libvulkan1)
if [ "${#need[@]}" -gt 0 ]; then
  if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
    echo "installing ${need[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need[@]}"
  else
    echo "missing packages: ${need[*]} (as root: apt-get install ${need[*]})" >&2
    exit 1
  fi
else
  echo "present"
fi
# wgpu and Mesa want a private runtime directory.
if [ -z "${XDG_RUNTIME_DIR:-}" ] || [ ! -d "${XDG_RUNTIME_DIR}" ]; then
  export XDG_RUNTIME_DIR="${TMPDIR:-/tmp}/qms-xdg-$(id -u)"
  mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
fi

step "rustfmt check"
cargo fmt --all -- --check

step "clippy, default features (-D warnings)"
cargo clippy --all-targets --locked -- -D warnings

step "clippy, core only (--no-default-features, -D warnings)"
cargo clippy --all-targets --locked --no-default-features -- -D warnings

step "the core depends on no GUI crate"
gui=$(cargo tree --locked --no-default-features -e normal --prefix none | grep -E '^(egui|eframe|wgpu|winit)[ -]' || true)
if [ -n "$gui" ]; then
  echo "the core (--no-default-features) pulls in GUI crates:" >&2
  echo "$gui" >&2
  exit 1
fi
echo "none"

step "tests, default features"
cargo test --locked

step "tests, core only (--no-default-features)"
cargo test --locked --no-default-features

step "all checks passed"

# QMS: install what the build and the tests need that is missing (sourced by serve.sh and
# test.sh; every step says what it does). Versions are pinned: wasm-bindgen-cli to the
# wasm-bindgen of Cargo.lock, trunk to 0.21.14 (0.22 needs a newer rustc), mdBook to 0.5.4.

TRUNK_VERSION=0.21.14
MDBOOK_VERSION=0.5.4

# A step's heading, with the seconds since the script started, the disk space left and the
# size of target/ (a CI machine once ran out of disk in the web build).
step() {
  local free used
  free=$(df -h --output=avail . 2>/dev/null | tail -1 | tr -d ' ' || true)
  used=$( (du -sh target 2>/dev/null || true) | cut -f1)
  printf '\n== [%4ss] %s (disk free %s, target/ %s)\n' "$SECONDS" "$*" "${free:-?}" "${used:-0}"
}
die() {
  echo "error: $*" >&2
  exit 1
}

# The wasm-bindgen version Cargo.lock resolved (the CLI must be exactly this version).
lock_version() {
  awk -v crate="$1" '$1 == "name" && $3 == "\"" crate "\"" { getline; gsub(/"/, "", $3); print $3; exit }' Cargo.lock
}

need_cargo() {
  command -v cargo >/dev/null 2>&1 || die "cargo is not on PATH: install Rust with rustup first (https://rustup.rs)"
}

# apt_install PACKAGE... : install the Debian packages that are not installed yet.
apt_install() {
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ "${#missing[@]}" -eq 0 ]; then
    echo "system packages present: $*"
    return
  fi
  local sudo=()
  if [ "$(id -u)" != 0 ]; then
    command -v sudo >/dev/null 2>&1 || die "missing Debian packages ${missing[*]}; as root: apt-get install ${missing[*]}"
    sudo=(sudo)
  fi
  command -v apt-get >/dev/null 2>&1 || die "missing packages ${missing[*]} and no apt-get to install them"
  echo "installing Debian packages: ${missing[*]}"
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

rust_components() {
  for component in rustfmt clippy; do
    if ! rustup component list --installed 2>/dev/null | grep -q "^${component}"; then
      echo "installing the ${component} component"
      rustup component add "${component}"
    else
      echo "${component} present"
    fi
  done
}

# The web build's tools: the wasm32 target, wasm-bindgen-cli (= Cargo.lock), trunk.
web_tools() {
  need_cargo
  export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
  if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
    echo "adding the wasm32-unknown-unknown target"
    rustup target add wasm32-unknown-unknown
  else
    echo "wasm32-unknown-unknown target present"
  fi
  local wb
  wb=$(lock_version wasm-bindgen)
  [ -n "$wb" ] || die "Cargo.lock names no wasm-bindgen"
  grep -q "^wasm_bindgen = \"$wb\"" Trunk.toml ||
    die "Trunk.toml's [tools] wasm_bindgen must equal Cargo.lock's wasm-bindgen $wb"
  if [ "$(wasm-bindgen --version 2>/dev/null)" != "wasm-bindgen $wb" ]; then
    echo "installing wasm-bindgen-cli $wb (about 3 minutes on 2 cores)"
    # Not --locked: its lock file names a webpki-roots the registry no longer has.
    cargo install --quiet wasm-bindgen-cli --version "$wb" --force
  else
    echo "wasm-bindgen-cli $wb present"
  fi
  if [ "$(trunk --version 2>/dev/null)" != "trunk $TRUNK_VERSION" ]; then
    echo "installing trunk $TRUNK_VERSION (about 4 minutes on 2 cores)"
    # Unoptimized: trunk's own release profile (opt-level 3, fat LTO, one codegen unit) took
    # 8.7 minutes to build here, this 3.5; trunk only runs cargo, wasm-bindgen and wasm-opt and
    # copies files, and `trunk build --release` took the same time with either (106 and 117 s,
    # wasm-opt's 50+ s included) and wrote the same bytes.
    CARGO_PROFILE_RELEASE_OPT_LEVEL=0 CARGO_PROFILE_RELEASE_LTO=false \
      CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 \
      cargo install --quiet --locked trunk --version "$TRUNK_VERSION" --force
  else
    echo "trunk $TRUNK_VERSION present"
  fi
}

# wgpu and Mesa want a private runtime directory.
runtime_dir() {
  if [ -z "${XDG_RUNTIME_DIR:-}" ] || [ ! -d "${XDG_RUNTIME_DIR}" ]; then
    export XDG_RUNTIME_DIR="${TMPDIR:-/tmp}/qms-xdg-$(id -u)"
    mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
  fi
}

# wasm-opt for trunk's wasm-opt step (index.html's data-wasm-opt): binaryen's npm package at
# the version of e2e/package-lock.json (= Trunk.toml's [tools] wasm_opt), put on PATH.
wasm_opt_tool() {
  command -v npm >/dev/null 2>&1 || apt_install nodejs npm
  if [ "$(e2e/node_modules/.bin/wasm-opt --version 2>/dev/null | cut -d' ' -f3)" != "$(wasm_opt_version)" ]; then
    echo "installing the npm packages of e2e/package-lock.json (wasm-opt among them)"
    (cd e2e && npm ci --no-audit --no-fund --loglevel=error)
  else
    echo "wasm-opt $(wasm_opt_version) present (e2e/node_modules/.bin)"
  fi
  export PATH="$PWD/e2e/node_modules/.bin:$PATH"
}

# The binaryen version Trunk.toml pins (wasm_opt = "version_N" -> N).
wasm_opt_version() {
  sed -n 's/^wasm_opt = "version_\([0-9]*\)"$/\1/p' Trunk.toml
}

# mdBook for the user guide (docs/): built without its `serve` and `watch` features (no web
# server, no file watcher: fewer crates) and unoptimized (the book is small: it builds in a
# second either way; the install takes about 2 minutes on 2 cores instead of 5).
book_tool() {
  need_cargo
  export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
  if [ "$(mdbook --version 2>/dev/null)" != "mdbook v$MDBOOK_VERSION" ]; then
    echo "installing mdbook $MDBOOK_VERSION (about 2 minutes on 2 cores)"
    cargo install --quiet --locked mdbook --version "$MDBOOK_VERSION" --no-default-features \
      --features search --debug --force
  else
    echo "mdbook $MDBOOK_VERSION present"
  fi
}

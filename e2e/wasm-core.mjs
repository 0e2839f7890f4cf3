// Cross-platform determinism: the simulation core compiled to wasm32 (crates/wasm-core, through
// wasm-bindgen for Node) must fly the same bits as the native `qms run`. For each scenario and
// controller, the CSV the wasm core computes is compared byte for byte (SHA-256, and the first
// differing row and column if any) with the native one; the random streams' pinned values are
// checked in wasm too.
// Usage: node e2e/wasm-core.mjs WASM_PKG_DIR QMS_BINARY OUT_DIR SCENARIO...
import { spawnSync } from "node:child_process";
import { createHash } from "node:crypto";
import { readFileSync, mkdirSync, writeFileSync } from "node:fs";
import { createRequire } from "node:module";
import { basename, join, resolve } from "node:path";

const [pkgDir, qms, outDir, ...scenarios] = process.argv.slice(2);
if (!pkgDir || !qms || !outDir || scenarios.length === 0) {
  console.error("usage: node e2e/wasm-core.mjs WASM_PKG_DIR QMS_BINARY OUT_DIR SCENARIO...");
  process.exit(2);
}
const core = createRequire(import.meta.url)(resolve(pkgDir, "wasm_core.js"));
mkdirSync(outDir, { recursive: true });
const sha = (text) => createHash("sha256").update(text).digest("hex");
const failures = [];
const results = {};

let checks = 0;
for (const scenario of scenarios) {
  const name = basename(scenario, ".toml");
  const nativeDir = join(outDir, `wasm-core-native-${name}`);
  mkdirSync(nativeDir, { recursive: true });
  const native = spawnSync(qms, ["run", scenario, "--controller", "all", "--out", nativeDir], {
    encoding: "utf8",
    timeout: 300_000,
  });
  if (native.status !== 0) {
    console.error(native.stderr);
    console.error(`wasm-core: the native qms run of ${scenario} failed with ${native.status}`);
    process.exit(1);
  }
  const text = readFileSync(scenario, "utf8");
  for (const controller of ["ric", "fmrlc", "dflc", "se3", "pid"]) {
    checks += 1;
    const label = `${name} ${controller}`;
    const want = readFileSync(join(nativeDir, `${controller}.csv`), "utf8");
    const t0 = Date.now();
    const got = core.trajectory_csv(text, controller);
    const seconds = (Date.now() - t0) / 1000;
    const rows = got.split("\n").length - 2;
    results[label] = { native_sha256: sha(want), wasm_sha256: sha(got), rows, wasm_seconds: seconds };
    if (got === want) {
      console.log(`ok  ${label}: ${rows} rows, native and wasm32 identical (sha256 ${sha(got).slice(0, 16)}), wasm ${seconds.toFixed(2)} s`);
      continue;
    }
    const a = want.split("\n");
    const b = got.split("\n");
    const header = a[0].split(",");
    let where = `lengths ${a.length} and ${b.length} rows`;
    for (let i = 0; i < Math.min(a.length, b.length); i++) {
      if (a[i] !== b[i]) {
        const x = a[i].split(",");
        const y = b[i].split(",");
        const c = x.findIndex((v, k) => v !== y[k]);
        where = `row ${i} (t = ${x[0]} s), column ${header[c]}: native ${x[c]}, wasm ${y[c]}`;
        break;
      }
    }
    failures.push(`${label}: the wasm32 trajectory differs from the native one at ${where}`);
    writeFileSync(join(outDir, `wasm-core-${name}-${controller}.csv`), got);
  }
}
// Any vehicle's general dynamics (crate::articulated): two built-ins other than the paper's,
// flown open loop (rotors at hover plus a pattern, the joints driven, the motor lag on) for 3 s,
// native and wasm32 byte for byte.
for (const vehicle of ["hexa-arm3", "x8-arm6"]) {
  checks += 1;
  const label = `vehicle ${vehicle} open loop`;
  const native = spawnSync(qms, ["vehicle", vehicle, "--open-loop", "3"], { encoding: "utf8", timeout: 120_000 });
  if (native.status !== 0) {
    failures.push(`${label}: the native qms vehicle --open-loop failed: ${native.stderr}`);
    continue;
  }
  const got = core.vehicle_open_loop_csv(vehicle, 3);
  const rows = got.split("\n").length - 2;
  results[label] = { native_sha256: sha(native.stdout), wasm_sha256: sha(got), rows };
  if (got === native.stdout && rows >= 300) {
    console.log(`ok  ${label}: ${rows} rows, native and wasm32 identical (sha256 ${sha(got).slice(0, 16)})`);
  } else {
    const a = native.stdout.split("\n");
    const b = got.split("\n");
    const i = a.findIndex((row, k) => row !== b[k]);
    failures.push(`${label}: ${rows} rows; the wasm32 flight differs from the native one from row ${i}: native ${a[i]}, wasm ${b[i]}`);
    writeFileSync(join(outDir, `wasm-core-vehicle-${vehicle}.csv`), got);
  }
}
checks += 1;
const streams = JSON.parse(core.random_streams_report());
results.random_streams = streams;
if (streams.same) {
  console.log("ok  random streams: the pinned first values of every stream, in wasm32 too");
} else {
  failures.push(`random streams differ in wasm32 from the pinned native values: ${JSON.stringify(streams)}`);
}
writeFileSync(join(outDir, "wasm-core.json"), JSON.stringify(results, null, 2));
if (failures.length) {
  for (const f of failures) console.error(`FAIL ${f}`);
  console.log(`wasm-core: ${checks - failures.length} passed, ${failures.length} failed`);
  process.exit(1);
}
console.log(`wasm-core: ${checks} passed, 0 failed`);

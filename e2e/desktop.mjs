// Desktop end-to-end test: the native app in a real X window (Xvfb, lavapipe), started with
// `--screenshot`; checks that the picture it saved shows the vehicle where its state says.
// Usage: node e2e/desktop.mjs PATH/TO/qms OUT_DIR
import { spawnSync } from "node:child_process";
import { readFileSync, writeFileSync, mkdirSync, rmSync } from "node:fs";
import { join } from "node:path";
import { decodePng, checkVehicle } from "./pixels.mjs";

const [qms, outDir] = process.argv.slice(2);
if (!qms || !outDir) {
  console.error("usage: node e2e/desktop.mjs QMS_BINARY OUT_DIR");
  process.exit(2);
}
mkdirSync(outDir, { recursive: true });
const png = join(outDir, "desktop.png");
const json = join(outDir, "desktop.json");
rmSync(png, { force: true });
rmSync(json, { force: true });

// The app's settings: the first-run guide dismissed (it would lie over the view) for the
// runs that check the picture; a fresh settings folder for the one that checks the guide.
const config = join(outDir, "config");
const freshConfig = join(outDir, "config-fresh");
rmSync(config, { recursive: true, force: true });
rmSync(freshConfig, { recursive: true, force: true });
mkdirSync(join(config, "qms"), { recursive: true });
writeFileSync(join(config, "qms", "settings.toml"), "guide_dismissed = true\n");
const env = { ...process.env, XDG_CONFIG_HOME: config };

const frames = 60;
const t0 = Date.now();
const run = spawnSync(
  "xvfb-run",
  ["-a", "-s", "-screen 0 1280x800x24", qms, "--screenshot", png, "--frames", String(frames)],
  { encoding: "utf8", timeout: 180_000, env },
);
const seconds = (Date.now() - t0) / 1000;
process.stdout.write(run.stdout || "");
process.stderr.write(run.stderr || "");
if (run.status !== 0) {
  console.error(`desktop: qms exited with ${run.status} (signal ${run.signal}) after ${seconds} s`);
  process.exit(1);
}
const state = JSON.parse(readFileSync(json, "utf8"));
const failures = [];
if (state.frames < frames) failures.push(`only ${state.frames} frames drawn, asked for ${frames}`);
if (state.status !== "running") failures.push(`simulation ${state.status}: ${state.status_reason}`);
if (state.crash) failures.push(`the app caught a panic: ${state.crash}`);
if (!state.renderer || !/vulkan|gl/i.test(state.renderer)) failures.push(`renderer: ${state.renderer}`);
if (!(state.time_s > 0.1)) failures.push(`the simulation did not advance: t = ${state.time_s} s`);
let m;
try {
  m = checkVehicle(decodePng(readFileSync(png)), state, "desktop");
} catch (e) {
  failures.push(e.message);
}
// `qms --link`: the paper scenario's link at the pick (15 s) opens there, paused.
const link = spawnSync(qms, ["link", "--at", "15"], { encoding: "utf8" }).stdout.trim();
const linkPng = join(outDir, "desktop-link.png");
const linkJson = join(outDir, "desktop-link.json");
rmSync(linkPng, { force: true });
rmSync(linkJson, { force: true });
const opened = spawnSync(
  "xvfb-run",
  ["-a", "-s", "-screen 0 1280x800x24", qms, "--link", link, "--screenshot", linkPng, "--frames", "20"],
  { encoding: "utf8", timeout: 180_000, env },
);
if (opened.status !== 0) {
  failures.push(`qms --link exited with ${opened.status}: ${opened.stderr}`);
} else {
  const ls = JSON.parse(readFileSync(linkJson, "utf8"));
  if (ls.timeline.live_step !== 15000 || ls.playing !== false || Math.abs(ls.time_s - 15) > 1e-9) {
    failures.push(`qms --link did not open at 15 s, paused: step ${ls.timeline.live_step}, t = ${ls.time_s}, playing ${ls.playing}`);
  }
  try {
    checkVehicle(decodePng(readFileSync(linkPng)), ls, "desktop link");
  } catch (e) {
    failures.push(`qms --link: ${e.message}`);
  }
  console.log(`qms --link opened the paper scenario at t = ${ls.time_s} s (${link.length} characters): ${linkPng}`);
}
// A first start (no settings yet): the guide is open; nothing is remembered until it is closed.
{
  const guidePng = join(outDir, "desktop-guide.png");
  const guideJson = join(outDir, "desktop-guide.json");
  rmSync(guidePng, { force: true });
  rmSync(guideJson, { force: true });
  const first = spawnSync(
    "xvfb-run",
    ["-a", "-s", "-screen 0 1280x800x24", qms, "--screenshot", guidePng, "--frames", "10"],
    { encoding: "utf8", timeout: 180_000, env: { ...process.env, XDG_CONFIG_HOME: freshConfig } },
  );
  if (first.status !== 0) {
    failures.push(`qms on a first start exited with ${first.status}: ${first.stderr}`);
  } else {
    const gs = JSON.parse(readFileSync(guideJson, "utf8"));
    if (!(gs.layout.guide.open === true && gs.layout.guide.dismissed === false && gs.widgets["guide/window"])) {
      failures.push(`a first start does not show the guide: ${JSON.stringify(gs.layout.guide)}`);
    } else {
      console.log(`a first start shows the first-run guide at ${gs.widgets["guide/window"].map((x) => x.toFixed(0))}: ${guidePng}`);
    }
  }
}
if (failures.length) {
  console.error("desktop test FAILED:\n  " + failures.join("\n  "));
  process.exit(1);
}
console.log(
  `desktop test passed in ${seconds.toFixed(1)} s: ${state.frames} frames on ${state.renderer}, ` +
    `t = ${state.time_s.toFixed(2)} s, vehicle ${JSON.stringify(m)}; screenshot ${png}`,
);

// Browser end-to-end test: the site (scripts/site.sh's target/site/: the trunk build at the
// root, the user guide under guide/; or a bare dist/) served from 127.0.0.1 to the machine's
// Chromium, driven by playwright-core, once on WebGPU and once on WebGL2. Everything is read
// through the app's read-only state hook `window.qms.state()` and checked in screenshots.
//
// Usage: node e2e/browser.mjs SITE_DIR OUT_DIR [webgpu|gl|screens|site ...]   (default: both
// backends, the every-screen checks and the site's; `screens` or `site` alone runs only those)
// Env: QMS_CHROMIUM (default /usr/bin/chromium).
import { createServer } from "node:http";
import { readFile, mkdir, writeFile, rm, mkdtemp, stat } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join, extname, resolve, normalize } from "node:path";
import { chromium } from "playwright-core";
import { decodePng, checkVehicle, countTint } from "./pixels.mjs";

const [distArg, outArg, ...backendArgs] = process.argv.slice(2);
if (!distArg || !outArg) {
  console.error("usage: node e2e/browser.mjs DIST_DIR OUT_DIR [webgpu|gl ...]");
  process.exit(2);
}
const dist = resolve(distArg);
const outDir = resolve(outArg);
// `screens` alone: only the every-screen checks (they run with `gl`).
const onlyScreens = backendArgs.length === 1 && backendArgs[0] === "screens";
const onlySite = backendArgs.length === 1 && backendArgs[0] === "site";
const backends = onlyScreens || onlySite ? [] : backendArgs.length ? backendArgs : ["webgpu", "gl"];
const siteChecks = onlySite || backendArgs.length === 0;
const executablePath = process.env.QMS_CHROMIUM || "/usr/bin/chromium";

/** The bound on loading: navigation to the first frame the app draws (measured here: about 1 s). */
const FIRST_FRAME_BOUND_S = 15;

// Chromium's flags: no network chatter (the machine's network is closed), software GPUs.
const BASE_FLAGS = [
  "--no-sandbox",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--disable-quic",
];
const BACKEND_FLAGS = {
  webgpu: [
    "--enable-unsafe-webgpu",
    "--enable-features=Vulkan",
    "--use-vulkan=swiftshader",
    "--use-angle=swiftshader",
  ],
  gl: ["--use-angle=swiftshader", "--enable-unsafe-swiftshader"],
};
const EXPECTED_RENDERER = { webgpu: /^BrowserWebGpu/, gl: /^Gl/ };
// A browser with neither WebGPU nor WebGL2: no WebGL (the 3D APIs off) and, without
// --enable-unsafe-webgpu, no WebGPU adapter (measured with this Chromium: webgl2 null,
// requestAdapter() null).
const NO_GRAPHICS_FLAGS = ["--disable-3d-apis"];

const MIME = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript",
  ".wasm": "application/wasm",
  ".css": "text/css",
  ".png": "image/png",
  ".toml": "text/plain",
  ".svg": "image/svg+xml",
  ".json": "application/json",
  ".woff2": "font/woff2",
  ".woff": "font/woff",
  ".ttf": "font/ttf",
  ".txt": "text/plain",
};

function serve(root) {
  const server = createServer(async (req, res) => {
    const url = new URL(req.url, "http://127.0.0.1");
    const rel = normalize(decodeURIComponent(url.pathname)).replace(/^([/\\])+/, "");
    // A folder's address (`/`, `/guide/`) serves its index.html, as a static host does.
    const path = join(root, rel === "" || rel.endsWith("/") ? join(rel, "index.html") : rel);
    if (!path.startsWith(root)) {
      res.writeHead(403).end();
      return;
    }
    try {
      const body = await readFile(path);
      res.writeHead(200, { "content-type": MIME[extname(path)] || "application/octet-stream" });
      res.end(body);
    } catch {
      console.log(`  server: 404 ${url.pathname}`);
      res.writeHead(404).end("not found");
    }
  });
  return new Promise((ok) => server.listen(0, "127.0.0.1", () => ok(server)));
}

const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));
const dist3 = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const centre = (r) => [(r[0] + r[2]) / 2, (r[1] + r[3]) / 2];

// The pages of the main run start with the first-run guide already dismissed (it would lie
// over the view); the screens run below checks the guide itself on a fresh page.
const dismissGuide = () => {
  try {
    localStorage.setItem("qms.settings", "guide_dismissed = true\n");
  } catch (e) {
    // about:blank has no storage.
  }
};

/** The page's state once `pred` holds of it, polled every 100 ms for at most `timeoutS`; the
 *  page's error panel shown meanwhile ends the wait with its text. */
async function waitForState(page, label, what, pred, timeoutS, summary) {
  const t0 = Date.now();
  let s = null;
  while (Date.now() - t0 < timeoutS * 1000) {
    s = await page.evaluate(() => window.qms && window.qms.state());
    if (s && pred(s)) return s;
    const panel = await page.evaluate(() => {
      const e = document.getElementById("qms_error");
      return e && e.style.display === "block" ? e.textContent : null;
    });
    if (panel) throw new Error(`${label}the page shows an error while waiting for ${what}: ${panel}`);
    await sleep(100);
  }
  throw new Error(`${label}timed out after ${timeoutS} s waiting for ${what}; last state: ${JSON.stringify(s && summary(s))}`);
}

class Check {
  constructor(backend) {
    this.backend = backend;
    this.failures = [];
    this.measured = {};
    this.t0 = Date.now();
  }
  // Each line with the seconds since this run began: where the run's time goes.
  at() {
    return `${((Date.now() - this.t0) / 1000).toFixed(0).padStart(3)} s`;
  }
  info(what) {
    console.log(`  [${this.backend} ${this.at()}] info ${what}`);
  }
  that(ok, what) {
    console.log(`  [${this.backend} ${this.at()}] ${ok ? "ok  " : "FAIL"} ${what}`);
    if (!ok) this.failures.push(what);
    return ok;
  }
}

async function runBackend(backend, port) {
  const check = new Check(backend);
  const errors = [];
  const profile = await mkdtemp(join(tmpdir(), "qms-chromium-"));
  const browser = await chromium.launch({
    executablePath,
    headless: true,
    args: [...BASE_FLAGS, ...BACKEND_FLAGS[backend]],
    env: { ...process.env, HOME: profile },
  });
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
    await page.addInitScript(dismissGuide);
    page.on("console", (msg) => {
      if (msg.type() === "error") errors.push(`console error: ${msg.text()} (${msg.location().url})`);
    });
    page.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
    const state = () => page.evaluate(() => window.qms && window.qms.state());
    const waitState = (what, pred, timeoutS) =>
      waitForState(page, "", what, pred, timeoutS, (s) => ({ t: s.time_s, message: s.message, target: s.target, payload: s.payload, controller: s.controller, status: s.status }));
    const shot = async (name) => {
      const buf = await page.screenshot({ path: join(outDir, `browser-${backend}-${name}.png`) });
      return decodePng(buf);
    };
    // Click a widget where the last frame drew it (a fresh read: layouts move), as a hand
    // does: move there, let a frame see the pointer over it, press, hold for a frame, release.
    // (At the software renderers' 3-4 fps a bare mouse.click() puts the move, the press and
    // the release in one frame; a layout that settles in that frame loses the click.)
    const click = async (widget) => {
      const r = (await state()).widgets[widget];
      if (!check.that(Array.isArray(r), `widget ${widget} is published`)) throw new Error(`no widget ${widget}`);
      const [x, y] = centre(r);
      await page.mouse.move(x, y);
      await sleep(350);
      const again = (await state()).widgets[widget];
      if (Array.isArray(again) && (again[0] !== r[0] || again[1] !== r[1])) {
        const [x2, y2] = centre(again);
        await page.mouse.move(x2, y2);
        await sleep(350);
      }
      await page.mouse.down();
      await sleep(150);
      await page.mouse.up();
    };
    // A widget's rectangle once two reads 400 ms apart agree (a section that opens, a panel
    // that scrolls, move their widgets over a few frames).
    const settledWidget = async (widget) => {
      for (let i = 0; i < 20; i++) {
        const a = (await state()).widgets[widget];
        await sleep(400);
        const b = (await state()).widgets[widget];
        if (Array.isArray(a) && Array.isArray(b) && a.every((x, k) => Math.abs(x - b[k]) < 0.5)) return b;
      }
      throw new Error(`no settled widget ${widget} after 20 reads`);
    };
    // Type a value into a number field: a click turns it into a text edit; select all, type, Enter.
    const typeInto = async (widget, text) => {
      await click(widget);
      await sleep(300);
      await page.keyboard.press("Control+A");
      await page.keyboard.type(text);
      await page.keyboard.press("Enter");
    };

    // 1. Load and first frame.
    const t0 = Date.now();
    await page.goto(`http://127.0.0.1:${port}/?backend=${backend}`);
    let s = await waitState("the first frame", (s) => s.frames >= 1, FIRST_FRAME_BOUND_S);
    const firstFrameS = (Date.now() - t0) / 1000;
    check.measured.first_frame_s = firstFrameS;
    check.that(firstFrameS < FIRST_FRAME_BOUND_S, `first frame after ${firstFrameS.toFixed(1)} s (bound ${FIRST_FRAME_BOUND_S} s)`);
    check.that(EXPECTED_RENDERER[backend].test(s.renderer || ""), `renderer is ${s.renderer}`);
    // While the wasm downloaded, the loading line said how much had arrived (the wasm's own
    // size at the end, as the browser measured it), then that it starts.
    const loading = await page.evaluate(() => {
      const l = window.qmsLoading || null;
      const wasm = performance.getEntriesByType("resource").find((e) => e.name.endsWith("_bg.wasm"));
      return l && { ...l, wasm_bytes: wasm ? wasm.decodedBodySize : -1 };
    });
    check.that(
      loading !== null && loading.events > 0 && loading.received === loading.wasm_bytes &&
        loading.texts.some((t) => /^Loading QMS… [\d.]+ MB received$/.test(t)) &&
        loading.texts[loading.texts.length - 1] === "Starting QMS…",
      `the download's progress shown: ${loading ? `${loading.events} updates, ${loading.received} bytes received of the wasm's ${loading.wasm_bytes}, "${loading.texts.slice(-2).join('", then "')}"` : "none"}`,
    );
    s = await waitState("1 s of simulated time", (s) => s.time_s > 1.0, 30);
    const f0 = s.frames;
    const w0 = Date.now();
    await sleep(2000);
    s = await state();
    check.measured.fps = ((s.frames - f0) * 1000) / (Date.now() - w0);

    // 2. The canvas shows the vehicle.
    s = await state();
    check.measured.start = checkVehicle(await shot("start"), s, `${backend} start`);
    check.info(`vehicle drawn at the body's position: ${JSON.stringify(check.measured.start)}`);

    // 3. Pick far from the payload is refused, with the reason.
    const view = s.screen.view;
    await page.mouse.click(view[0] + 20, view[1] + 20); // focus the canvas, an empty corner
    await page.keyboard.press("p");
    s = await waitState("the pick-refused message", (s) => /pick refused/.test(s.message), 10);
    check.that(!s.payload.carried, `P far from the payload (${s.payload.gripper_distance_m.toFixed(2)} m): "${s.message}"`);

    // 4. The scenario brings the gripper to the payload at 13 s (its own pick is at 15 s):
    //    the P key picks it before that.
    s = await waitState(
      "the gripper within the pick tolerance",
      (s) => s.payload.gripper_distance_m < s.payload.pick_tolerance_m * 0.8,
      60,
    );
    await page.keyboard.press("p");
    s = await waitState("the payload carried", (s) => s.payload.carried, 10);
    check.that(/^picked/.test(s.message) && s.time_s < 15.0, `P near the payload picks it at t = ${s.time_s.toFixed(2)} s: "${s.message}"`);

    // 5. Drag the end-effector target in the view: the target moves, then the vehicle.
    const before = s.target.position_m.slice();
    const bodyBefore = s.screen.body.slice();
    const [mx, my] = s.screen.target;
    await page.mouse.move(mx, my);
    await page.mouse.down();
    for (let k = 1; k <= 10; k++) {
      await page.mouse.move(mx - 14 * k, my + 6 * k);
      await sleep(60);
    }
    await sleep(300);
    await page.mouse.up();
    s = await waitState("the target to move", (s) => dist3(s.target.position_m, before) > 0.2, 10);
    const target = s.target.position_m;
    check.that(s.target.reachable, `drag moved the target ${dist3(target, before).toFixed(2)} m to ${target.map((v) => v.toFixed(2))}`);
    const tMove = s.time_s;
    s = await waitState("the vehicle to reach the target", (s) => dist3(s.ee_position_m, target) < 0.05, 60);
    check.measured.move_s = s.time_s - tMove;
    check.info(`end effector within 5 cm of the dragged target ${check.measured.move_s.toFixed(2)} s (simulated) after the drag`);
    check.measured.moved = checkVehicle(await shot("moved"), s, `${backend} after the drag`);
    const px = Math.hypot(s.screen.body[0] - bodyBefore[0], s.screen.body[1] - bodyBefore[1]);
    check.that(px > 20, `the vehicle moved ${px.toFixed(0)} points on screen and is drawn there`);

    // 6. Switch the controller by its radio button, fly on FMRLC, switch back.
    await click("controller/fmrlc");
    s = await waitState("controller FMRLC", (s) => s.controller === "fmrlc" && s.controller_state === "fuzzy", 10);
    const tSwitch = s.time_s;
    s = await waitState("2 s on FMRLC", (s) => s.time_s > tSwitch + 2, 30);
    check.that(s.status === "running" && dist3(s.ee_position_m, target) < 0.1, `FMRLC flies: end effector ${dist3(s.ee_position_m, target).toFixed(3)} m from the target, ${s.status}`);
    await click("controller/ric");
    s = await waitState("controller RIC", (s) => s.controller === "ric" && s.controller_state === "ric", 10);
    check.info("switched back to RIC");

    // 7. Edit a gain: type a new kp for the shown channel into its field.
    const channel = s.gain_channel;
    const kp0 = s.gains.ric.kp;
    const kp1 = Math.round((kp0 * 1.3 + 0.5) * 100) / 100;
    await typeInto("gain/ric/kp", String(kp1));
    s = await waitState(`RIC kp of ${channel} = ${kp1}`, (s) => Math.abs(s.gains.ric.kp - kp1) < 1e-9, 10);
    const tGain = s.time_s;
    s = await waitState("2 s after the gain edit", (s) => s.time_s > tGain + 2, 30);
    check.that(s.status === "running", `RIC kp of ${channel} ${kp0} -> ${s.gains.ric.kp}, still flying (${dist3(s.ee_position_m, target).toFixed(3)} m from the target)`);

    // 8. Gains that destabilize the loop end in a crash the status line shows, and
    //    "reset with default gains" flies again from the scenario's start.
    await typeInto("gain/ric/kd", "1000000");
    s = await waitState("the crash", (s) => s.status !== "running", 30);
    check.that(/Press reset/.test(s.message), `Z kd = ${s.gains.ric.kd}: ${s.status} at t = ${s.time_s.toFixed(2)} s: ${s.status_reason}`);
    await shot("crashed");
    await click("status/reset_defaults");
    s = await waitState("the reset", (s) => s.status === "running" && s.time_s < 2, 10);
    check.that(s.gains.ric.kd === 3 && s.gains.ric.kp === kp0, `reset with default gains: Z kd ${s.gains.ric.kd}, kp ${s.gains.ric.kp}`);
    s = await waitState("3 s of flight after the reset", (s) => s.time_s > 3, 30);
    check.that(s.status === "running", `flying again after the reset (t = ${s.time_s.toFixed(2)} s)`);
    checkVehicle(await shot("after-reset"), s, `${backend} after the reset`);

    // 9. Disturbances: open the panel, set the wind by clicking its slider, push the vehicle
    //    with Ctrl + drag (a spring to the cursor while held), let go, close the panel.
    await click("disturbance/header");
    s = await waitState("the Disturbances panel", (s) => Array.isArray(s.widgets["disturbance/wind_speed"]), 10);
    // The section opens over a few frames (and the side panel may scroll as it grows): press
    // the slider where two reads 400 ms apart agree, and again if a frame lost the press (CI's
    // WebGPU run once lost it at 3.5 fps); the presses after the first are reported.
    const windBlows = (s) => Math.hypot(...s.disturbances.wind_mean_m_s) > 1;
    for (let press = 1; press <= 3 && !windBlows(s); press++) {
      const slider = await settledWidget("disturbance/wind_speed");
      await page.mouse.move(slider[0] + 0.3 * (slider[2] - slider[0]), (slider[1] + slider[3]) / 2);
      await sleep(350);
      await page.mouse.down();
      await sleep(150);
      await page.mouse.up();
      try {
        s = await waitState("the wind", windBlows, press < 3 ? 4 : 10);
        if (press > 1) check.info(`the wind slider took ${press} presses`);
      } catch (e) {
        if (press === 3) throw e;
        s = await state();
      }
    }
    const windSpeed = Math.hypot(...s.disturbances.wind_mean_m_s);
    check.that(s.disturbances.drag, `wind slider: ${windSpeed.toFixed(1)} m/s mean wind, drag on`);
    const tWind = s.time_s;
    s = await waitState("2 s in the wind", (s) => s.time_s > tWind + 2, 30);
    check.that(s.status === "running" && Math.hypot(...s.disturbances.wind_at_vehicle_m_s) > 1, `flying in ${Math.hypot(...s.disturbances.wind_at_vehicle_m_s).toFixed(1)} m/s of wind`);
    await shot("wind");
    await page.keyboard.down("Control");
    await page.mouse.move(...s.screen.body);
    await sleep(350);
    // A fresh read: the vehicle drifts in the wind (and the framed camera is close).
    s = await state();
    const [bx, by] = s.screen.body;
    await page.mouse.move(bx, by);
    await sleep(150);
    await page.mouse.down();
    for (let k = 1; k <= 8; k++) {
      await page.mouse.move(bx - 12 * k, by);
      await sleep(80);
    }
    s = await waitState("the push", (s) => s.disturbances.held_push !== null, 10);
    const force = Math.hypot(...s.disturbances.applied_force_n);
    check.that(s.disturbances.held_push.at === "body" && force > 0.5, `Ctrl + drag pushes the body with ${force.toFixed(1)} N`);
    await shot("push");
    await page.mouse.up();
    await page.keyboard.up("Control");
    s = await waitState("the push let go", (s) => s.disturbances.held_push === null, 10);
    check.that(Math.hypot(...s.disturbances.applied_force_n) === 0 && s.status === "running", "released: no force, still flying");
    await click("disturbance/header");
    s = await waitState("the panel closed", (s) => !s.widgets["disturbance/wind_speed"], 10);

    // 10. Files in the browser: the recorded run downloads as CSV; a scenario file opens from
    //    the file picker; a bad one is refused with its line and field.
    const [download] = await Promise.all([page.waitForEvent("download"), click("button/export")]);
    const csv = await readFile(await download.path(), "utf8");
    const lines = csv.trim().split("\n");
    check.that(/^time_s,/.test(lines[0]) && lines.length > 50, `export downloads ${download.suggestedFilename()}: ${lines.length - 1} rows, columns ${lines[0].split(",").length}`);
    const paper = await readFile(new URL("../assets/scenarios/paper.toml", import.meta.url), "utf8");
    const moved = paper
      .replace(/^name = .*$/m, 'name = "browser test: start elsewhere"')
      .replace("position_m = [0.0, 0.0, 1.0]", "position_m = [0.5, -0.5, 1.2]");
    const upload = async (name, text) => {
      const [chooser] = await Promise.all([
        page.waitForEvent("filechooser", { timeout: 15_000 }).catch(async (e) => {
          const why = await page.evaluate(() => ({
            user_activation: navigator.userActivation.isActive,
            rfd_overlays: [...document.querySelectorAll("#rfd-overlay")].map((o) => o.className),
            state: window.qms.state().message,
          }));
          throw new Error(`${e.message}; page: ${JSON.stringify(why)}`);
        }),
        click("button/open"),
      ]);
      await chooser.setFiles({ name, mimeType: "text/plain", buffer: Buffer.from(text) });
    };
    await upload("elsewhere.toml", moved);
    s = await waitState("the opened scenario", (s) => s.scenario === "browser test: start elsewhere", 10);
    check.that(Math.abs(s.q[0] - 0.5) < 0.05 && Math.abs(s.q[2] - 1.2) < 0.05, `opened elsewhere.toml: starts at X ${s.q[0].toFixed(2)}, Z ${s.q[2].toFixed(2)} m ("${s.message}")`);
    await upload("bad.toml", paper.replace("duration_s = 100.0", "duration_s = -5.0"));
    s = await waitState("the refusal", (s) => /bad\.toml/.test(s.message), 10);
    check.that(/^bad\.toml:\d+: field `duration_s`/.test(s.message) && s.scenario === "browser test: start elsewhere", `bad.toml refused, the open scenario kept: "${s.message}"`);

    // 11. Compare mode: all five controllers fly side by side, each its own vehicle drawn in
    //     its controller's colour; a target drag moves all of them; P picks with each; then
    //     RIC beside the geometric controller alone.
    s = await state();
    const instancesAlone = s.scene_instances;
    const rgbRic = [31, 119, 180];
    const blueAlone = countTint(await shot("before-compare"), s.screen.body, s.pixels_per_point, rgbRic);
    await click("compare/on");
    s = await waitState("five vehicles", (s) => s.comparing && s.vehicles.length === 5, 10);
    check.that(s.vehicles.map((v) => v.controller).join(",") === "ric,fmrlc,dflc,se3,pid", `compare on: ${s.vehicles.map((v) => v.controller).join(", ")}`);
    s = await waitState("the next frames", (s) => s.scene_instances > instancesAlone, 10);
    // The scoreboard widens the right panel: let the layout settle, then read it afresh.
    await sleep(1500);
    s = await state();
    check.that(s.scene_instances - instancesAlone >= 40, `the scene draws every vehicle: ${instancesAlone} -> ${s.scene_instances} mesh instances`);
    const blueCompare = countTint(await shot("compare-start"), s.vehicles[s.focus].screen_body, s.pixels_per_point, rgbRic);
    check.that(blueCompare.count >= blueAlone.count + 10, `the focused RIC vehicle is drawn in RIC's blue: ${blueAlone.count} -> ${blueCompare.count} of ${blueCompare.box} pixels`);
    const starts = s.vehicles.map((v) => v.q.slice(0, 3));
    const targetBefore = s.target.position_m.slice();
    const [tx, ty] = s.screen.target;
    await page.mouse.move(tx, ty);
    await page.mouse.down();
    for (let k = 1; k <= 10; k++) {
      await page.mouse.move(tx + 20 * k, ty - 6 * k);
      await sleep(60);
    }
    await sleep(300);
    await page.mouse.up();
    s = await waitState("the target to move", (s) => dist3(s.target.position_m, targetBefore) > 0.05, 10);
    const shift = dist3(s.target.position_m, targetBefore);
    const tDrag = s.time_s;
    s = await waitState("6 s after the drag", (s) => s.time_s > tDrag + 6, 60);
    const flown = s.vehicles.map((v, i) => dist3(v.q.slice(0, 3), starts[i]));
    check.that(flown.every((m) => m > 0.5 * shift) && s.vehicles.every((v) => v.status === "running"), `the drag moved the target ${shift.toFixed(2)} m and every vehicle with it: ${flown.map((m) => m.toFixed(2)).join(", ")} m, all flying`);
    await page.mouse.click(view[0] + 20, view[1] + 20);
    await page.keyboard.press("p");
    s = await waitState("a pick message for every vehicle", (s) => /RIC:.*FMRLC:.*DFLC:.*SE3:.*PID:/.test(s.message), 10);
    check.that(true, `P picks with each: "${s.message}"`);
    await shot("compare");
    for (const k of ["fmrlc", "dflc", "pid"]) {
      await click(`compare/${k}`);
      await waitState(`${k} to leave`, (s) => s.vehicles.every((v) => v.controller !== k), 10);
    }
    s = await state();
    check.that(s.vehicles.map((v) => v.controller).join(",") === "ric,se3", `compare mode with RIC and se3: ${s.vehicles.map((v) => v.controller).join(", ")}`);
    const tPair = s.time_s;
    s = await waitState("3 s of RIC beside se3", (s) => s.time_s > tPair + 3, 60);
    check.that(s.vehicles.length === 2 && s.vehicles.every((v) => v.status === "running"), `RIC and se3 fly side by side: ${s.vehicles.map((v) => `${v.controller} ${v.status}`).join(", ")}`);
    await shot("compare-ric-se3");

    // 12. Timeline, share links and video. A fresh page: a move, then paused and a link
    //     copied; the link opened in a new page shows the same instant and state (the replay
    //     is exact); the timeline scrubbed and resumed; a damaged link refused with a notice;
    //     a short video recorded and downloaded as WebM.
    await page.goto(`http://127.0.0.1:${port}/?backend=${backend}`);
    s = await waitState("2 s of simulated time", (s) => s.time_s > 2.0, 60);
    {
      const [mx, my] = s.screen.target;
      const before = s.target.position_m.slice();
      await page.mouse.move(mx, my);
      await page.mouse.down();
      for (let k = 1; k <= 8; k++) {
        await page.mouse.move(mx + 15 * k, my + 4 * k);
        await sleep(60);
      }
      await sleep(300);
      await page.mouse.up();
      s = await waitState("the target to move", (s) => dist3(s.target.position_m, before) > 0.05, 10);
    }
    const tLinkMove = s.time_s;
    s = await waitState("2 s after the move", (s) => s.time_s > tLinkMove + 2, 60);
    await page.mouse.click(s.screen.view[0] + 20, s.screen.view[1] + 20);
    await page.keyboard.press("Space");
    s = await waitState("the run paused", (s) => s.playing === false, 10);
    await sleep(500);
    await click("share/copy_link");
    s = await waitState("a link", (s) => typeof s.link === "string" && s.link.includes("#run="), 10);
    const shared = s;
    check.that(shared.timeline.inputs >= 1 && shared.link.length < 2000, `copy link after a move: ${shared.link.length} characters, ${shared.timeline.inputs} input(s), t = ${shared.time_s.toFixed(3)} s`);
    check.measured.link_chars = shared.link.length;
    {
      const other = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
      await other.addInitScript(dismissGuide);
      other.on("pageerror", (e) => errors.push(`page error (link page): ${e.message}`));
      await other.goto(shared.link);
      const t1 = Date.now();
      let o = null;
      while (Date.now() - t1 < 60000) {
        o = await other.evaluate(() => window.qms && window.qms.state());
        if (o && o.frames > 2 && o.timeline && o.timeline.live_step === shared.timeline.live_step) break;
        await sleep(200);
      }
      const same = o && o.time_s === shared.time_s && JSON.stringify(o.q) === JSON.stringify(shared.q) && JSON.stringify(o.target.position_m) === JSON.stringify(shared.target.position_m);
      check.that(same, `the link opens at the same instant in a new page: t = ${o && o.time_s} (shared ${shared.time_s}), q equal to the bit: ${same}`);
      await other.screenshot({ path: join(outDir, `browser-${backend}-link-opened.png`) });
      await other.close();
      // Back to the first page (a page behind another gets no animation frames).
      await page.bringToFront();
      await sleep(500);
    }
    // Scrub to 30% of the recorded range: the shown instant moves back, the live run waits.
    {
      // A fresh read: the link's text field appeared under the bar and the panel grew.
      s = await state();
      const bar = s.widgets["timeline/bar"];
      const x = bar[0] + 0.3 * (bar[2] - bar[0]);
      const y = (bar[1] + bar[3]) / 2;
      await page.mouse.move(x, y);
      await sleep(300);
      await page.mouse.down();
      await sleep(150);
      await page.mouse.up();
      s = await waitState("an earlier instant shown", (s) => s.timeline.reviewing, 10);
      const frac = s.timeline.shown_step / s.timeline.live_step;
      check.that(Math.abs(frac - 0.3) < 0.05 && s.timeline.live_step === shared.timeline.live_step, `scrubbing shows t = ${s.time_s.toFixed(2)} s (${(frac * 100).toFixed(0)}% of the run), the live run stays at step ${s.timeline.live_step}`);
      await shot("timeline-scrubbed");
      const shownStep = s.timeline.shown_step;
      await click("timeline/resume");
      s = await waitState("the run resumed", (s) => !s.timeline.reviewing, 10);
      check.that(s.timeline.live_step >= shownStep && s.timeline.live_step < shownStep + 2000 && s.playing, `resume from here continues from step ${shownStep}: now step ${s.timeline.live_step}, playing`);
    }
    // Video: record a second or two of the canvas; stopping downloads a WebM.
    {
      await click("picture/video");
      s = await waitState("video recording", (s) => /recording video/.test(s.message), 10);
      await sleep(2500);
      const download = page.waitForEvent("download", { timeout: 30000 });
      await click("picture/video");
      const d = await download;
      const path = await d.path();
      const size = path ? (await stat(path)).size : 0;
      check.that(d.suggestedFilename() === "qms-video.webm" && size > 1000, `record video downloads ${d.suggestedFilename()}: ${size} bytes`);
      check.measured.video_bytes = size;
    }
    // A damaged link: refused with a notice in the page, the default scenario runs. (A
    // fragment change alone does not reload a page: a blank page in between.)
    await page.goto("about:blank");
    await page.goto(`http://127.0.0.1:${port}/?backend=${backend}#run=${shared.link.split("#run=")[1].slice(0, 200)}`);
    s = await waitState("the refusal notice", (s) => s.notice && s.frames > 2, 30);
    check.that(/damaged|cut short/.test(s.notice) && s.scenario.startsWith("Khalifa"), `a damaged link is refused: "${s.notice}"`);
    await shot("link-refused");
    // A link far too long (Chromium's addresses stop at 2 MB; the app's links at 1 MB): refused
    // by its length before its text reaches the wasm memory, and taken out of the address
    // before eframe copies it. The memory grows by less than half the link (the running app's
    // own growth over those frames: 0.5 MB measured here; the copies took 4.3 MB), and the
    // address no longer holds it.
    const memBefore = s.wasm_memory_bytes;
    const linkChars = 1900000;
    await page.evaluate((n) => { location.hash = "run=" + "A".repeat(n); }, linkChars);
    s = await waitState("the too-long notice", (s) => s.notice && /characters long/.test(s.notice), 30);
    const grew = s.wasm_memory_bytes - memBefore;
    const left = await page.evaluate(() => location.hash.length);
    check.that(memBefore > 0 && grew < linkChars / 2 && left === 0, `a 1.9 MB link is refused ("${s.notice.slice(0, 80)}..."); the wasm memory grew by ${grew} bytes (of ${memBefore}); the address keeps ${left} characters of it`);

    // 13. The Robustness window's sweep in the page, time-sliced (wasm has no threads here):
    //     it advances in a share of each frame while the page keeps drawing.
    const fpsBefore = check.measured.fps;
    await page.goto(`http://127.0.0.1:${port}/?backend=${backend}&robustness`);
    s = await waitState("the sweep to start", (s) => s.sweep && s.sweep.running === true, 30);
    check.that(s.sweep.total === 25, `?robustness starts the default sweep: ${s.sweep.total} runs (5 payloads x 5 controllers)`);
    const tSweep = Date.now();
    s = await waitState("a first finished run", (s) => s.sweep.done >= 1, 120);
    const firstRunS = (Date.now() - tSweep) / 1000;
    const f1 = s.frames;
    const w1 = Date.now();
    await sleep(2000);
    s = await state();
    const fpsSweep = ((s.frames - f1) * 1000) / (Date.now() - w1);
    check.that(s.sweep.points.length >= 1 && s.sweep.points[0].runs >= 1, `the first run is plotted after ${firstRunS.toFixed(1)} s: ${JSON.stringify(s.sweep.points[0])}`);
    // Measured here: 5.0 -> 3.0 fps on WebGPU, 3.5 -> 3.5 on WebGL2 (software rendering, whose
    // frame rate varies from run to run); a frozen page would draw no frame at all.
    check.that(fpsSweep > 0.3 * fpsBefore && fpsSweep >= 0.8, `the page keeps drawing while it sweeps: ${fpsBefore.toFixed(1)} fps before, ${fpsSweep.toFixed(1)} fps sweeping`);
    check.measured.sweep_first_run_s = firstRunS;
    check.measured.fps_sweeping = fpsSweep;
    await shot("robustness");

    // 14. `?bench`: the core's speed in the page, in the page's text and the state hook.
    await page.goto(`http://127.0.0.1:${port}/?backend=${backend}&bench`);
    s = await waitState("the bench result", (s) => s.bench && s.bench.median_ms > 0, 120);
    const benchText = await page.textContent("#qms_bench");
    check.that(s.bench.runs_ms.length === 5 && s.bench.plant_steps_per_run === 100000 && benchText.includes(s.bench.median_ms.toFixed(1)), `?bench: ${benchText}`);
    check.measured.bench_median_ms = s.bench.median_ms;

    // 15. No panic, no error.
    check.that(s.crash === null, `no panic caught in a frame (${s.crash})`);
    check.that(errors.length === 0, `no console or page error${errors.length ? ": " + errors.join(" | ") : ""}`);
    check.measured.frames = s.frames;
    check.measured.sim_time_s = s.time_s;
    check.measured.renderer = s.renderer;
  } catch (e) {
    check.that(false, `${e.message}${errors.length ? " (errors: " + errors.join(" | ") + ")" : ""}`);
  } finally {
    await browser.close();
    await rm(profile, { recursive: true, force: true });
  }
  return check;
}

// Every screen, on WebGL2 (what phones have): a phone (390 x 844 at 3 device pixels per CSS
// pixel, touch), a tablet upright (768 x 1024 at 2) and a laptop (1280 x 800 at 1). The
// layout, the drawers' widgets inside the viewport, the canvas at the device's resolution,
// the first-run guide, touch orbit, pinch, two-finger pan and moving the target by touch,
// and the Identification window.
async function runScreens(port) {
  const check = new Check("screens");
  const errors = [];
  const browsers = [];
  const taps = { retried: 0 };
  // Each size its own browser, at its device pixel ratio: Playwright's deviceScaleFactor
  // emulation leaves ResizeObserver's devicePixelContentBoxSize in CSS pixels (measured with
  // this Chromium: 374 for a 374 CSS px canvas at 1, 2 and 3), which would hand eframe a canvas
  // of CSS size at 3 pixels per point. Chromium's --force-device-scale-factor and a metrics
  // override without a scale factor give what a real phone gives.
  // `returning`: a visitor who closed the first-run guide before (set before the page loads).
  const open = async (name, width, height, dpr, hasTouch, query = "", returning = false) => {
    const profile = await mkdtemp(join(tmpdir(), "qms-chromium-"));
    const browser = await chromium.launch({
      executablePath,
      headless: true,
      args: [...BASE_FLAGS, ...BACKEND_FLAGS.gl, `--force-device-scale-factor=${dpr}`],
      env: { ...process.env, HOME: profile },
    });
    browsers.push([browser, profile]);
    const context = await browser.newContext({ viewport: null, hasTouch });
    const page = await context.newPage();
    if (returning) await page.addInitScript(dismissGuide);
    page.on("pageerror", (e) => errors.push(`page error (${name}): ${e.message}`));
    const cdp = await context.newCDPSession(page);
    await cdp.send("Emulation.setDeviceMetricsOverride", { width, height, deviceScaleFactor: 0, mobile: false });
    await page.goto(`http://127.0.0.1:${port}/?backend=gl${query}`);
    const state = () => page.evaluate(() => window.qms && window.qms.state());
    const waitState = (what, pred, timeoutS) =>
      waitForState(page, `${name}: `, what, pred, timeoutS, (s) => ({ t: s.time_s, layout: s.layout, message: s.message }));
    // Touches through the browser's input pipeline, a frame apart (3-4 fps here).
    const touch = async (type, points) =>
      cdp.send("Input.dispatchTouchEvent", { type, touchPoints: points.map(([x, y], id) => ({ x, y, id })) });
    // Held until a whole frame has seen the press (a frame that sees the press and the release
    // also sees the finger gone, and egui then finds nothing under it), but not past egui's
    // long press (0.8 s, a context menu's gesture rather than a tap).
    const tap = async (x, y) => {
      const f0 = (await state()).frames;
      await touch("touchStart", [[x, y]]);
      await touch("touchMove", [[x, y]]);
      const t0 = Date.now();
      while (Date.now() - t0 < 600 && (await state()).frames < f0 + 2) await sleep(20);
      await touch("touchEnd", []);
      await sleep(500);
    };
    // A mouse click, held like the tap until a frame has seen the press.
    const click = async (x, y) => {
      await page.mouse.move(x, y);
      await sleep(350);
      const f0 = (await state()).frames;
      await page.mouse.down();
      const t0 = Date.now();
      while (Date.now() - t0 < 600 && (await state()).frames < f0 + 2) await sleep(20);
      await page.mouse.up();
      await sleep(500);
    };
    // Where the widget is once the layout has settled (two reads a few frames apart agree),
    // pressed there (a touch tap, or a mouse click with `press = click`).
    const tapWidget = async (widget, press = tap) => {
      let r = null;
      for (let i = 0; i < 20; i++) {
        const a = (await state()).widgets[widget];
        await sleep(400);
        const b = (await state()).widgets[widget];
        if (Array.isArray(a) && Array.isArray(b) && a.every((x, k) => Math.abs(x - b[k]) < 0.5)) {
          r = b;
          break;
        }
      }
      if (!r) throw new Error(`${name}: no settled widget ${widget}`);
      await press(...centre(r));
    };
    // A tap (or `press`) on a widget until `pred` holds of the state, at most six times (a
    // software-rendered page at 1 to 4 fps drops a tap now and then: CI's runs needed up to
    // three; the number of tries is reported).
    // `act` until `pred` holds of the state (read for `waitMs` after each, at least once), at
    // most `times` (a loaded page at 1 to 3 fps loses a tap or a gesture now and then); the
    // tries after the first are reported and counted. The state that held, or null.
    const actUntil = async (times, act, what, unit, pred, waitMs) => {
      for (let tries = 1; tries <= times; tries++) {
        await act();
        const t0 = Date.now();
        for (;;) {
          const s = await state();
          if (s && pred(s)) {
            if (tries > 1) check.info(`${what}: ${tries} ${unit}`);
            taps.retried += tries - 1;
            return s;
          }
          if (Date.now() - t0 >= waitMs) break;
          await sleep(100);
        }
      }
      return null;
    };
    const tapUntil = async (widget, what, pred, press = tap) => {
      const s = await actUntil(6, () => tapWidget(widget, press), what, "taps", pred, 4000);
      if (!s) throw new Error(`${name}: six presses on ${widget} and still not ${what}`);
      return s;
    };
    // A gesture: every finger from its start to its end in `steps` moves.
    // The first move waits until a frame has seen the press: moves that reach egui in the
    // press's own frame are not part of the drag (a move-target drag once moved the target by
    // under 0.1 m). A step a frame or so at this page's 2.5 to 3 fps.
    const gesture = async (from, to, steps = 8) => {
      const f0 = (await state()).frames;
      await touch("touchStart", from);
      const t0 = Date.now();
      while (Date.now() - t0 < 1500 && (await state()).frames < f0 + 2) await sleep(50);
      for (let k = 1; k <= steps; k++) {
        const f = k / steps;
        await touch("touchMove", from.map((p, i) => [p[0] + (to[i][0] - p[0]) * f, p[1] + (to[i][1] - p[1]) * f]));
        await sleep(300);
      }
      await sleep(250);
      await touch("touchEnd", []);
      await sleep(400);
    };
    // A gesture until `pred` holds, at most three times; the last state either way (the
    // caller's check reports it).
    const gestureUntil = async (from, to, what, pred, waitMs = 0) =>
      (await actUntil(3, () => gesture(from, to), what, "gestures", pred, waitMs)) ?? (await state());
    const canvas = () =>
      page.evaluate(() => {
        const c = document.getElementById("the_canvas_id");
        return { width: c.width, height: c.height, css_width: c.clientWidth, css_height: c.clientHeight };
      });
    return { context, page, state, waitState, click, tapWidget, tapUntil, gesture, gestureUntil, canvas };
  };
  const inside = (s, width, height, what) => {
    const out = Object.entries(s.widgets).filter(([, r]) => r[0] < -0.5 || r[2] > width + 0.5);
    check.that(out.length === 0, `${what}: every widget within the ${width} px width${out.length ? ": " + out.map(([k, r]) => `${k} ${r}`).join(", ") : ""}`);
  };
  try {
    // The phone.
    {
      const [W, H] = [390, 844];
      const p = await open("phone", W, H, 3, true);
      let s = await p.waitState("the first frames", (s) => s.frames > 3, 60);
      check.that(s.layout.narrow && s.layout.guide.open, `390 x 844: the narrow layout, the first-run guide open on a first visit`);
      const g = s.widgets["guide/window"];
      check.that(g && g[0] >= 0 && g[2] <= W && g[1] >= 0 && g[3] <= H, `the guide lies inside the screen: ${g}`);
      await p.page.screenshot({ path: join(outDir, "browser-phone-guide.png") });
      s = await p.tapUntil("guide/close", "the guide closed", (s) => !s.layout.guide.open);
      check.that(s.layout.guide.dismissed && s.layout.touch_seen, `a tap on "got it" closes the guide and it is remembered`);
      await p.page.reload();
      s = await p.waitState("the first frames after a reload", (s) => s.frames > 3, 60);
      check.that(!s.layout.guide.open, `after a reload the guide stays closed (local storage)`);
      const c = await p.canvas();
      check.that(s.pixels_per_point === 3 && c.width === W * 3 && c.css_width === W, `device pixel ratio 3: ${s.pixels_per_point} pixels per point, canvas ${c.width} x ${c.height} pixels for ${c.css_width} x ${c.css_height} CSS px`);
      check.measured.phone_canvas = c;
      {
        const [f0, w0] = [s.frames, Date.now()];
        await sleep(2000);
        check.measured.phone_fps = (((await p.state()).frames - f0) * 1000) / (Date.now() - w0);
        check.info(`phone: ${check.measured.phone_fps.toFixed(1)} fps`);
      }
      const v = s.screen.view;
      const share = ((v[2] - v[0]) * (v[3] - v[1])) / (W * H);
      check.that(share >= 0.6 && v[2] - v[0] >= W - 1, `the 3D view is ${(share * 100).toFixed(0)}% of the screen, ${(v[2] - v[0]).toFixed(0)} px wide`);
      check.measured.phone_view_share = share;
      const tabHeight = s.widgets["tab/simulation"][3] - s.widgets["tab/simulation"][1];
      check.that(tabHeight >= 35.5, `touch-sized tabs: ${tabHeight.toFixed(1)} CSS px tall`);
      check.measured.phone_tab_height_px = tabHeight;
      inside(s, W, H, "phone, drawers closed");
      // In CSS pixels (390 x 844): the user guide's picture of the phone layout (docs/phone.png).
      await p.page.screenshot({ path: join(outDir, "browser-phone.png"), scale: "css" });
      for (const d of ["simulation", "controller", "plots", "share"]) {
        s = await p.tapUntil(`tab/${d}`, `the ${d} drawer`, (s) => s.layout.drawer === d && s.widgets[`drawer/${d}`]);
        const r = s.widgets[`drawer/${d}`];
        check.that(r[0] >= -0.5 && r[2] <= W + 0.5 && r[1] >= -0.5 && r[3] <= H + 0.5, `the ${d} drawer opens inside the screen: ${r.map((x) => x.toFixed(1))}`);
        inside(s, W, H, `phone, ${d} drawer`);
        await p.page.screenshot({ path: join(outDir, `browser-phone-${d}.png`) });
      }
      s = await p.tapUntil("tab/share", "the drawers closed", (s) => s.layout.drawer === null);
      // Orbit: one finger across an empty part of the view (away from the marker and the vehicle).
      const [x0, y0] = [v[0] + 60, v[3] - 80];
      const yaw0 = s.layout.camera.yaw_rad;
      s = await p.gestureUntil([[x0, y0]], [[x0 + 160, y0 - 20]], "the orbit", (s) => Math.abs(s.layout.camera.yaw_rad - yaw0) > 0.3);
      check.that(Math.abs(s.layout.camera.yaw_rad - yaw0) > 0.3, `a one-finger drag orbits: yaw ${yaw0.toFixed(2)} -> ${s.layout.camera.yaw_rad.toFixed(2)} rad`);
      // Move the target by touch: the mode, then a drag; the vehicle flies there.
      s = await p.tapUntil("tab/move_target", "move-target mode", (s) => s.layout.move_target && s.widgets["target/height"]);
      const before = s.target.position_m.slice();
      // Anywhere in the view: from its middle, not from the marker.
      const [mx, my] = [(v[0] + v[2]) / 2, (v[1] + v[3]) / 2];
      // Tried again (at most three times) like the orbit and the pinch: at the page's 1 to 3
      // frames a second here a drag's first move can land before a frame has seen the press.
      s = await p.gestureUntil([[mx, my]], [[mx + 110, my + 50]], "the target moved by touch", (s) => dist3(s.target.position_m, before) > 0.1, 5000);
      const goal = s.target.position_m;
      check.that(s.target.reachable && dist3(goal, before) > 0.1, `a drag in move-target mode moves the target ${dist3(goal, before).toFixed(2)} m`);
      s = await p.waitState("the vehicle at the touched target", (s) => dist3(s.ee_position_m, goal) < 0.05, 120);
      check.that(s.status === "running", `the vehicle flies there: end effector ${dist3(s.ee_position_m, goal).toFixed(3)} m from it`);
      await p.page.screenshot({ path: join(outDir, "browser-phone-moved.png") });
      s = await p.tapUntil("tab/move_target", "move-target mode off", (s) => !s.layout.move_target);
      // Pinch out: closer.
      const d0 = s.layout.camera.distance_m;
      const [cx, cy] = [(v[0] + v[2]) / 2, (v[1] + v[3]) / 2 + 60];
      s = await p.gestureUntil([[cx - 40, cy], [cx + 40, cy]], [[cx - 140, cy], [cx + 140, cy]], "the pinch", (s) => s.layout.camera.distance_m < 0.8 * d0);
      check.that(s.layout.camera.distance_m < 0.8 * d0, `a pinch zooms: distance ${d0.toFixed(2)} -> ${s.layout.camera.distance_m.toFixed(2)} m`);
      // Two fingers together: pan.
      const t0 = s.layout.camera.target_m;
      const yaw1 = s.layout.camera.yaw_rad;
      s = await p.gestureUntil([[cx - 50, cy], [cx + 50, cy]], [[cx - 50, cy - 120], [cx + 50, cy - 120]], "the pan", (s) => dist3(s.layout.camera.target_m, t0) > 0.1);
      const moved = dist3(s.layout.camera.target_m, t0);
      check.that(moved > 0.1 && Math.abs(s.layout.camera.yaw_rad - yaw1) < 0.05, `a two-finger drag pans: the camera's target moved ${moved.toFixed(2)} m, yaw kept`);

      await p.context.close();
    }
    // The tablet upright and the laptop.
    for (const [name, W, H, dpr, narrow] of [["tablet", 768, 1024, 2, true], ["laptop", 1280, 800, 1, false]]) {
      const p = await open(name, W, H, dpr, name === "tablet");
      let s = await p.waitState("the first frames", (s) => s.frames > 3, 60);
      const c = await p.canvas();
      check.that(s.layout.narrow === narrow && s.pixels_per_point === dpr && c.width === W * dpr, `${W} x ${H} at ${dpr}: ${narrow ? "drawers" : "side panels"}, ${s.pixels_per_point} pixels per point, canvas ${c.width} pixels wide`);
      const [f0, w0] = [s.frames, Date.now()];
      await sleep(2000);
      const fps = (((await p.state()).frames - f0) * 1000) / (Date.now() - w0);
      check.info(`${name}: ${fps.toFixed(1)} fps`);
      check.measured[`${name}_fps`] = fps;
      if (s.layout.guide.open) {
        s = await p.tapUntil("guide/close", "the guide closed", (s) => !s.layout.guide.open);
      }
      inside(s, W, H, name);
      if (narrow) {
        s = await p.tapUntil("tab/controller", "the controller drawer", (s) => s.layout.drawer === "controller");
        inside(s, W, H, `${name}, controller drawer`);
      }
      await p.page.screenshot({ path: join(outDir, `browser-${name}.png`) });
      await p.context.close();
    }
    // The Identification window in the page: the default experiment fitted, applied to the mixer.
    {
      const p = await open("identification", 1280, 800, 1, false, "&identification", true);
      let s = await p.waitState("the identification result", (s) => s.identification.result, 60);
      const r = s.identification.result;
      check.that(r.points === 15 && r.kf_ci95[0] < r.kf_true && r.kf_true < r.kf_ci95[1], `?identification fits rotor 1 from ${r.points} points: KF ${r.kf.toExponential(4)} in [${r.kf_ci95.map((x) => x.toExponential(4))}], true ${r.kf_true.toExponential(4)}`);
      if (s.layout.guide.open) {
        // A click (not a tap: a touch turns on the touch-sized layout and moves every widget).
        s = await p.tapUntil("guide/close", "the guide closed", (s) => !s.layout.guide.open, p.click);
      }
      // The window grows as the fit's table and plots come in: the button is clicked where it
      // has settled (a click at the place read with the first result missed it once in CI).
      s = await p.tapUntil("ident/apply", "the mixer identified", (s) => s.identification.mixer.identified, p.click);
      check.that(s.identification.mixer.kf[0] === r.kf, `apply to the mixer: rotor 1's KF is now ${s.identification.mixer.kf[0].toExponential(4)}`);
      await p.page.screenshot({ path: join(outDir, "browser-identification.png") });
      await p.context.close();
    }
    check.measured.taps_retried = taps.retried;
    check.that(errors.length === 0, `no page error${errors.length ? ": " + errors.join(" | ") : ""}`);
  } catch (e) {
    check.that(false, `${e.message}${errors.length ? " (errors: " + errors.join(" | ") + ")" : ""}`);
  } finally {
    for (const [browser, profile] of browsers) {
      await browser.close();
      await rm(profile, { recursive: true, force: true });
    }
  }
  return check;
}

// The site: the app's first-run guide links into the user guide (beside the app, under
// guide/), the guide links back and draws its screenshots; and a browser with neither WebGPU
// nor WebGL2 gets the page that says what is missing and what to try, not wgpu's error.
async function runSite(port) {
  const check = new Check("site");
  const browsers = [];
  const launch = async (flags) => {
    const profile = await mkdtemp(join(tmpdir(), "qms-chromium-"));
    const browser = await chromium.launch({
      executablePath,
      headless: true,
      args: [...BASE_FLAGS, ...flags],
      env: { ...process.env, HOME: profile },
    });
    browsers.push([browser, profile]);
    return browser;
  };
  const origin = `http://127.0.0.1:${port}`;
  try {
    const guide = await stat(join(dist, "guide", "index.html")).then(() => true, () => false);
    if (check.that(guide, `the served folder holds the user guide (${dist}/guide/index.html: scripts/site.sh builds it)`)) {
      const browser = await launch(BACKEND_FLAGS.gl);
      const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
      await page.goto(`${origin}/?backend=gl`);
      // A fresh profile: the first-run guide opens, its user-guide link beside "got it".
      const s = await waitForState(page, "[site] ", "the first-run guide's link to the user guide",
        (s) => Array.isArray(s.widgets?.["guide/user_guide"]), 60, (s) => Object.keys(s.widgets ?? {}));
      const [x, y] = centre(s.widgets["guide/user_guide"]);
      const [popup] = await Promise.all([page.waitForEvent("popup", { timeout: 30_000 }), page.mouse.click(x, y)]);
      await popup.waitForLoadState("load");
      check.that(popup.url() === `${origin}/guide/index.html`, `the help's link opens the user guide in a new tab: ${popup.url()}`);
      const title = await popup.title();
      check.that(/QMS user guide/.test(title), `the guide's title: "${title}"`);
      const back = await popup.evaluate(() =>
        [...document.querySelectorAll("main a")].map((a) => a.href).filter((h) => !h.includes("/guide/") && h.endsWith("/index.html")));
      check.that(back.length > 0, `the guide links back to the app: ${back[0]}`);
      if (back.length) {
        const status = await popup.evaluate(async (h) => (await fetch(h)).status, back[0]);
        check.that(status === 200, `the app's page answers ${status}`);
      }
      await popup.goto(`${origin}/guide/app.html`);
      await popup.waitForLoadState("load");
      const images = await popup.evaluate(() =>
        [...document.querySelectorAll("main img")].map((i) => [i.getAttribute("src"), i.naturalWidth]));
      check.that(images.length >= 4 && images.every(([, w]) => w > 0),
        `the app chapter's ${images.length} screenshots load: ${images.map(([src, w]) => `${src} ${w} px`).join(", ")}`);
      await popup.screenshot({ path: join(outDir, "guide.png") });
    }
    const browser = await launch(NO_GRAPHICS_FLAGS);
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
    await page.goto(`${origin}/`);
    const shown = await page
      .waitForFunction(() => document.getElementById("qms_nogpu")?.style.display === "block", null, { timeout: 60_000 })
      .then(() => true, () => false);
    const text = await page.evaluate(() => document.getElementById("qms_nogpu")?.innerText ?? "");
    check.that(shown && /neither WebGPU nor WebGL2/.test(text) && /hardware acceleration/.test(text),
      `no WebGPU, no WebGL2: the page says so and what to try ("${text.split("\n").slice(0, 2).join(" / ")}")`);
    const gone = await page.evaluate(() => !document.getElementById("the_canvas_id") && !document.getElementById("qms_loading"));
    check.that(gone, "the canvas and the loading line are gone");
    const href = await page.evaluate(() => document.getElementById("qms_nogpu_guide")?.href ?? "");
    const status = href ? await page.evaluate(async (h) => (await fetch(h)).status, href) : 0;
    check.that(!guide || status === 200, `its link to the guide (${href}) answers ${status}`);
    await page.screenshot({ path: join(outDir, "no-graphics.png") });
  } catch (e) {
    check.that(false, `the site checks stopped: ${e.message}`);
  } finally {
    for (const [browser, profile] of browsers) {
      await browser.close();
      await rm(profile, { recursive: true, force: true });
    }
  }
  return check;
}

await mkdir(outDir, { recursive: true });
const server = await serve(dist);
const port = server.address().port;
console.log(`serving ${dist} on http://127.0.0.1:${port}/`);
let failed = 0;
const report = {};
for (const backend of backends) {
  if (!BACKEND_FLAGS[backend]) {
    console.error(`unknown backend ${backend} (allowed: webgpu, gl)`);
    process.exit(2);
  }
  const t0 = Date.now();
  const c = await runBackend(backend, port);
  report[backend] = { ...c.measured, wall_s: (Date.now() - t0) / 1000, failures: c.failures };
  if (c.failures.length) failed++;
}
if (backends.includes("gl") || onlyScreens) {
  const t0 = Date.now();
  const c = await runScreens(port);
  report.screens = { ...c.measured, wall_s: (Date.now() - t0) / 1000, failures: c.failures };
  if (c.failures.length) failed++;
}
if (siteChecks) {
  const t0 = Date.now();
  const c = await runSite(port);
  report.site = { ...c.measured, wall_s: (Date.now() - t0) / 1000, failures: c.failures };
  if (c.failures.length) failed++;
}
server.close();
await writeFile(join(outDir, "browser.json"), JSON.stringify(report, null, 2));
for (const [b, r] of Object.entries(report)) {
  const what =
    b === "site"
      ? "the help's link into the guide, the page without WebGPU and WebGL2"
      : b === "screens"
      ? `phone view ${((r.phone_view_share ?? 0) * 100).toFixed(0)}% of the screen, ${r.taps_retried ?? "-"} tap(s) tried again`
      : `first frame ${r.first_frame_s?.toFixed(1)} s, ${r.fps?.toFixed(1)} fps, ${r.renderer}`;
  console.log(`${b}: ${r.failures.length ? "FAILED" : "passed"} in ${r.wall_s.toFixed(1)} s; ${what}`);
}
process.exit(failed ? 1 : 0);

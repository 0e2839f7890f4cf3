// Browser end-to-end test: the trunk build (dist/) served from 127.0.0.1 to the machine's
// Chromium, driven by playwright-core, once on WebGPU and once on WebGL2. Everything is read
// through the app's read-only state hook `window.qms.state()` and checked in screenshots.
//
// Usage: node e2e/browser.mjs DIST_DIR OUT_DIR [webgpu|gl ...]   (default: both backends)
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
const backends = backendArgs.length ? backendArgs : ["webgpu", "gl"];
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

const MIME = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript",
  ".wasm": "application/wasm",
  ".css": "text/css",
  ".png": "image/png",
  ".toml": "text/plain",
};

function serve(root) {
  const server = createServer(async (req, res) => {
    const url = new URL(req.url, "http://127.0.0.1");
    const rel = normalize(decodeURIComponent(url.pathname)).replace(/^([/\\])+/, "");
    const path = join(root, rel === "" ? "index.html" : rel);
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

class Check {
  constructor(backend) {
    this.backend = backend;
    this.failures = [];
    this.measured = {};
  }
  info(what) {
    console.log(`  [${this.backend}] info ${what}`);
  }
  that(ok, what) {
    console.log(`  [${this.backend}] ${ok ? "ok  " : "FAIL"} ${what}`);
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
    page.on("console", (msg) => {
      if (msg.type() === "error") errors.push(`console error: ${msg.text()} (${msg.location().url})`);
    });
    page.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
    const state = () => page.evaluate(() => window.qms && window.qms.state());
    const waitState = async (what, pred, timeoutS) => {
      const t0 = Date.now();
      let s = null;
      while (Date.now() - t0 < timeoutS * 1000) {
        s = await state();
        if (s && pred(s)) return s;
        const panel = await page.evaluate(() => {
          const e = document.getElementById("qms_error");
          return e && e.style.display === "block" ? e.textContent : null;
        });
        if (panel) throw new Error(`the page shows an error while waiting for ${what}: ${panel}`);
        await sleep(100);
      }
      throw new Error(`timed out after ${timeoutS} s waiting for ${what}; last state: ${JSON.stringify(s && { t: s.time_s, message: s.message, target: s.target, payload: s.payload, controller: s.controller, status: s.status })}`);
    };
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
    const slider = s.widgets["disturbance/wind_speed"];
    await page.mouse.move(slider[0] + 0.3 * (slider[2] - slider[0]), (slider[1] + slider[3]) / 2);
    await sleep(350);
    await page.mouse.down();
    await sleep(150);
    await page.mouse.up();
    s = await waitState("the wind", (s) => Math.hypot(...s.disturbances.wind_mean_m_s) > 1, 10);
    const windSpeed = Math.hypot(...s.disturbances.wind_mean_m_s);
    check.that(s.disturbances.drag, `wind slider: ${windSpeed.toFixed(1)} m/s mean wind, drag on`);
    const tWind = s.time_s;
    s = await waitState("2 s in the wind", (s) => s.time_s > tWind + 2, 30);
    check.that(s.status === "running" && Math.hypot(...s.disturbances.wind_at_vehicle_m_s) > 1, `flying in ${Math.hypot(...s.disturbances.wind_at_vehicle_m_s).toFixed(1)} m/s of wind`);
    await shot("wind");
    const [bx, by] = s.screen.body;
    await page.keyboard.down("Control");
    await page.mouse.move(bx, by);
    await sleep(350);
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

    // 11. Compare mode: all three controllers fly side by side, each its own vehicle drawn in
    //     its controller's colour; a target drag moves all of them; P picks with each.
    s = await state();
    const instancesAlone = s.scene_instances;
    const rgbRic = [31, 119, 180];
    const blueAlone = countTint(await shot("before-compare"), s.screen.body, s.pixels_per_point, rgbRic);
    await click("compare/on");
    s = await waitState("three vehicles", (s) => s.comparing && s.vehicles.length === 3, 10);
    check.that(s.vehicles.map((v) => v.controller).join(",") === "ric,fmrlc,dflc", `compare on: ${s.vehicles.map((v) => v.controller).join(", ")}`);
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
    s = await waitState("a pick message for every vehicle", (s) => /RIC:.*FMRLC:.*DFLC:/.test(s.message), 10);
    check.that(true, `P picks with each: "${s.message}"`);
    await shot("compare");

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

    // 13. The Robustness window's sweep in the page, time-sliced (wasm has no threads here):
    //     it advances in a share of each frame while the page keeps drawing.
    const fpsBefore = check.measured.fps;
    await page.goto(`http://127.0.0.1:${port}/?backend=${backend}&robustness`);
    s = await waitState("the sweep to start", (s) => s.sweep && s.sweep.running === true, 30);
    check.that(s.sweep.total === 15, `?robustness starts the default sweep: ${s.sweep.total} runs (5 payloads x 3 controllers)`);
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
server.close();
await writeFile(join(outDir, "browser.json"), JSON.stringify(report, null, 2));
for (const [b, r] of Object.entries(report)) {
  console.log(
    `${b}: ${r.failures.length ? "FAILED" : "passed"} in ${r.wall_s.toFixed(1)} s; first frame ${r.first_frame_s?.toFixed(1)} s, ${r.fps?.toFixed(1)} fps, ${r.renderer}`,
  );
}
process.exit(failed ? 1 : 0);

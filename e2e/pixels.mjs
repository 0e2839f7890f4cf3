// Pixel checks shared by the browser and desktop tests: does a screenshot show the vehicle
// where the app's state says it drew it, on a drawn (not blank, not black) 3D view?
import { PNG } from "pngjs";

export function decodePng(buffer) {
  return PNG.sync.read(buffer);
}

function rgb(png, x, y) {
  const i = (png.width * y + x) * 4;
  return [png.data[i], png.data[i + 1], png.data[i + 2]];
}

const isDark = (p) => p.every((c) => c < 110);
const isLight = (p) => p.every((c) => c > 150);

/** Counts over a box of half-size r around (cx, cy), clipped to the image. */
function countBox(png, cx, cy, r, pred) {
  let n = 0;
  for (let y = Math.max(0, cy - r); y <= Math.min(png.height - 1, cy + r); y++) {
    for (let x = Math.max(0, cx - r); x <= Math.min(png.width - 1, cx + r); x++) {
      if (pred(rgb(png, x, y))) n++;
    }
  }
  return n;
}

/**
 * Check that `png` (decoded) shows the vehicle at `state.screen.body` inside the 3D view
 * `state.screen.view` (egui points; times `state.pixels_per_point` for pixels). Returns the
 * measurements; throws with them when a check fails.
 */
export function checkVehicle(png, state, label) {
  const ppp = state.pixels_per_point;
  if (!state.screen || !state.screen.body || !state.screen.view) {
    throw new Error(`${label}: the state has no screen positions: ${JSON.stringify(state.screen)}`);
  }
  const [bx, by] = state.screen.body.map((v) => Math.round(v * ppp));
  const [x0, y0, x1, y1] = state.screen.view.map((v) => Math.round(v * ppp));
  const r = Math.max(6, Math.round(7 * ppp));
  const box = (2 * r + 1) ** 2;
  const darkAtBody = countBox(png, bx, by, r, isDark);
  // The view's background: a 9 x 9 lattice over the view, away from the vehicle.
  let light = 0;
  let sampled = 0;
  const seen = new Set();
  for (let i = 1; i <= 9; i++) {
    for (let j = 1; j <= 9; j++) {
      const x = Math.round(x0 + ((x1 - x0) * i) / 10);
      const y = Math.round(y0 + ((y1 - y0) * j) / 10);
      if (Math.hypot(x - bx, y - by) < 60 * ppp) continue;
      const p = rgb(png, x, y);
      seen.add(p.join(","));
      sampled++;
      if (isLight(p)) light++;
    }
  }
  const m = { label, body_px: [bx, by], dark_at_body: darkAtBody, box, light_background: light, sampled, distinct_background_colours: seen.size };
  const problems = [];
  if (bx < x0 || bx > x1 || by < y0 || by > y1) problems.push("the body is outside the 3D view");
  if (darkAtBody < box * 0.15) problems.push(`too few dark (vehicle) pixels at the body: ${darkAtBody} of ${box}`);
  if (light < sampled * 0.6) problems.push(`the view's background is not drawn: ${light} of ${sampled} samples light`);
  if (seen.size < 2) problems.push("the view is one flat colour (no grid drawn)");
  if (problems.length) {
    throw new Error(`${label}: ${problems.join("; ")}; measured ${JSON.stringify(m)}`);
  }
  return m;
}

/** Hue (degrees) and saturation of an RGB triple. */
function hueSat([r, g, b]) {
  const max = Math.max(r, g, b);
  const min = Math.min(r, g, b);
  const d = max - min;
  const sat = max === 0 ? 0 : d / max;
  if (d === 0) return [0, 0];
  let h;
  if (max === r) h = ((g - b) / d) % 6;
  else if (max === g) h = (b - r) / d + 2;
  else h = (r - g) / d + 4;
  return [(h * 60 + 360) % 360, sat];
}

/**
 * Pixels around a point (CSS px, `ppp` physical per CSS) whose hue is within 25 degrees of
 * `tint`'s (an [r, g, b] of 0..255), saturated and no lighter than the tint: how much of a
 * vehicle drawn in its controller's colour is there. Returns { count, box }.
 */
export function countTint(png, at, ppp, tint, radiusCss = 10) {
  const [cx, cy] = at.map((v) => Math.round(v * ppp));
  const r = Math.max(6, Math.round(radiusCss * ppp));
  const [th] = hueSat(tint);
  // A solid tinted mesh: the tint's hue, strongly saturated, and no lighter than the tint
  // itself lit fully (translucent rotor discs over the light background are lighter).
  const brightest = Math.max(...tint) * 1.1;
  const near = (p) => {
    const [h, s] = hueSat(p);
    const dh = Math.min(Math.abs(h - th), 360 - Math.abs(h - th));
    return s > 0.5 && dh < 25 && Math.max(...p) <= brightest;
  };
  return { count: countBox(png, cx, cy, r, near), box: (2 * r + 1) ** 2 };
}

// The preshape web page: pose a query, see the scene drawn from the simulator's own geometry,
// the proven answer with every candidate and the moment over time of its proof; run any scene;
// watch jobs and switch models. No library: the drawing and the plots are plain SVG.
"use strict";

// Console errors and uncaught exceptions are kept where a browser test can read them.
window.__errors = [];
window.addEventListener("error", (e) => window.__errors.push(String(e.message)));
window.addEventListener("unhandledrejection", (e) => window.__errors.push(String(e.reason)));

const $ = (id) => document.getElementById(id);
const SVG = "http://www.w3.org/2000/svg";
let example = null; // the built-in example scene: the hand the default models were trained for

// ----- talking to the service -----

async function api(method, path, body) {
  const headers = {};
  if (body !== undefined) headers["content-type"] = "application/json";
  const token = $("token").value.trim();
  if (token) headers["authorization"] = "Bearer " + token;
  const r = await fetch(path, {
    method,
    headers,
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const text = await r.text();
  let json = null;
  try { json = text ? JSON.parse(text) : null; } catch (_) { json = { detail: text }; }
  return { status: r.status, ok: r.ok, json };
}

function clearErrors(scope) {
  for (const e of scope.querySelectorAll(".error")) e.textContent = "";
}

/// Shows a problem (RFC 9457) next to the field it names: the error slot whose `data-for` is the
/// longest prefix of the problem's field, else `fallback`.
function showProblem(scope, problem, fallback) {
  const field = (problem && problem.field) || fallback;
  const slots = [...scope.querySelectorAll(".error[data-for]")];
  let best = null;
  for (const s of slots) {
    const f = s.dataset.for;
    if (field === f || field.startsWith(f + ".") || field.startsWith(f + "[")) {
      if (!best || f.length > best.dataset.for.length) best = s;
    }
  }
  if (!best) best = scope.querySelector(`.error[data-for="${fallback}"]`);
  const text = (problem && (problem.detail || problem.title)) || "request failed";
  best.textContent = (problem && problem.field ? problem.field + ": " : "") + text;
  best.dataset.field = field;
}

// ----- number formatting (as the PNG plots do: scientific for tiny or huge ranges) -----

function tickLabel(v, lo, hi) {
  const span = Math.abs(hi - lo);
  if (!isFinite(v) || !(span > 0)) return String(v);
  if (Math.abs(v) <= 1e-6 * span) return "0";
  const step = span / 10;
  const scale = Math.max(Math.abs(lo), Math.abs(hi));
  if (scale >= 1e-2 && scale < 1e5) {
    return v.toFixed(Math.min(12, Math.max(0, -Math.floor(Math.log10(step)))));
  }
  return v.toExponential(Math.min(12, Math.max(0, Math.ceil(Math.log10(scale / step)))));
}

function fmt(v, digits = 4) {
  if (v === null || v === undefined) return "—";
  if (typeof v !== "number") return String(v);
  if (v === 0) return "0";
  const a = Math.abs(v);
  return a >= 1e-2 && a < 1e5 ? v.toFixed(digits) : v.toExponential(digits - 1);
}

function niceTicks(lo, hi, n = 6) {
  const raw = (hi - lo) / n;
  const mag = Math.pow(10, Math.floor(Math.log10(raw)));
  // Steps at most twice the raw step, so an axis always has at least n / 2 ticks.
  const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((s) => s >= raw) || raw;
  const ticks = [];
  for (let t = Math.ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step) ticks.push(t);
  return ticks;
}

// ----- SVG helpers -----

function el(name, attrs, parent) {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

function text(parent, x, y, s, attrs) {
  const t = el("text", Object.assign({ x, y, "font-size": 11 }, attrs || {}), parent);
  t.textContent = s;
  return t;
}

/// A line plot of `series` ([{x, y, colour, label}]) with labelled axes, ticks that fit the
/// range and a legend in the corner the curves leave emptiest.
function linePlot(svg, series, xLabel, yLabel, band) {
  svg.replaceChildren();
  const W = 640, H = 300, L = 80, R = 15, T = 15, B = 40;
  const xs = series.flatMap((s) => s.x), ys = series.flatMap((s) => s.y).concat([0]);
  let [x0, x1] = [Math.min(...xs), Math.max(...xs)];
  let [y0, y1] = [Math.min(...ys), Math.max(...ys)];
  if (!(x1 > x0)) x1 = x0 + 1;
  const pad = 0.05 * Math.max(y1 - y0, 1e-300);
  y0 -= pad; y1 += pad;
  const px = (x) => L + (x - x0) / (x1 - x0) * (W - L - R);
  const py = (y) => T + (y1 - y) / (y1 - y0) * (H - T - B);
  if (band) el("rect", { x: px(band[0]), y: T, width: px(band[1]) - px(band[0]), height: H - T - B, fill: "#ffebc8" }, svg);
  for (const t of niceTicks(y0, y1)) {
    el("line", { x1: L, x2: W - R, y1: py(t), y2: py(t), stroke: "#e3e7ec" }, svg);
    text(svg, L - 6, py(t) + 4, tickLabel(t, y0, y1), { "text-anchor": "end", class: "ytick" });
  }
  for (const t of niceTicks(x0, x1)) {
    text(svg, px(t), H - B + 16, tickLabel(t, x0, x1), { "text-anchor": "middle" });
  }
  el("line", { x1: L, x2: W - R, y1: py(0), y2: py(0), stroke: "#888" }, svg);
  el("rect", { x: L, y: T, width: W - L - R, height: H - T - B, fill: "none", stroke: "#555" }, svg);
  text(svg, (L + W - R) / 2, H - 6, xLabel, { "text-anchor": "middle" });
  text(svg, 14, (T + H - B) / 2, yLabel, { "text-anchor": "middle", transform: `rotate(-90 14 ${(T + H - B) / 2})` });
  for (const s of series) {
    const d = s.x.map((x, k) => `${k ? "L" : "M"}${px(x).toFixed(1)},${py(s.y[k]).toFixed(1)}`).join("");
    el("path", { d, fill: "none", stroke: s.colour, "stroke-width": s.width || 1.5, class: "curve" }, svg);
  }
  // The legend goes to the corner with the fewest points.
  const counts = [0, 0, 0, 0];
  for (const s of series) s.x.forEach((x, k) => {
    const u = (x - x0) / (x1 - x0), v = (s.y[k] - y0) / (y1 - y0);
    if (u <= 0.45 && v >= 0.65) counts[0]++;
    if (u >= 0.55 && v >= 0.65) counts[1]++;
    if (u <= 0.45 && v <= 0.35) counts[2]++;
    if (u >= 0.55 && v <= 0.35) counts[3]++;
  });
  const c = counts.indexOf(Math.min(...counts));
  const lw = 220, lh = 16 * series.length + 8;
  const lx = c % 2 === 0 ? L + 8 : W - R - lw - 8, ly = c < 2 ? T + 8 : H - B - lh - 8;
  const g = el("g", { class: "legend" }, svg);
  el("rect", { x: lx, y: ly, width: lw, height: lh, fill: "white", "fill-opacity": 0.85, stroke: "#555" }, g);
  series.forEach((s, k) => {
    el("line", { x1: lx + 8, x2: lx + 28, y1: ly + 12 + 16 * k, y2: ly + 12 + 16 * k, stroke: s.colour, "stroke-width": 2 }, g);
    text(g, lx + 34, ly + 16 + 16 * k, s.label);
  });
}

/// Bars of `values`, blue positive and red negative, numbered from 1.
function barPlot(svg, values, yLabel) {
  svg.replaceChildren();
  const W = 640, H = 300, L = 80, R = 15, T = 15, B = 40;
  let y0 = Math.min(0, ...values), y1 = Math.max(0, ...values);
  const pad = 0.05 * Math.max(y1 - y0, 1e-300);
  y0 -= pad; y1 += pad;
  const n = Math.max(values.length, 1), w = (W - L - R) / n;
  const py = (y) => T + (y1 - y) / (y1 - y0) * (H - T - B);
  for (const t of niceTicks(y0, y1)) {
    el("line", { x1: L, x2: W - R, y1: py(t), y2: py(t), stroke: "#e3e7ec" }, svg);
    text(svg, L - 6, py(t) + 4, tickLabel(t, y0, y1), { "text-anchor": "end" });
  }
  values.forEach((v, k) => {
    el("rect", { x: L + k * w + 0.1 * w, y: Math.min(py(v), py(0)), width: 0.8 * w, height: Math.abs(py(v) - py(0)), fill: v >= 0 ? "#286ec8" : "#d24632", class: "bar" }, svg);
    text(svg, L + (k + 0.5) * w, H - B + 16, String(k + 1), { "text-anchor": "middle" });
  });
  el("rect", { x: L, y: T, width: W - L - R, height: H - T - B, fill: "none", stroke: "#555" }, svg);
  text(svg, (L + W - R) / 2, H - 6, "cell", { "text-anchor": "middle" });
  text(svg, 14, (T + H - B) / 2, yLabel, { "text-anchor": "middle", transform: `rotate(-90 14 ${(T + H - B) / 2})` });
}

/// The scene's outline (from `/v1/outline`) drawn to scale, y up.
function drawScene(svg, o) {
  svg.replaceChildren();
  const [w, h] = o.tank, S = 400 / Math.max(w, h);
  const p = ([x, y]) => `${(x * S).toFixed(2)},${((h - y) * S).toFixed(2)}`;
  svg.setAttribute("viewBox", `0 0 ${w * S} ${h * S}`);
  el("rect", { x: 0, y: 0, width: w * S, height: h * S, fill: o.water_top === null ? "#cfe3f7" : "#f4f6f8" }, svg);
  if (o.water_top !== null) el("rect", { x: 0, y: (h - o.water_top) * S, width: w * S, height: o.water_top * S, fill: "#cfe3f7" }, svg);
  if (o.object) {
    el("polygon", { points: o.object.map(p).join(" "), fill: "#f4a261", stroke: "#6b3e17", class: "object" }, svg);
    const [cx, cy] = p(o.object_cog).split(",");
    el("circle", { cx, cy, r: 3, fill: "#6b3e17" }, svg);
  }
  for (const bar of o.hand) el("polygon", { points: bar.map(p).join(" "), fill: "#52606d", stroke: "#1f2933", class: "hand" }, svg);
  if (o.tips) for (const t of o.tips) {
    const [cx, cy] = p(t).split(",");
    el("circle", { cx, cy, r: 2.5, fill: "#e63946" }, svg);
  }
}

// ----- 3D scenes (since 0.4.11): the bodies' faces in a turnable axonometric view -----

let lastOutline = null; // the outline drawn last, redrawn when the view turns

function drawAnyScene(o) {
  lastOutline = o;
  if (o.dimension === 3) drawScene3d($("scene"), o, Number($("view-yaw").value));
  else drawScene($("scene"), o);
}

/// A 3D outline seen from `yawDeg` about the vertical (y up) and 30 degrees above. The object
/// and every bar of the hand are convex, so a face is drawn only when it faces the viewer (its
/// normal pointing out of its part's centre and toward the eye); each drawn face is cut into tiles of at most
/// `TILE` (m) a side, and the tiles are painted far to near. Sorting whole faces put the cube's
/// large faces over fingers in front of them (their centres are far behind the fingers').
const TILE = 0.02;
function drawScene3d(svg, o, yawDeg) {
  svg.replaceChildren();
  const [w, h, d] = o.tank;
  const c = [w / 2, h / 2, d / 2];
  const yaw = (yawDeg * Math.PI) / 180, up = Math.PI / 6;
  const view = ([x, y, z]) => {
    const [px, py, pz] = [x - c[0], y - c[1], z - c[2]];
    const X = Math.cos(yaw) * px - Math.sin(yaw) * pz;
    const Z = Math.sin(yaw) * px + Math.cos(yaw) * pz;
    return [X, Math.cos(up) * py - Math.sin(up) * Z, Math.sin(up) * py + Math.cos(up) * Z];
  };
  const corners = [];
  for (const x of [0, w]) for (const y of [0, h]) for (const z of [0, d]) corners.push([x, y, z]);
  const seen = corners.map(view);
  const span = Math.max(...seen.map((p) => Math.abs(p[0])), ...seen.map((p) => Math.abs(p[1])));
  const S = 190 / span;
  const p2 = (q) => `${(200 + q[0] * S).toFixed(2)},${(200 - q[1] * S).toFixed(2)}`;
  svg.setAttribute("viewBox", "0 0 400 400");
  el("rect", { x: 0, y: 0, width: 400, height: 400, fill: "#f4f6f8" }, svg);
  // The tank's edges: corners that differ in one coordinate.
  for (let a = 0; a < 8; a++) for (let b = a + 1; b < 8; b++) {
    const differ = [0, 1, 2].filter((k) => corners[a][k] !== corners[b][k]).length;
    if (differ === 1) el("line", { x1: p2(seen[a]).split(",")[0], y1: p2(seen[a]).split(",")[1], x2: p2(seen[b]).split(",")[0], y2: p2(seen[b]).split(",")[1], stroke: "#9aa5b1" }, svg);
  }
  const colour = (body) => (body === 0 ? [244, 162, 97] : body === 1 ? [82, 96, 109] : [123, 135, 148]);
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const mean = (ps) => [0, 1, 2].map((k) => ps.reduce((s, q) => s + q[k], 0) / ps.length);
  // Each convex part's centre in the view: the object is one (every face of body 0); each bar
  // of the hand is a box, six faces in a row of its body (a finger's two links share a body).
  const partOf = [], seen6 = new Map(), centres = new Map();
  for (const f of o.faces) {
    const k = seen6.get(f.body) || 0;
    seen6.set(f.body, k + 1);
    const part = f.body === 0 ? "0" : `${f.body}:${Math.floor(k / 6)}`;
    partOf.push(part);
    centres.set(part, (centres.get(part) || []).concat(f.points.map(view)));
  }
  for (const [part, ps] of centres) centres.set(part, mean(ps));
  const tiles = [];
  for (const [face, f] of o.faces.entries()) {
    const v = f.points.map(view);
    const [a, b, e] = v;
    const u1 = sub(b, a), u2 = sub(e, a);
    let n = [u1[1] * u2[2] - u1[2] * u2[1], u1[2] * u2[0] - u1[0] * u2[2], u1[0] * u2[1] - u1[1] * u2[0]];
    const out = sub(mean(v), centres.get(partOf[face]));
    if (n[0] * out[0] + n[1] * out[1] + n[2] * out[2] < 0) n = n.map((x) => -x);
    // The eye looks along +z of the view: a face whose outward normal points along +z is
    // the far side of its body.
    if (n[2] >= 0) continue;
    const len = Math.hypot(...n) || 1;
    const light = 0.55 + 0.45 * Math.abs((0.3 * n[0] + 0.8 * n[1] - 0.5 * n[2]) / len);
    const [r, g, bl] = colour(f.body).map((x) => Math.round(x * light));
    const fill = `rgb(${r},${g},${bl})`;
    const cls = f.body === 0 ? "object" : "hand";
    if (v.length !== 4) {
      tiles.push({ v, depth: mean(v)[2], fill, cls, face, body: f.body, edge: true });
      continue;
    }
    // A quad's tiles: bilinear in its corners, `ni` x `nj` of them.
    const size = (p, q) => Math.hypot(...sub(f.points[p], f.points[q]));
    const ni = Math.max(1, Math.ceil(size(0, 1) / TILE)), nj = Math.max(1, Math.ceil(size(1, 2) / TILE));
    const at = (s, t) => [0, 1, 2].map((k) =>
      (1 - s) * (1 - t) * v[0][k] + s * (1 - t) * v[1][k] + s * t * v[2][k] + (1 - s) * t * v[3][k]);
    for (let i = 0; i < ni; i++) for (let j = 0; j < nj; j++) {
      const q = [at(i / ni, j / nj), at((i + 1) / ni, j / nj), at((i + 1) / ni, (j + 1) / nj), at(i / ni, (j + 1) / nj)];
      tiles.push({ v: q, depth: mean(q)[2], fill, cls, face, body: f.body, edge: false });
    }
  }
  tiles.sort((x, y) => y.depth - x.depth);
  for (const t of tiles) {
    // A tile is stroked in its own colour, so the seams between a face's tiles do not show.
    el("polygon", { points: t.v.map(p2).join(" "), fill: t.fill, stroke: t.edge ? "#1f2933" : t.fill,
      "stroke-width": t.edge ? 0.3 : 0.8, class: t.cls, "data-face": t.face, "data-body": t.body }, svg);
  }
  for (const t of o.tips) {
    const [cx, cy] = p2(view(t)).split(",");
    el("circle", { cx, cy, r: 2.5, fill: "#e63946" }, svg);
  }
}

function is3d() { return $("map").value.endsWith("3d"); }
function isApproach3d() { return $("map").value === "approach3d"; }

function triple(id) { return [0, 1, 2].map((k) => num(`${id}[${k}]`)); }

function object3dOfForm() {
  const e = num("d3.edge");
  return { shape: "box", size: [e, e, e], center: triple("d3.center"), orientation_deg: triple("d3.turn") };
}

function palm3dOfForm() {
  return { position: triple("d3.palm"), orientation_deg: triple("d3.palm_turn") };
}

function queryOfForm3d() {
  const q = {
    dimension: 3,
    desired: { moment: triple("d3.moment").map((m) => m * 1e-3) },
    object: object3dOfForm(),
    proof_spacing: Number($("d3.proof_spacing").value),
  };
  if (isApproach3d()) q.preshape = { distal_bend_deg: num("d3.distal_bend") };
  else q.palm = palm3dOfForm();
  return q;
}

/// The 3D scene the form describes: the five-finger hand at its built-in preshape at the
/// form's palm, or for the approach question, whose answer places the hand, the cube alone.
function sceneOfForm3d() {
  const hand = isApproach3d() ? null : { builtin: "five_finger", palm: palm3dOfForm() };
  return { dimension: 3, object: object3dOfForm(), hand };
}

async function showAnswer3d(a) {
  const v = a.validation;
  const t = $("answer-table");
  t.replaceChildren();
  const mN = (m) => m.map((x) => (1e3 * x).toFixed(4)).join(", ");
  if (a.palm) {
    row(t, [{ v: "wrist position (m)", th: true }, { v: a.palm.position.map((x) => x.toFixed(4)).join(", "), text: true }]);
    row(t, [{ v: "palm roll, pitch, yaw (deg)", th: true }, { v: a.palm.orientation_deg.map((x) => x.toFixed(2)).join(", "), text: true }]);
    row(t, [{ v: "aperture (m)", th: true }, { v: a.aperture.toFixed(4), text: true }]);
    t.lastChild.lastChild.id = "answer-aperture";
  }
  for (const f of a.fingers) {
    row(t, [{ v: `${f.name} (proximal, distal; deg)`, th: true }, { v: f.joints_deg.map((j) => j.toFixed(2)).join(", "), text: true }]);
  }
  const items = [
    ["simulated mean moment (mN m)", mN(v.mean_moment), "answer-moment"],
    ["miss: relative norm", (100 * v.miss.relative_norm).toFixed(1) + "%"],
    ["miss: angle", v.miss.angle_deg.toFixed(1) + " deg"],
    ["contact at (s)", fmt(v.contact_time_s)],
    ["end reason", v.end_reason],
    ["proven at", `${v.method}, ${v.spacing} m, CFL ${v.cfl} (searched at ${a.search.search_spacing} m)`],
    ["measured error of the mean moment at that cell", v.preset_error ? (100 * v.preset_error.mean_moment_rel_error).toFixed(1) + "%" +
      (v.preset_error.reference_uncertainty == null ? "" : ` (reference +- ${(100 * v.preset_error.reference_uncertainty).toFixed(1)}%)`) : "not measured"],
    ["refinement at the proof's cell", a.search.finer_steps === "reaim"
      ? "the search cell's steps re-aimed by the two cells' offset"
      : a.search.finer_steps === "newton" ? "Newton steps at that cell" : "none (proven at the search's cell)"],
    ["why the refinement stopped", a.search.stop_reason],
    ["simulations", String(a.search.simulator_calls)],
    ["model", `${a.model.name} (${a.model.version})`],
    ["outside the training ranges", a.extrapolated.length ? a.extrapolated.join(", ") : "no"],
  ];
  for (const [k, val, id] of items) {
    row(t, [{ v: k, th: true }, { v: val, text: true }]);
    if (id) t.lastChild.lastChild.id = id;
  }
  const c = $("candidates");
  c.replaceChildren();
  $("candidates-title").textContent = "Every simulation: its cell, moment and miss";
  row(c, ["source", "cell (m)", "mean moment (mN m)", "miss", "note"].map((h) => ({ v: h, th: true })));
  a.search.proofs.forEach((p, k) => {
    row(c, [{ v: p.source, text: true }, fmt(p.spacing), { v: p.mean_moment ? mN(p.mean_moment) : "—", text: true },
      p.miss ? (100 * p.miss.relative_norm).toFixed(1) + "%" : "—", { v: p.note || "", text: true }],
    k === a.search.chosen ? "chosen" : "");
  });
  $("proof-plot-title").hidden = true;
  $("proof-plot").style.display = "none";
  $("answer").hidden = false;
  $("scene-title").textContent = "The answer at its start";
  const o = await api("POST", "/v1/outline", v.scene);
  if (o.ok) drawAnyScene(o.json);
}

// ----- the query form -----

function num(id) { return Number($(id).value); }

function objectOfForm() {
  const shape = $("object.shape").value;
  const o = { shape, center: [num("object.center[0]"), num("object.center[1]")], angle_deg: num("object.angle_deg") };
  if (shape === "circle") o.radius = num("object.radius");
  else { o.width = num("object.width"); o.height = num("object.height"); }
  return o;
}

function queryOfForm() {
  const map = $("map").value;
  const q = { desired: { moment_z: num("desired.moment_z") }, object: objectOfForm() };
  if (map === "preshape") {
    q.palm = { position: [num("palm.position[0]"), num("palm.position[1]")], approach_deg: num("palm.approach_deg") };
  } else {
    q.preshape = { joints_deg: [0, 1, 2, 3].map((k) => num(`preshape.joints_deg[${k}]`)) };
  }
  if ($("preset").value) q.preset = $("preset").value;
  if ($("mode").value) q.mode = $("mode").value;
  if ($("correct_spacing").value) q.correct_spacing = Number($("correct_spacing").value);
  return q;
}

/// The scene the form describes, with the example's hand (the one the models were trained
/// for): for the preshape map at the example's joints, for the approach map at the palm below.
function sceneOfForm() {
  const s = JSON.parse(JSON.stringify(example));
  s.object = Object.assign({}, s.object || {}, objectOfForm());
  if (s.object.shape === "circle") { delete s.object.width; delete s.object.height; delete s.object.cells_per_face; }
  else { delete s.object.radius; delete s.object.cells; }
  if ($("map").value === "preshape") {
    s.hand.palm.position = [num("palm.position[0]"), num("palm.position[1]")];
    s.hand.palm.approach_deg = num("palm.approach_deg");
  } else {
    s.hand.joints_deg = [0, 1, 2, 3].map((k) => num(`preshape.joints_deg[${k}]`));
  }
  return s;
}

let drawTimer = null;
function redraw() {
  clearTimeout(drawTimer);
  drawTimer = setTimeout(async () => {
    const scope = $("view-ask");
    scope.querySelector('.error[data-for="scene"]').textContent = "";
    const r = await api("POST", "/v1/outline", is3d() ? sceneOfForm3d() : sceneOfForm());
    if (r.ok) drawAnyScene(r.json);
    else showProblem(scope, r.json, "scene");
  }, 150);
}

function showMap() {
  const three = is3d();
  const pre = $("map").value === "preshape";
  $("palm-fields").hidden = !pre;
  $("preshape-fields").hidden = pre || three;
  $("fields-3d").hidden = !three;
  $("d3-palm-fields").hidden = isApproach3d();
  $("d3-bend-field").hidden = !isApproach3d();
  $("view-turn").hidden = !three;
  for (const e of document.querySelectorAll(".two-d")) e.hidden = three;
  const circle = $("object.shape").value === "circle";
  for (const e of document.querySelectorAll(".rect")) e.hidden = circle;
  for (const e of document.querySelectorAll(".circ")) e.hidden = !circle;
  redraw();
}

function row(table, cells, cls) {
  const tr = document.createElement("tr");
  if (cls) tr.className = cls;
  for (const c of cells) {
    const td = document.createElement(c.th ? "th" : "td");
    td.textContent = c.v === undefined ? c : c.v;
    if (c.text || typeof c === "string") td.className = "text";
    tr.appendChild(td);
  }
  table.appendChild(tr);
}

async function ask(ev) {
  ev.preventDefault();
  const scope = $("view-ask");
  clearErrors(scope);
  $("answer").hidden = true;
  $("progress").hidden = false;
  const t0 = performance.now();
  const tick = setInterval(() => {
    $("progress-text").textContent = `proving the answer by simulation: ${((performance.now() - t0) / 1000).toFixed(0)} s`;
  }, 250);
  try {
    const map = $("map").value;
    if (is3d()) {
      const r = await api("POST", isApproach3d() ? "/v1/approach" : "/v1/preshape", queryOfForm3d());
      if (!r.ok) { showProblem(scope, r.json, "body"); return; }
      await showAnswer3d(r.json);
      return;
    }
    const r = await api("POST", `/v1/${map}`, queryOfForm());
    if (!r.ok) { showProblem(scope, r.json, "body"); return; }
    await showAnswer(map, r.json);
  } finally {
    clearInterval(tick);
    $("progress").hidden = true;
  }
}

async function showAnswer(map, a) {
  const v = a.validation;
  const t = $("answer-table");
  t.replaceChildren();
  const joints = a.joints_deg.map((j) => j.toFixed(2)).join(", ");
  row(t, [{ v: "joints (deg)", th: true }, { v: joints, text: true }]);
  if (map === "approach") {
    row(t, [{ v: "palm position (m)", th: true }, { v: a.palm.position.map((x) => x.toFixed(4)).join(", "), text: true }]);
    row(t, [{ v: "approach (deg)", th: true }, fmt(a.palm.approach_deg)]);
    row(t, [{ v: "aperture (m)", th: true }, fmt(a.aperture)]);
  }
  const items = [
    ["simulated " + v.quantity + " (N m/m)", fmt(v.moment_z), "answer-moment"],
    ["absolute error", fmt(v.abs_error)],
    ["relative error", v.rel_error === null ? "—" : (100 * v.rel_error).toFixed(1) + "%"],
    ["direction agrees", String(v.direction_agrees)],
    ["contact at (s)", fmt(v.contact_time_s)],
    ["end reason", v.end_reason],
    ["method and preset", `${v.method} ${v.preset}`],
    ["proven at", `${v.spacing} m, CFL ${v.cfl}` + (a.search.correction ? " (corrected by the finer cell)" : "")],
    ["measured error of the mean moment at that resolution", (100 * v.preset_error.mean_moment_rel_error).toFixed(1) + "%" +
      (v.preset_error.reference_uncertainty == null ? "" : ` (reference +- ${(100 * v.preset_error.reference_uncertainty).toFixed(1)}%)`)],
    ["measured against", v.preset_error.measured_against || v.preset_error.source],
    ["proof's wall time (s)", fmt(v.wall_time_s, 2)],
    ["model", `${a.model.name} (${a.model.version})`],
    ["outside the training ranges", a.extrapolated.length ? a.extrapolated.join(", ") : "no"],
  ];
  if (v.note) items.push(["note", v.note]);
  for (const [k, val, id] of items) {
    row(t, [{ v: k, th: true }, { v: val, text: true }]);
    if (id) t.lastChild.lastChild.id = id;
  }
  const c = $("candidates");
  c.replaceChildren();
  row(c, ["source", "predicted", "simulated", "abs. error", "note"].map((h) => ({ v: h, th: true })));
  a.search.candidates.forEach((cand, k) => {
    row(c, [{ v: String(cand.source), text: true }, fmt(cand.predicted_moment_z), fmt(cand.simulated_moment_z), fmt(cand.abs_error), { v: cand.note || "", text: true }],
      k === a.search.chosen ? "chosen" : "");
  });
  $("candidates-title").textContent = "Every candidate: predicted against simulated moment";
  $("proof-plot-title").hidden = false;
  $("proof-plot").style.display = "";
  $("answer").hidden = false;
  $("scene-title").textContent = "The answer at its start";
  const o = await api("POST", "/v1/outline", v.scene);
  if (o.ok) drawAnyScene(o.json);
  // The proof's moment over time: its scene simulated again gives the same run, digit for digit.
  const r = await api("POST", "/v1/simulate", v.scene);
  if (r.ok) {
    const s = r.json.series;
    const win = r.json.resolution.moment_window_s;
    linePlot($("proof-plot"), [{ x: s.t, y: s.moment_z, colour: "#1d4ed8", label: "moment on the object" }],
      "t (s)", "M_z (N m / m)", [s.t[s.t.length - 1] - win, s.t[s.t.length - 1]]);
  } else {
    showProblem($("view-ask"), r.json, "body");
  }
}

// ----- the simulate view -----

async function runScene() {
  const scope = $("view-simulate");
  clearErrors(scope);
  $("sim-result").hidden = true;
  let scene;
  try { scene = JSON.parse($("scene-json").value); } catch (e) {
    showProblem(scope, { field: "sim-scene", detail: "not JSON: " + e.message }, "sim-scene");
    return;
  }
  $("sim-progress").hidden = false;
  try {
    const r = await api("POST", "/v1/simulate?picture=speed", scene);
    if (!r.ok) { showProblem(scope, Object.assign({}, r.json, { field: "sim-scene." + (r.json.field || "") }), "sim-scene"); return; }
    const res = r.json;
    if (res.dimension === 3) { show3dResult(res); return; }
    const t = $("sim-table");
    t.replaceChildren();
    for (const [k, v] of [["end reason", res.end_reason], ["contact at (s)", fmt(res.contact_time_s)], ["mean moment (N m/m)", fmt(res.mean_moment_z)],
      ["end-window moment (N m/m)", fmt(res.moment_z)], ["steps", res.steps], ["stable", String(res.diagnostics.stable)],
      ["method", `${res.resolution.method} ${res.resolution.preset || ""} at ${res.resolution.spacing} m`],
      ["why this method", res.resolution.method_reason || ""], ["wall time (s)", fmt(res.wall_time_s, 2)]]) {
      row(t, [{ v: k, th: true }, { v: String(v), text: true }]);
    }
    const s = res.series;
    linePlot($("sim-plot"), [{ x: s.t, y: s.moment_z, colour: "#1d4ed8", label: "moment on the object" }], "t (s)", "M_z (N m / m)");
    barPlot($("cell-plot"), res.cell_moments, "M (N m / m)");
    if (res.picture_png) $("sim-picture").src = "data:image/png;base64," + res.picture_png;
    $("sim-result").hidden = false;
  } finally {
    $("sim-progress").hidden = true;
  }
}

/// A 3D run's result (contract section 3a): the moment vector and its cross-check, how far
/// the cell is from converged, a free object's motion, the moment over time and the face
/// cells' moments about the mean moment's largest axis.
function show3dResult(res) {
  const mN = (m) => m.map((x) => (1e3 * x).toPrecision(4)).join(", ");
  const t = $("sim-table");
  t.replaceChildren();
  const m = res.mean_moment;
  const axis = [0, 1, 2].reduce((a, k) => (Math.abs(m[k]) > Math.abs(m[a]) ? k : a), 0);
  const items = [
    ["end reason", res.end_reason],
    ["mean moment (mN m)", mN(m)],
    ["surface integral's (the cross-check; mN m)", mN(res.surface_mean_moment)],
    ["turning axis", res.tendency.rotation_axis ? res.tendency.rotation_axis.map((x) => x.toFixed(3)).join(", ") : "none"],
    ["steps", String(res.steps)],
    ["method", `${res.method} (${res.immersion}) at ${res.spacing} m, CFL ${res.cfl}, ${res.cells.join(" x ")} cells`],
    ["measured error of the mean moment at that cell", res.preset_error ? (100 * res.preset_error.mean_moment_rel_error).toFixed(1) + "%" : "not measured: " + res.error_note],
  ];
  const b = res.free_body;
  if (b) {
    items.push(["free object: turn since the start (axis x angle, deg)", b.rotation_vector_deg.map((x) => x.toExponential(3)).join(", ")]);
    items.push(["free object: moved (mm)", b.displacement.map((x) => (1e3 * x).toExponential(3)).join(", "), "sim-free-moved"]);
  }
  items.push(["wall time (s)", fmt(res.wall_time_s, 2)]);
  for (const [k, v, id] of items) {
    row(t, [{ v: k, th: true }, { v: String(v), text: true }]);
    if (id) t.lastChild.lastChild.id = id;
  }
  const x = res.history.map((h) => h.time_s);
  const colours = ["#b91c1c", "#15803d", "#1d4ed8"];
  linePlot($("sim-plot"), ["x", "y", "z"].map((name, k) => ({ x, y: res.history.map((h) => h.moment[k]), colour: colours[k], label: "M_" + name })), "t (s)", "M (N m)");
  barPlot($("cell-plot"), res.cell_moments.map((c) => c[axis]), `M_${"xyz"[axis]} (N m)`);
  if (res.picture_png) $("sim-picture").src = "data:image/png;base64," + res.picture_png;
  $("sim-result").hidden = false;
}

// ----- jobs and models -----

async function refreshJobs() {
  const scope = $("view-jobs");
  const j = await api("GET", "/v1/jobs");
  const jt = $("jobs");
  jt.replaceChildren();
  row(jt, ["id", "kind", "name", "state", "progress", ""].map((h) => ({ v: h, th: true })));
  for (const job of (j.json && j.json.jobs) || []) {
    const tr = document.createElement("tr");
    for (const v of [job.id, job.kind, job.params.name, job.state]) {
      const td = document.createElement("td"); td.textContent = v; tr.appendChild(td);
    }
    const td = document.createElement("td");
    const bar = document.createElement("progress");
    bar.max = Math.max(job.progress.total, 1); bar.value = job.progress.done;
    td.append(bar, ` ${job.progress.done} / ${job.progress.total}`);
    tr.appendChild(td);
    const act = document.createElement("td");
    if (job.state === "queued" || job.state === "running") {
      const b = document.createElement("button");
      b.textContent = "cancel";
      b.onclick = async () => {
        const r = await api("POST", `/v1/jobs/${job.id}/cancel`);
        if (!r.ok) showProblem(scope, Object.assign({}, r.json, { field: "jobs" }), "jobs");
        refreshJobs();
      };
      act.appendChild(b);
    }
    tr.appendChild(act);
    jt.appendChild(tr);
  }
  const m = await api("GET", "/v1/models");
  const mt = $("models");
  mt.replaceChildren();
  row(mt, ["name", "map", "dataset", "test RMSE", "active", ""].map((h) => ({ v: h, th: true })));
  for (const model of (m.json && m.json.models) || []) {
    const tr = document.createElement("tr");
    const rmse = model.test_metrics ? Object.entries(model.test_metrics.rmse).map(([k, v]) => `${k} ${fmt(v, 3)}`).join(", ") : "";
    for (const v of [model.name, model.map, model.dataset || "", rmse, model.active ? "active" : ""]) {
      const td = document.createElement("td"); td.textContent = v; td.className = "text"; tr.appendChild(td);
    }
    const act = document.createElement("td");
    if (!model.active && model.loadable) {
      const b = document.createElement("button");
      b.textContent = "activate";
      b.onclick = async () => {
        const r = await api("POST", `/v1/models/${model.name}/activate`);
        if (!r.ok) showProblem(scope, Object.assign({}, r.json, { field: "jobs" }), "jobs");
        refreshJobs();
      };
      act.appendChild(b);
    }
    tr.appendChild(act);
    mt.appendChild(tr);
  }
}

// ----- start -----

function show(view) {
  for (const b of document.querySelectorAll(".tab")) b.classList.toggle("active", b.dataset.view === view);
  for (const v of document.querySelectorAll(".view")) v.hidden = v.id !== "view-" + view;
  if (view === "jobs") refreshJobs();
}

async function start() {
  $("token").value = localStorage.getItem("preshape-token") || "";
  $("token").addEventListener("change", () => localStorage.setItem("preshape-token", $("token").value));
  for (const b of document.querySelectorAll(".tab")) b.addEventListener("click", () => show(b.dataset.view));
  const r = await api("GET", "/v1/example");
  example = r.json;
  $("scene-json").value = JSON.stringify(example, null, 2);
  $("example").addEventListener("change", () => { $("scene-json").value = JSON.stringify(example, null, 2); });
  $("scene-file").addEventListener("change", async (e) => {
    const f = e.target.files[0];
    if (f) $("scene-json").value = await f.text();
  });
  $("run-scene").addEventListener("click", runScene);
  for (const input of $("ask-form").querySelectorAll("input, select")) input.addEventListener("input", showMap);
  $("ask-form").addEventListener("submit", ask);
  $("view-yaw").addEventListener("input", () => { if (lastOutline) drawAnyScene(lastOutline); });
  setInterval(() => { if (!$("view-jobs").hidden) refreshJobs(); }, 2000);
  showMap();
}

start();

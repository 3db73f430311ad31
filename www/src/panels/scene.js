// The machine on its feet, drawn from named signals only (Δy, θ, e, F_floor):
// floor, a spring foot and a dashpot foot, the housing moved by the magnified
// Δy, the drum turning at the simulated angle with the clothes lump at e, and
// the static-equilibrium line with the free length above it (the static sag
// m_T g / k, magnified like Δy). When the drum turns too far between frames to
// be seen (a 60 Hz display aliases anything above ~20 rad/s), the lump's path
// since the last frame is drawn as a blur instead of a wagon-wheel illusion.
// Text is copied from small canvases drawn off the page (cached while it
// stays the same), so no font is set on this canvas per frame.
// What stays put (floor, the equilibrium and free-length lines, the fixed
// captions) is drawn once into a layer; each frame only the rectangles the
// moving parts covered last time are cleared and restored from its bands, and the moving parts
// (feet, housing, drum, Δy arrow, changing text) are drawn over it. A frame
// whose picture would not change (paused, nothing new) draws nothing.

import { Layer, deviceRect } from "../draw/canvas.js";
import { textSize, stampLabel, labelWidth, TextSlot } from "../draw/label.js";
import { fmt, mm, whole } from "../numbers.js";
import { canvasDom, setText } from "../dom.js";

const MACHINE_HEIGHT = 0.85; // m, housing of a domestic front-loader
const DRUM_VIEW_RADIUS = 0.3; // m, the drawn drum's radius in model units

/** Per surface: the text slots, the static layer and its boxes, and what the last frame drew. */
const states = new WeakMap();
const housings = new WeakMap(); // surface → where its housing was last drawn

/**
 * Where drawScene last drew the housing on surface `s`, CSS px, with what
 * maps it to metres (for dragging it, drag.js): Δy = (eqY − bottom) /
 * (pxPerM × magnification) while |eqY − bottom| ≤ limit (beyond, it is drawn clipped).
 * @param {import("../draw/canvas.js").Surface} s
 * @returns {{left: number, top: number, width: number, height: number, eqY: number, pxPerM: number, magnification: number, limit: number} | null}
 */
export function housingOf(s) {
  return housings.get(s) ?? null;
}

/**
 * @param {import("../draw/canvas.js").Surface} s
 * @param {Record<string, string>} c colours
 * @param {{dy: number, magnification: number, theta: number, dTheta: number, eccentricity: number,
 *   floorForce: number, time: number, timeScale: number, sag: number, equilibrium: number,
 *   mayFly?: boolean, clearance?: number, newText?: boolean}} st
 *   sag m_T g / k and equilibrium y_eq = y0 − sag, m; with feet that may leave the floor
 *   (floorContact "unilateral"), clearance is the feet's height above the floor, m (0 on it);
 *   newText: a readout tick, when the clock's "t = …" may change (else it stays until the next)
 * @returns {{text: string, x: number, y: number, w: number, h: number}[]} label boxes, CSS px
 */
export function drawScene(s, c, st) {
  const { ctx, width: w, height: h } = s;
  if (!(w > 0 && h > 0)) return [];
  const size = textSize(w);
  const floorY = h * 0.9;
  const feetRest = h * 0.13;
  const bodyH = h * 0.6;
  const bodyW = Math.min(bodyH / 1.4, w * 0.62);
  const cx = w * 0.5;
  const pxPerM = bodyH / MACHINE_HEIGHT;
  let dyPx = st.dy * st.magnification * pxPerM;
  const limit = feetRest * 0.85;
  const clipped = Math.abs(dyPx) > limit;
  if (clipped) dyPx = Math.sign(dyPx) * limit;
  const bottom = floorY - feetRest - dyPx;
  const top = bottom - bodyH;
  const left = cx - bodyW / 2;
  const hop = st.floorForce < 0;
  // In flight the feet hang at their free length under the housing, as far
  // above the floor as the clearance, magnified like Δy.
  const lift = st.mayFly ? Math.max(0, st.clearance ?? 0) * st.magnification * pxPerM : 0;
  const footY = Math.max(floorY - lift, bottom + 8);
  const eqY = floorY - feetRest;
  const footL = left + bodyW * 0.2;
  const footR = left + bodyW * 0.8;
  // The static sag at the same magnification as Δy: where the housing's
  // bottom would be on unloaded springs (free length y0).
  let sagPx = Math.max(0, st.sag) * st.magnification * pxPerM;
  const sagLimit = h * 0.2;
  const sagClipped = sagPx > sagLimit;
  if (sagClipped) sagPx = sagLimit;
  const freeY = eqY - sagPx;

  let state = states.get(s);
  if (!state) states.set(s, (state = { slots: [new TextSlot(), new TextSlot(), new TextSlot(), new TextSlot()], layer: new Layer(), boxes: [], bands: [], rects: [], frame: "" }));
  const timeText = st.timeScale === 1 ? "real time" : `slow motion ×${st.timeScale}`;
  const eqText = h >= 220 ? `y_eq = ${fmt(st.equilibrium * 1000, 4)} mm, sag m_T g/k = ${fmt(st.sag * 1000, 2)} mm${sagClipped ? " (not to scale)" : ""}` : "";
  const magText = `motion magnified ×${st.magnification}`;
  const layer = state.layer;
  const fresh = layer.stale(s, `${c.fg},${c.grid},${c.muted},${size},${floorY},${eqY},${freeY},${left},${sagPx > 2}|${timeText}|${eqText}|${magText}`);
  if (fresh) {
    // Floor, the equilibrium and free-length lines, the fixed captions.
    const g = layer.ctx;
    const boxes = (state.boxes = []);
    const sl = (text, x, y, align, color) => boxes.push({ text, ...stampLabel(g, text, x, y, s.scale, { size, align, color }) });
    g.strokeStyle = c.fg;
    g.lineWidth = 2;
    line(g, 0, floorY, w, floorY);
    g.lineWidth = 1;
    g.strokeStyle = c.grid;
    g.beginPath();
    for (let x = -10; x < w; x += 12) {
      g.moveTo(x + 10, floorY + 1);
      g.lineTo(x, floorY + 11);
    }
    g.stroke();
    // Equilibrium: where the housing's bottom rests when Δy = 0, y_eq above the floor.
    g.setLineDash([5, 4]);
    g.strokeStyle = c.muted;
    line(g, 8, eqY, w - 8, eqY);
    // Free length: where the housing's bottom would be on unloaded springs,
    // a dashed mark beside the housing, with the sag between it and the line.
    if (sagPx > 2) {
      g.setLineDash([2, 3]);
      line(g, left - 30, freeY, left - 4, freeY);
      g.setLineDash([]);
      const bx = left - 17;
      line(g, bx, freeY, bx, eqY);
      line(g, bx - 3, freeY, bx + 3, freeY);
      if (h >= 220 && left - 34 - labelWidth(g, "free length", size) >= 4) sl("free length", left - 34, freeY + size * 0.35, "right", c.muted);
    }
    g.setLineDash([]);
    sl("equilibrium", 8, eqY + size * 1.2, "left", c.muted);
    sl(timeText, 8, size * 2.6, "left", c.muted);
    // Below the floor, where a small scene has no room for it.
    if (eqText) sl(eqText, 8, h - 5, "left", c.muted);
    sl(magText, w - 8, size * 1.3, "right", c.muted);
    // Where the layer has something (CSS px): floor and hatching, the dashed lines, the captions.
    const bands = [{ x: 0, y: floorY - 2, w, h: 15 }, { x: 0, y: eqY - 2, w, h: 4 }];
    if (sagPx > 2) bands.push({ x: left - 32, y: freeY - 3, w: 30, h: eqY - freeY + 6 });
    for (const b of boxes) bands.push({ x: b.x - 4, y: b.y - size * 0.3, w: b.w + 8, h: size * 1.9 });
    const dev = /** @type {{x0: number, y0: number, x1: number, y1: number}[]} */ (bands.map((b) => deviceRect(s, b)).filter(Boolean));
    // Overlapping bands become one (a pixel copied twice would darken its anti-aliased edge).
    for (let i = 0; i < dev.length; i++) {
      for (let j = i + 1; j < dev.length; j++) {
        const a = dev[i];
        const b = dev[j];
        if (a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1) {
          dev[i] = { x0: Math.min(a.x0, b.x0), y0: Math.min(a.y0, b.y0), x1: Math.max(a.x1, b.x1), y1: Math.max(a.y1, b.y1) };
          dev.splice(j, 1);
          j = i; // compare the grown band with all the others again
        }
      }
    }
    state.bands = dev;
  }
  // Where the feet are, for descriptions and tests, and the housing, for dragging it (CSS px).
  s.feet = { floorY, footY, xs: [footL, footR], half: Math.min(12, bodyW * 0.08) };
  housings.set(s, { left, top, width: bodyW, height: bodyH, eqY, pxPerM, magnification: st.magnification, limit });
  const slots = state.slots;
  // The clock changes with the readouts (four times a second while the run
  // plays): a number new every frame cannot be read, and its corner would
  // join the housing in the area repainted each frame.
  if (st.newText !== false || fresh || state.timeNow === undefined) state.timeNow = `t = ${st.time.toFixed(2)} s`;
  const timeNow = state.timeNow;
  const frame = `${layer.key}|${c["machine-edge"]},${c.machine},${c.drum},${c.clothes},${c.accent},${c.warn},${c.fg}|${dyPx},${st.theta},${st.dTheta},${st.eccentricity},${hop},${lift},${footY},${timeNow},${st.clearance},${clipped},${!!st.mayFly}`;
  if (!fresh && frame === state.frame) return state.last;
  state.frame = frame;
  // The clock's text is painted again only when it changes (or what moves
  // below was restored over it), so between readouts its corner is not part
  // of the area this frame writes.
  const meets = (a, b) => a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
  const clockAgain = fresh || timeNow !== state.timeShown || (state.timeRect && state.rects.some((r) => meets(r, state.timeRect)));
  const restoreRects = !fresh && clockAgain && state.timeRect ? [...state.rects, state.timeRect] : state.rects;
  // Back to the static picture: all of it on a new layer, else where the moving parts were.
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  if (fresh) {
    ctx.clearRect(0, 0, s.canvas.width, s.canvas.height);
    ctx.drawImage(layer.canvas, 0, 0);
  } else {
    // Cleared, and only the layer's bands with something in them copied
    // back (copying is what costs, by area, in Firefox and WebKit).
    for (const r of restoreRects) {
      const d = deviceRect(s, r);
      if (!d) continue;
      const { x0, y0, x1, y1 } = d;
      ctx.clearRect(x0, y0, x1 - x0, y1 - y0);
      for (const b of state.bands) {
        const bx0 = Math.max(x0, b.x0);
        const by0 = Math.max(y0, b.y0);
        const bx1 = Math.min(x1, b.x1);
        const by1 = Math.min(y1, b.y1);
        if (bx1 > bx0 && by1 > by0) ctx.drawImage(layer.canvas, bx0, by0, bx1 - bx0, by1 - by0, bx0, by0, bx1 - bx0, by1 - by0);
      }
    }
  }
  s.reset();
  /** @type {{text: string, x: number, y: number, w: number, h: number}[]} */
  const boxes = [...state.boxes];
  const ax = left + bodyW + Math.min(18, w * 0.04);
  // What the moving parts below can cover (CSS px): the housing from its top
  // to the floor, the feet, the Δy arrow; the text slots add their own.
  const rects = [{ x: Math.min(left, footL - 12) - 4, y: top - 4, w: Math.max(left + bodyW, ax + 5) - Math.min(left, footL - 12) + 8, h: Math.max(floorY, footY) - top + 8 }];

  // Feet: a spring on the left, a dashpot on the right.
  ctx.strokeStyle = hop ? c.warn : c["machine-edge"];
  ctx.lineWidth = 2;
  ctx.lineJoin = "round";
  spring(ctx, footL, footY, bottom, Math.min(12, bodyW * 0.08));
  dashpot(ctx, footR, footY, bottom, Math.min(11, bodyW * 0.075), feetRest);
  if (st.mayFly) {
    // Foot pads, so a lifted foot reads as a foot.
    for (const x of [footL, footR]) line(ctx, x - 7, footY, x + 7, footY);
  }
  // Housing.
  ctx.fillStyle = c.machine;
  ctx.strokeStyle = c["machine-edge"];
  ctx.lineWidth = 2;
  roundRect(ctx, left, top, bodyW, bodyH, 8);
  ctx.fill();
  ctx.stroke();
  ctx.lineWidth = 1;
  line(ctx, left, top + bodyH * 0.14, left + bodyW, top + bodyH * 0.14);
  ctx.beginPath();
  ctx.arc(left + bodyW * 0.8, top + bodyH * 0.07, bodyH * 0.03, 0, 2 * Math.PI);
  ctx.stroke();

  // Drum behind the door, turning at θ (counter-clockwise positive, y up).
  const dcx = cx;
  const dcy = top + bodyH * 0.56;
  const R = Math.min(bodyW * 0.36, bodyH * 0.3);
  ctx.lineWidth = 3;
  ctx.beginPath();
  ctx.arc(dcx, dcy, R * 1.12, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.fillStyle = c.drum;
  ctx.beginPath();
  ctx.arc(dcx, dcy, R, 0, 2 * Math.PI);
  ctx.fill();
  const fast = Math.abs(st.dTheta) > 0.35;
  ctx.globalAlpha = fast ? Math.max(0.15, 0.35 / Math.abs(st.dTheta)) : 1;
  ctx.strokeStyle = c["machine-edge"];
  ctx.lineWidth = 2;
  ctx.beginPath();
  for (let k = 0; k < 3; k++) {
    const a = st.theta + (k * 2 * Math.PI) / 3;
    ctx.moveTo(dcx + 0.25 * R * Math.cos(a), dcy - 0.25 * R * Math.sin(a));
    ctx.lineTo(dcx + R * Math.cos(a), dcy - R * Math.sin(a));
  }
  ctx.stroke();
  ctx.globalAlpha = 1;
  // Clothes lump at radius e.
  const re = Math.min(st.eccentricity / DRUM_VIEW_RADIUS, 0.92) * R;
  const lump = Math.max(4, R * 0.16);
  if (fast && re > 0) {
    ctx.globalAlpha = 0.35;
    ctx.strokeStyle = c.clothes;
    ctx.lineWidth = lump * 1.6;
    ctx.lineCap = "round";
    ctx.beginPath();
    if (Math.abs(st.dTheta) >= 2 * Math.PI) ctx.arc(dcx, dcy, re, 0, 2 * Math.PI);
    else {
      const a1 = -st.theta;
      const a0 = -(st.theta - st.dTheta);
      ctx.arc(dcx, dcy, re, Math.min(a0, a1), Math.max(a0, a1));
    }
    ctx.stroke();
    ctx.lineCap = "butt";
    ctx.globalAlpha = 1;
  }
  ctx.fillStyle = c.clothes;
  ctx.beginPath();
  ctx.arc(dcx + re * Math.cos(st.theta), dcy - re * Math.sin(st.theta), lump, 0, 2 * Math.PI);
  ctx.fill();
  ctx.fillStyle = c["machine-edge"];
  ctx.beginPath();
  ctx.arc(dcx, dcy, 3, 0, 2 * Math.PI);
  ctx.fill();

  // Δy arrow from the equilibrium line to the housing's bottom.
  if (Math.abs(dyPx) > 3) {
    ctx.strokeStyle = c.accent;
    ctx.fillStyle = c.accent;
    ctx.lineWidth = 2;
    line(ctx, ax, eqY, ax, bottom);
    const dir = Math.sign(eqY - bottom);
    ctx.beginPath();
    ctx.moveTo(ax, bottom);
    ctx.lineTo(ax - 4, bottom + dir * 6);
    ctx.lineTo(ax + 4, bottom + dir * 6);
    ctx.fill();
  }
  // Text that moves or changes, copied from small canvases off the page
  // (setting a font on this canvas would make the page recompute its style).
  const put = (i, text, x, y, align, color, weight = "") => {
    boxes.push({ text, ...slots[i].draw(ctx, text, x, y, s.scale, { size, align, color, weight }) });
    rects.push(slots[i].drawn);
  };
  // The Δy label beside the arrow, on the housing's side of the dashed line, never on it.
  put(0, "Δy", ax + 7, dyPx >= 0 ? Math.min(eqY - size * 0.45, (eqY + bottom) / 2 + size * 0.35) : Math.max(eqY + size * 1.2, (eqY + bottom) / 2 + size * 0.35), "left", c.accent);
  if (clockAgain) {
    state.timeBox = { text: timeNow, ...slots[1].draw(ctx, timeNow, 8, size * 1.3, s.scale, { size, align: "left", color: c.fg, weight: "" }) };
    state.timeRect = slots[1].drawn;
    state.timeShown = timeNow;
  }
  boxes.push(state.timeBox);
  if (clipped) put(2, "(clipped)", w - 8, size * 2.6, "right", c.muted);
  if (hop) put(3, "F_floor < 0: the machine would hop", w / 2, size * 3.9, "center", c.warn, "600");
  else if (lift > 0) put(3, `in the air: ${fmt((st.clearance ?? 0) * 1000, 2)} mm above the floor`, w / 2, size * 3.9, "center", c.warn, "600");
  state.rects = rects;
  state.last = boxes;
  return boxes;
}

function line(ctx, x0, y0, x1, y1) {
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.stroke();
}

function roundRect(ctx, x, y, w, h, r) {
  ctx.beginPath();
  ctx.moveTo(x + r, y);
  ctx.arcTo(x + w, y, x + w, y + h, r);
  ctx.arcTo(x + w, y + h, x, y + h, r);
  ctx.arcTo(x, y + h, x, y, r);
  ctx.arcTo(x, y, x + w, y, r);
  ctx.closePath();
}

/** A zig-zag spring from the floor (y0) up to the housing (y1). */
function spring(ctx, x, y0, y1, half) {
  const len = y0 - y1;
  const end = Math.min(6, len * 0.15);
  const coils = 6;
  ctx.beginPath();
  ctx.moveTo(x, y0);
  ctx.lineTo(x, y0 - end);
  for (let i = 0; i < coils * 2; i++) {
    const y = y0 - end - ((i + 0.5) / (coils * 2)) * (len - 2 * end);
    ctx.lineTo(x + (i % 2 ? -half : half), y);
  }
  ctx.lineTo(x, y1 + end);
  ctx.lineTo(x, y1);
  ctx.stroke();
}

/** A dashpot: a cylinder on the floor and a piston rod from the housing. */
function dashpot(ctx, x, y0, y1, half, rest) {
  const cylTop = y0 - rest * 0.62;
  ctx.beginPath();
  ctx.moveTo(x, y0);
  ctx.lineTo(x, y0 - rest * 0.12);
  ctx.moveTo(x - half, cylTop);
  ctx.lineTo(x - half, y0 - rest * 0.12);
  ctx.lineTo(x + half, y0 - rest * 0.12);
  ctx.lineTo(x + half, cylTop);
  ctx.stroke();
  // The piston moves with the housing, inside the cylinder.
  const piston = Math.min(Math.max(y1 + rest * 0.55, cylTop + 3), y0 - rest * 0.16);
  ctx.beginPath();
  ctx.moveTo(x, y1);
  ctx.lineTo(x, piston);
  ctx.moveTo(x - half + 3, piston);
  ctx.lineTo(x + half - 3, piston);
  ctx.stroke();
}

/**
 * The scene panel (src/panels/index.js has the interface): the machine,
 * drawn each frame from the state; the housing can be dragged (tools/drag.js).
 * @param {any} host the element @param {HTMLElement} box @param {string} id
 */
export function make(host, box, id) {
  const [canvas, words] = canvasDom(id, "scene", "Animated washing machine on its feet");
  box.append(canvas, words);
  const surface = host.surfaceFor(canvas);
  // One record of what is drawn, filled each frame (nothing allocated per frame).
  const st = { dy: 0, magnification: 1, theta: 0, dTheta: 0, eccentricity: 0, floorForce: 0, time: 0, timeScale: 1, sag: 0, equilibrium: 0, mayFly: false, clearance: 0, newText: true };
  return {
    name: "scene",
    surface,
    plot: null,
    /** Where the housing was last drawn, with its scale (for dragging it, tools/drag.js). */
    housing: () => housingOf(surface),
    /** @param {import("./index.js").Frame} f */
    draw(f) {
      const { sim, p, d } = f;
      st.dy = host.drag?.held ?? sim.displacement;
      st.magnification = host.magnification;
      st.theta = sim.drumAngle;
      st.dTheta = host.dTheta;
      st.eccentricity = p.eccentricity;
      st.floorForce = sim.floorForce;
      st.time = sim.time;
      st.timeScale = host.timeScale;
      st.sag = (d.totalMass * p.gravity) / p.stiffness;
      st.equilibrium = d.equilibrium;
      st.mayFly = p.floorContact === "unilateral";
      st.clearance = sim.clearance;
      st.newText = f.tick.readouts;
      host.sceneBoxes = drawScene(surface, f.colors, st);
    },
    /** @param {import("./index.js").Words} s */
    describe(s) {
      const moving = Number.isFinite(s.measured) ? s.measured : s.amplitude;
      setText(
        words,
        `The housing moves up and down about ±${mm(moving)} (drawn ×${fmt(s.magnification)}); the drum turns at ${fmt(s.sim.drumSpeedNow)} rad/s; the floor force is ${whole(s.sim.floorForce)} N now${s.hop ? ", and the machine would hop" : ""}.`,
      );
    },
  };
}

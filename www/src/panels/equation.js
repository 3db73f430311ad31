// The equation panel: the model's equation of motion, the static equilibrium
// and the steady solution, typeset in MathML Core (every engine draws it; no
// library), with the present parameters substituted on request so a student
// can check a homework answer line by line:
//
//   m_T Δÿ + c Δẏ + k Δy = m_c e (θ̇² sin θ − θ̈ cos θ)
//   y_eq = y0 − m_T g / k
//   Δy → X sin(ωt − φ),  X = m_c e ω² / √((k − m_T ω²)² + (cω)²),  φ = atan2(cω, k − m_T ω²)
//
// The numbers come from the simulation (`params()`, `derived()`), in SI
// units, and change only when a parameter does: nothing here runs per frame.
// Built with createElementNS, never from markup strings (see dom.js).

import { h } from "../dom.js";
import { fmt } from "../numbers.js";

const NS = "http://www.w3.org/1998/Math/MathML";

/** A MathML element; strings become text. @param {string} tag @param {Record<string, string>} attrs */
function m(tag, attrs = {}, ...children) {
  const el = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  for (const c of children.flat()) if (c !== null && c !== undefined) el.append(typeof c === "string" ? c : c);
  return el;
}

const mi = (s, upright = false) => m("mi", upright ? { mathvariant: "normal" } : {}, s);
const mo = (s) => m("mo", {}, s);
const mtext = (s) => m("mtext", {}, s);
const sub = (base, s) => m("msub", {}, typeof base === "string" ? mi(base) : base, mi(s, true));
const dot = (base, accent) => m("mover", { accent: "true" }, base, mo(accent));
const dy = (accent) => m("mrow", {}, mi("Δ", true), accent ? dot(mi("y"), accent) : mi("y"));
const thetaDot = (accent) => dot(mi("θ"), accent);
const fn = (name, arg) => m("mrow", {}, mi(name), mo("\u2061"), arg);
const paren = (...inner) => m("mrow", {}, mo("("), ...inner, mo(")"));

/**
 * A number as MathML: significant digits as the readouts show them, and
 * a × 10ⁿ for very large or small ones (as an msup, not superscript glyphs).
 */
function mn(v, digits = 4) {
  const text = fmt(v, digits);
  const sci = /^(−?-?[\d.]+) × 10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)$/.exec(text);
  if (!sci) return m("mn", {}, text.replace(/^-/, "−"));
  const exp = [...sci[2]].map((c) => "⁻⁰¹²³⁴⁵⁶⁷⁸⁹".indexOf(c)).map((i) => (i === 0 ? "−" : String(i - 1))).join("");
  return m("mrow", {}, m("mn", {}, sci[1].replace(/^-/, "−")), mo("×"), m("msup", {}, m("mn", {}, "10"), m("mn", {}, exp)));
}

/**
 * One equation as a line that may wrap: each segment (a list of MathML
 * nodes) is a math element of its own, and a narrow panel breaks the line
 * between them (MathML Core has no line breaking), with the continuation
 * indented. The first segment holds the left side and its first right side;
 * the next ones start with their own "=" (or follow a ",").
 * @param {...Node[]} segments
 */
function line(...segments) {
  return h(
    "div",
    { class: "eq-line" },
    ...segments.map((seg) => m("math", { displaystyle: "true" }, m("mrow", {}, ...seg))),
  );
}

export class EquationPanel {
  constructor() {
    this.numbers = false;
    this.button = h("button", { type: "button", class: "eq-toggle", "aria-pressed": "false" }, "Show the numbers");
    // Focusable: on a narrow screen its lines scroll sideways, by keyboard too.
    this.body = h("div", { class: "eq-body", tabindex: "0", role: "group", "aria-label": "Equations" });
    this.el = h("div", { class: "eq", role: "group", "aria-label": "The equation of motion and its solution" }, this.button, this.body);
    /** The values last typeset, to re-typeset on toggle. @type {{ p: Record<string, any>, d: Record<string, number> } | null} */
    this.last = null;
    this.button.addEventListener("click", () => {
      this.numbers = !this.numbers;
      this.button.setAttribute("aria-pressed", String(this.numbers));
      if (this.last) this.update(this.last.p, this.last.d);
    });
  }

  /**
   * Re-typesets for parameters `p` and derived values `d` (call on every
   * parameter change).
   * @param {Record<string, any>} p parameters (numbers, and the word floorContact) @param {Record<string, number>} d
   */
  update(p, d) {
    this.last = { p, d };
    const n = this.numbers;
    const mT = d.totalMass;
    const mce = p.clothesMass * p.eccentricity;
    const w = p.drumSpeed;
    const lhs = n
      ? [mn(mT), dy("¨"), mo("+"), mn(p.damping), dy("˙"), mo("+"), mn(p.stiffness), dy()]
      : [sub("m", "T"), dy("¨"), mo("+"), mi("c"), dy("˙"), mo("+"), mi("k"), dy()];
    const forcing = paren(m("msup", {}, thetaDot("˙"), m("mn", {}, "2")), fn("sin", mi("θ")), mo("−"), thetaDot("¨"), fn("cos", mi("θ")));
    const rhs = n ? [mn(mce), mo("·"), forcing] : [sub("m", "c"), mi("e"), forcing];
    const motion = line(lhs, [mo("="), ...rhs]);

    const sag = mT * p.gravity / p.stiffness;
    const eq = n
      ? line(
          [sub("y", "eq"), mo("="), mn(p.freeLength), mo("−"), m("mfrac", {}, m("mrow", {}, mn(mT), mo("·"), mn(p.gravity)), mn(p.stiffness))],
          [mo("="), mn(p.freeLength), mo("−"), mn(sag)],
          [mo("="), mn(d.equilibrium), mtext("\u00a0m")],
        )
      : line([sub("y", "eq"), mo("="), m("msub", {}, mi("y"), m("mn", {}, "0")), mo("−"), m("mfrac", {}, m("mrow", {}, sub("m", "T"), mi("g")), mi("k"))]);

    const stiff = () => n ? m("mrow", {}, mn(p.stiffness), mo("−"), mn(mT), mo("·"), m("msup", {}, mn(w), m("mn", {}, "2"))) : m("mrow", {}, mi("k"), mo("−"), sub("m", "T"), m("msup", {}, mi("ω"), m("mn", {}, "2")));
    const cw = () => n ? m("mrow", {}, mn(p.damping), mo("·"), mn(w)) : m("mrow", {}, mi("c"), mi("ω"));
    const top = n ? m("mrow", {}, mn(mce), mo("·"), m("msup", {}, mn(w), m("mn", {}, "2"))) : m("mrow", {}, sub("m", "c"), mi("e"), m("msup", {}, mi("ω"), m("mn", {}, "2")));
    const x = d.steadyAmplitude;
    const xValue = x === Infinity ? [mo("→"), mi("∞", true), mtext("\u2003(no steady motion: Δy grows ∝ t)")] : [mo("="), mn(x * 1000), mtext("\u00a0mm")];
    const amp = line(
      [mi("X"), mo("="), m("mfrac", {}, top, m("msqrt", {}, m("msup", {}, paren(stiff()), m("mn", {}, "2")), mo("+"), m("msup", {}, paren(cw()), m("mn", {}, "2"))))],
      ...(n ? [xValue] : []),
    );
    const phase = line([mi("φ"), mo("="), fn("atan2", paren(cw(), mo(","), stiff()))], ...(n ? [[mo("="), mn((d.phase * 180) / Math.PI), mtext("°")]] : []));
    const wave = [dy(), mo("→"), mi("X"), fn("sin", paren(mi("ω"), mi("t"), mo("−"), mi("φ")))];
    const steady = n ? line([...wave, mo(",")], [mi("ω"), mo("="), mn(w), mtext("\u00a0rad/s")]) : line(wave);
    // With feet that may leave the floor: the motion with no floor force (R = 0).
    const flight = p.floorContact === "unilateral" && [
      h("p", { class: "eq-label" }, "While the feet are off the floor (the floor force R = 0):"),
      line(
        n ? [mn(mT), dot(mi("y"), "¨")] : [sub("m", "T"), dot(mi("y"), "¨")],
        [
          ...(n ? [mo("="), mo("−"), mn(mT * p.gravity), mo("+"), mn(mce), mo("·")] : [mo("="), mo("−"), sub("m", "T"), mi("g"), mo("+"), sub("m", "c"), mi("e")]),
          paren(m("msup", {}, thetaDot("˙"), m("mn", {}, "2")), fn("sin", mi("θ")), mo("−"), thetaDot("¨"), fn("cos", mi("θ"))),
        ],
      ),
    ];
    this.body.replaceChildren(
      h("p", { class: "eq-label" }, flight ? "While the feet press on the floor (Δy from static equilibrium):" : "Equation of motion (Δy from static equilibrium):"),
      motion,
      ...(flight || []),
      h("p", { class: "eq-label" }, "Static equilibrium:"),
      eq,
      h("p", { class: "eq-label" }, "Steady motion at constant drum speed ω:"),
      steady,
      amp,
      phase,
      ...(n ? [h("p", { class: "eq-units" }, "SI units: kg, N·s/m, N/m, kg·m, m, m/s², rad/s.")] : []),
    );
  }
}

/**
 * The equation panel (src/panels/index.js has the interface): MathML,
 * typeset again on every parameter change, nothing per frame. Loaded on demand.
 * @param {any} _host the element (setCurve is handed it) @param {HTMLElement} box @param {string} _id
 */
export function make(_host, box, _id) {
  const plot = new EquationPanel();
  box.append(plot.el);
  return {
    name: "equation",
    surface: null,
    plot,
    draw() {},
    setCurve: (host) => plot.update(host.current, host.derived),
  };
}

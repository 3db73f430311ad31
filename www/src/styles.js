// The widget's stylesheet, scoped to its shadow root so it neither leaks into
// nor inherits from the textbook page (beyond font and colour scheme). Layout
// follows the widget's own width (container queries), not the viewport, so a
// narrow textbook column gets the stacked phone layout.
//
// It reaches the shadow root as a constructable stylesheet
// (`adoptedStyleSheets`), never as a <style> element, so a page whose policy
// is `style-src 'self'` styles it too. The sheets are made once and shared by
// every widget on the page.
/**
 * The full layout's areas for each choice of the optional panels: under the
 * scene, chart, response and buttons, a row for the equation and the energy
 * (side by side when both are shown), a row for the transmissibility and
 * phase plots (the same), then the controls. Every row is one a panel fills:
 * a panel without an area of its own would be placed in the first empty one
 * (the error row at the top).
 */
const FULL_AREAS = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]
  .filter((bits) => bits)
  .map((bits) => {
    const has = ["equation", "energy", "transmissibility", "phase"].filter((_, i) => bits & (1 << i));
    const pair = (a, b) => (has.includes(a) && has.includes(b) ? `"${a} ${b}"` : has.includes(a) ? `"${a} ${a}"` : has.includes(b) ? `"${b} ${b}"` : "");
    const rows = ['"error error"', '"scene chart"', '"response transport"', pair("equation", "energy"), pair("transmissibility", "phase"), '"controls controls"'];
    const classes = ["equation", "energy", "transmissibility", "phase"].map((p) => (has.includes(p) ? `.has-${p}` : `:not(.has-${p})`)).join("");
    return `  .wms.full${classes} { grid-template-areas: ${rows.filter(Boolean).join(" ")}; }`;
  })
  .join("\n");

export const CSS = `
:host {
  --wms-bg: #ffffff;
  --wms-panel: #f5f6f8;
  --wms-fg: #1d2330;
  --wms-muted: #5b6475;
  --wms-grid: #d9dde5;
  --wms-accent: #1f6feb;
  --wms-accent-2: #c2410c;
  --wms-compare: #7c3aed;
  --wms-ok: #15803d;
  --wms-warn: #b91c1c;
  --wms-machine: #e8ebf0;
  --wms-machine-edge: #6b7280;
  --wms-drum: #cbd5e1;
  --wms-clothes: #c2410c;
  --wms-focus: #1f6feb;
  --wms-on-accent: #ffffff;
  display: block;
  container-type: inline-size;
  /*
   * The container's inline-size containment sizes the element as if it were
   * empty wherever its width comes from its content: a centred flex row or
   * column, a centred grid, a table cell, a float, an inline-block figure
   * (Bootstrap's .figure). There it was 2 px wide. This gives it 720 px of
   * content to size by; max-width keeps it inside the room there is, and
   * in a plain block it still fills the column. 718 px and the 1 px border
   * make 720, and max-width leaves room for the border (the box stays
   * content-box, as a page's own box-sizing on the element may make it).
   * min-width: 0 lets a grid track shrink below 720 px; 100vw bounds it
   * where the room is itself sized by the content (a table cell, an
   * inline-block), which 100% cannot (100vw counts a classic scrollbar: 12 px
   * too wide there in desktop Firefox under 720 px).
   */
  contain-intrinsic-inline-size: 718px;
  min-width: 0;
  color: var(--wms-fg);
  background: var(--wms-bg);
  border: 1px solid var(--wms-grid);
  border-radius: 10px;
  max-width: min(100% - 2px, 100vw - 2px);
  /* clip, not hidden: hidden would make the host a scroll container, and the phone layout's sticky figures would stick to it instead of the page. */
  overflow: clip;
}
:host([hidden]), [hidden] { display: none !important; }
* { box-sizing: border-box; }
/*
 * Nothing the page sets reaches in: a rule such as
 * \`* { font-size: 24px; line-height: 2 }\` matches the host element itself
 * (and beats :host), and everything inherited from it would flow inside. So
 * the wrapper starts from initial values (\`all\` covers every inherited
 * property but direction and unicode-bidi, set here too): numbers, ticks and
 * charts read left to right on a dir="rtl" page as well.
 */
.wms {
  all: initial;
  direction: ltr;
  unicode-bidi: isolate;
  display: block;
  color: var(--wms-fg);
  font: 14px/1.4 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif;
  text-align: left;
  color-scheme: light;
}
.wms:not(.failed) { display: grid; gap: 10px; padding: 10px; grid-template-columns: 1fr; }
.panel { background: var(--wms-panel); border-radius: 8px; padding: 8px; min-width: 0; contain: content; }
.panel .heading { margin: 0 0 4px; font-size: 13px; font-weight: 600; color: var(--wms-muted); }
.panel[aria-busy="true"]::after { content: "Loading…"; position: absolute; top: 30px; left: 8px; font-size: 13px; color: var(--wms-muted); }
sub { font-size: 0.75em; line-height: 0; vertical-align: -0.25em; }
/* θ̇: the dot drawn above the letter (the combining mark is not shown by WebKit). */
.dot { position: relative; display: inline-block; }
.dot > [aria-hidden]::after {
  content: "" / ""; position: absolute; left: 50%; top: -0.08em; width: 0.16em; height: 0.16em;
  margin-left: -0.08em; border-radius: 50%; background: currentColor;
}
/* Figures side by side (one fills the width); the wrapper of scene and chart takes part in the grid only through them, except on a phone. */
.figs { display: contents; }
canvas { display: block; width: 100%; touch-action: manipulation; }
.scene canvas { aspect-ratio: 1 / 1; max-height: 380px; }
.chart canvas { aspect-ratio: 2 / 1; }
.response canvas { aspect-ratio: 2.2 / 1; }
.caption { font-size: 12px; color: var(--wms-muted); margin: 4px 0 0; }
.hop { color: var(--wms-warn); font-weight: 600; }
@container (max-width: 480px) {
  .chart canvas { aspect-ratio: 1.3 / 1; }
  .response canvas { aspect-ratio: 1.6 / 1; }
}
/*
 * Phone (issue 9, item 3): with sliders below them, the scene and the chart
 * stick to the top of the viewport, shorter, while the rest of the widget
 * scrolls under them, so a slider's effect stays in view as it moves.
 */
@container (max-width: 719.98px) {
  .wms.with-controls .figs {
    display: grid; gap: 6px; position: sticky; top: 0; z-index: 2;
    background: var(--wms-bg); margin: -10px -10px 0; padding: 6px 10px;
    box-shadow: 0 2px 4px -2px color-mix(in srgb, var(--wms-fg) 35%, transparent);
  }
  .wms.with-controls .figs .panel { padding: 4px 8px; }
  .wms.with-controls .scene canvas { aspect-ratio: 2.4 / 1; max-height: 24vh; }
  .wms.with-controls .chart canvas { aspect-ratio: 2 / 1; max-height: 28vh; }
  /* Under the figures: the buttons and the preset, the sliders, then the note, readouts and response. */
  .wms.with-controls .transport { display: contents; }
  .wms.with-controls .transport > * { background: var(--wms-panel); border-radius: 8px; padding: 8px; margin: 0; }
  .wms.with-controls .transport > .bar { order: 1; }
  .wms.with-controls .controls { order: 2; }
  .wms.with-controls .transport > .note, .wms.with-controls .transport > .readouts { order: 3; }
  .wms.with-controls .response { order: 4; }
}
@container (min-width: 720px) {
  .wms.full {
    grid-template-columns: minmax(260px, 2fr) 3fr;
    grid-template-areas: "error error" "scene chart" "response transport" "controls controls";
  }
  .wms.full .scene { grid-area: scene; }
  .wms.full .chart { grid-area: chart; }
  .wms.full .response { grid-area: response; }
  .wms.full .transport { grid-area: transport; }
  .wms.full .controls { grid-area: controls; }
  .wms.full .error { grid-area: error; }
${FULL_AREAS}
  .wms.full .equation { grid-area: equation; }
  .wms.full .energy { grid-area: energy; }
  .wms.full .ratio.transmissibility { grid-area: transmissibility; }
  .wms.full .ratio.phase { grid-area: phase; }
  .wms:not(.full) .equation, .wms:not(.full) .energy { grid-column: 1 / -1; }
  .wms:not(.full) { grid-template-columns: 1fr; }
  .wms:not(.full)[data-figs="2"], .wms:not(.full)[data-figs="3"] { grid-template-columns: 1fr 1fr; }
  .wms:not(.full).has-scene[data-figs="2"], .wms:not(.full).has-scene[data-figs="3"] { grid-template-columns: minmax(260px, 2fr) 3fr; }
  .wms:not(.full)[data-figs="3"] .response,
  .wms:not(.full) .controls, .wms:not(.full) .transport, .wms:not(.full) .mini, .wms:not(.full) .error { grid-column: 1 / -1; }
  .scene canvas { max-height: 340px; }
}
.transport { display: grid; gap: 8px; align-content: start; }
/* The equation panel (equation.js): MathML in a math font where the system has one; wide lines scroll. */
.equation math { font-family: math, "STIX Two Math", "Cambria Math", "Latin Modern Math", "DejaVu Math TeX Gyre", serif; font-size: 1.05em; }
.equation .eq { display: flex; flex-direction: column; }
.equation .eq-body { overflow-x: auto; padding: 2px 0; container-type: inline-size; }
/* A phone's column: smaller, so that a fraction with its numbers still fits. */
@container (max-width: 440px) { .equation .eq-line math { font-size: 0.85em; } }
/* An equation's segments wrap where the panel is narrow; continuations are indented. */
.equation .eq-line { display: flex; flex-wrap: wrap; align-items: baseline; column-gap: 0.3em; row-gap: 4px; margin: 4px 0; padding-left: 24px; }
.equation .eq-line > math:first-child { margin-left: -24px; }
.equation .eq-label, .equation .eq-units { margin: 8px 0 2px; font-size: 13px; color: var(--wms-muted); }
.equation .eq-toggle { align-self: flex-end; }
.energy canvas { aspect-ratio: 4.2 / 1; min-height: 210px; }
.ratio canvas { aspect-ratio: 2.2 / 1; max-height: 380px; }
@container (max-width: 480px) { .ratio canvas { aspect-ratio: 1.3 / 1; } }
@container (max-width: 480px) { .energy canvas { aspect-ratio: 1.4 / 1; } }
.bar { display: flex; flex-wrap: wrap; gap: 6px; align-items: center; }
button, select, input { font: inherit; color: inherit; }
button {
  border: 1px solid var(--wms-grid); background: var(--wms-bg); border-radius: 6px;
  padding: 4px 10px; min-height: 32px; cursor: pointer;
}
button.primary { background: var(--wms-accent); border-color: var(--wms-accent); color: var(--wms-on-accent); min-width: 76px; }
/* The play toggle's icon: its accessible name stays "Play" (the empty alternative text keeps the icon out of it). */
button[data-act="play"]::before { content: "▶" / ""; display: inline-block; min-width: 1em; margin-right: 0.4em; font-size: 0.85em; text-align: center; }
button[data-act="play"][aria-pressed="true"]::before { content: "❚❚" / ""; letter-spacing: -0.1em; }
button[data-act="play"][aria-pressed="true"] { box-shadow: inset 0 2px 3px rgb(0 0 0 / 35%); }
select { border: 1px solid var(--wms-grid); background: var(--wms-bg); border-radius: 6px; padding: 4px 6px; min-height: 32px; max-width: 100%; }
/* A width in % makes the menu compressible: its longest option no longer sets the widget's narrowest width (reflow at 320 px). */
.bar select { width: 100%; max-width: 20em; flex: 1 1 12em; }
:focus-visible { outline: 3px solid var(--wms-focus); outline-offset: 2px; }
.controls { display: grid; gap: 10px; }
.sliders { display: grid; gap: 6px 16px; grid-template-columns: 1fr; align-items: start; }
@container (min-width: 560px) { .sliders { grid-template-columns: 1fr 1fr; } }
@container (min-width: 960px) { .sliders { grid-template-columns: 1fr 1fr 1fr; } }
.field { display: grid; grid-template-columns: 1fr auto; gap: 0 8px; align-items: center; }
.field label { font-size: 13px; }
.field .extra { grid-column: 1 / -1; justify-self: end; font-size: 12px; color: var(--wms-muted); font-variant-numeric: tabular-nums; }
/* 24 px tall targets (WCAG 2.5.8); the track stays thin. */
input[type="range"] { height: 24px; margin: 0; }
.field input[type="range"] { grid-column: 1 / -1; width: 100%; accent-color: var(--wms-accent); }
.num { display: flex; gap: 4px; align-items: baseline; justify-content: end; }
.num input { width: 7.5em; min-height: 24px; padding: 2px 4px; border: 1px solid var(--wms-grid); border-radius: 4px; background: var(--wms-bg); text-align: right; }
.num input.short { width: 6em; }
.num span { font-size: 12px; color: var(--wms-muted); }
.num input[aria-invalid="true"] { border-color: var(--wms-warn); }
/* Narrow: the label above its boxes, and the boxes may wrap (nothing wider than the column at 320 px). */
@container (max-width: 340px) {
  .field { grid-template-columns: minmax(0, 1fr); }
  .num { justify-content: start; flex-wrap: wrap; }
  .num input.short { width: 5.5em; }
}
.field .msg { grid-column: 1 / -1; font-size: 12px; color: var(--wms-warn); min-height: 0; }
.readouts { display: grid; grid-template-columns: repeat(auto-fill, minmax(min(300px, 100%), 1fr)); gap: 2px 14px; margin: 0; }
/* Term and value on one line while they fit, else the value wraps below, right-aligned: nothing is clipped at 320 px (WCAG 1.4.10). */
.readouts div { display: flex; flex-wrap: wrap; justify-content: space-between; gap: 0 6px; border-bottom: 1px dotted var(--wms-grid); padding: 2px 0; }
.readouts dt { color: var(--wms-muted); white-space: nowrap; }
.readouts dd { margin: 0 0 0 auto; font-variant-numeric: tabular-nums; text-align: right; white-space: nowrap; max-width: 100%; }
/* The one long value (where the feet are, the hops, the landing speed) wraps: unbroken, it widened the whole grid past a 320 px widget while the machine was in the air. */
.readouts dd[data-out="flight"] { white-space: normal; }
.ts { font-size: 12px; color: var(--wms-muted); }
.pace { font-size: 12px; color: var(--wms-warn); flex: 1 1 100%; min-width: 0; white-space: normal; }
.mini .summary { font-size: 13px; font-variant-numeric: tabular-nums; color: var(--wms-muted); }
.mini .summary.hop { color: var(--wms-warn); font-weight: 600; }
.view { display: flex; flex-wrap: wrap; gap: 6px 16px; align-items: center; font-size: 13px; }
.view label { display: inline-flex; gap: 6px; align-items: center; min-height: 24px; }
.view input[type="checkbox"] { width: 18px; height: 18px; margin: 3px; }
.view input[type="range"] { width: 120px; accent-color: var(--wms-accent); }
.note { font-size: 13px; color: var(--wms-muted); margin: 0; }
.error { color: var(--wms-warn); font-weight: 600; padding: 12px; margin: 0; overflow-wrap: anywhere; }
.error p { margin: 0; }
.error ul { margin: 4px 0 0; padding-left: 1.2em; font-weight: 400; }
.sr { position: absolute; width: 1px; height: 1px; margin: -1px; overflow: hidden; clip-path: inset(50%); white-space: nowrap; }
@media (prefers-reduced-motion: reduce) { * { transition: none !important; } }
/* Printed: the figures only, each kept whole on one page, in the light
   palette (DARK is screen-only); the element draws a still for it (print.js). */
@media print {
  :host { break-inside: avoid; }
  .panel { break-inside: avoid; }
  [data-panel="controls"], [data-panel="mini"], .sr { display: none !important; }
  @container (min-width: 720px) {
    .wms.full { grid-template-areas: "error error" "scene chart" "response response"; }
  }
}
`;

/**
 * The dark palette (src/platform/theme.js decides when it applies). Screen only: a
 * printed page always gets the light one.
 */
export const DARK = `
@media screen {
  .wms { color-scheme: dark; }
  :host {
    --wms-bg: #161b22;
    --wms-panel: #1f2630;
    --wms-fg: #e6edf3;
    --wms-muted: #9aa4b2;
    --wms-grid: #363e4a;
    --wms-accent: #58a6ff;
    --wms-accent-2: #f0883e;
    --wms-compare: #a78bfa;
    --wms-ok: #3fb950;
    --wms-warn: #ff7b72;
    --wms-machine: #2b3440;
    --wms-machine-edge: #9aa4b2;
    --wms-drum: #475569;
    --wms-clothes: #f0883e;
    --wms-focus: #58a6ff;
    --wms-on-accent: #0d1117;
  }
}
`;

/** @type {CSSStyleSheet[] | null} */
let sheets = null;
/** The widget's stylesheets for a theme, constructed on first use. @param {string} [theme] "light" or "dark" */
export function styleSheets(theme = "light") {
  sheets ??= [CSS, DARK].map((text) => {
    const sheet = new CSSStyleSheet();
    sheet.replaceSync(text);
    return sheet;
  });
  return theme === "dark" ? sheets : sheets.slice(0, 1);
}

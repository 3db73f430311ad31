// Building DOM without HTML strings: no innerHTML, insertAdjacentHTML or
// DOMParser, so the widget runs under `require-trusted-types-for 'script'`
// and nothing a page or a link supplies can ever be parsed as markup.

/** @typedef {Node | string | number | boolean | null | undefined | any[]} Child a node, text, nothing, or a list of these */

/**
 * An element with attributes and children: `h("button", { "data-act": "play" }, "Play")`.
 * Attribute values are set with setAttribute (true sets an empty attribute,
 * false or null leaves it out); strings among the children become text nodes.
 * @param {string} tag
 * @param {Record<string, string | number | boolean | null | undefined>} [attrs]
 * @param {Child[]} children
 * @returns {HTMLElement}
 */
export function h(tag, attrs = {}, ...children) {
  const el = document.createElement(tag);
  for (const [name, v] of Object.entries(attrs)) {
    if (v === false || v === null || v === undefined) continue;
    el.setAttribute(name, v === true ? "" : String(v));
  }
  append(el, children);
  return el;
}

/** @param {Node} parent @param {Child[]} children */
function append(parent, children) {
  for (const c of children) {
    if (c === false || c === null || c === undefined) continue;
    if (Array.isArray(c)) append(parent, c);
    else parent.appendChild(typeof c === "object" ? c : document.createTextNode(String(c)));
  }
}


/**
 * Notation as markup: "m_T", "F_floor", "F_{0}" get a real <sub>; a letter
 * followed by U+0307 ("θ̇") gets a drawn dot (see dotted), which every
 * engine shows (WebKit drops the combining mark in HTML text).
 * Everything else stays text. Only for the widget's own labels: a value
 * someone typed is never passed through here.
 * @param {string} text @returns {Node[]}
 */
export function rich(text) {
  const out = [];
  const re = /_\{([^}]*)\}|_([\p{L}\p{Nd}]+)|(\p{L})\u0307/gu;
  let last = 0;
  for (const m of text.matchAll(re)) {
    if (m.index > last) out.push(document.createTextNode(text.slice(last, m.index)));
    if (m[3]) out.push(dotted(m[3]));
    else out.push(h("sub", {}, m[1] ?? m[2]));
    last = m.index + m[0].length;
  }
  if (last < text.length) out.push(document.createTextNode(text.slice(last)));
  return out;
}

/**
 * "θ̇" as a letter with a dot drawn by CSS (.dot in styles.js) above it, and
 * "θ dot" for screen readers. WebKit drops the combining mark in HTML text
 * and did not show MathML's <mover> accent either; a drawn dot shows
 * everywhere. @param {string} base
 */
function dotted(base) {
  return h("span", { class: "dot" }, h("span", { "aria-hidden": "true" }, base), h("span", { class: "sr" }, `${base} dot`));
}

/** A label as a screen reader should hear it in an attribute or a live message: "m_T" → "m T", "θ̇" stays. @param {string} text */
export function plain(text) {
  return text.replace(/_\{([^}]*)\}|_([\p{L}\p{Nd}]+)/gu, (_, a, b) => ` ${a ?? b}`);
}

/** Sets an element's text by its one text node's `.data` (no node replaced: WebKit scrolls the page on a replaced one). @param {Element} el @param {string} text */
export function setText(el, text) {
  const node = el.firstChild;
  if (node && node.nodeType === 3 && !node.nextSibling) {
    if (/** @type {Text} */ (node).data !== text) /** @type {Text} */ (node).data = text;
  } else el.textContent = text;
}

/**
 * A panel's canvas: an image with a name, described by the paragraph after
 * it (its words, which the panel keeps current on the words clock).
 * @param {string} id the widget's prefix @param {string} panel @param {string} label
 * @returns {[HTMLCanvasElement, HTMLElement]}
 */
export function canvasDom(id, panel, label) {
  const canvas = /** @type {HTMLCanvasElement} */ (h("canvas", { role: "img", "aria-label": label, "aria-describedby": `${id}-${panel}-d` }));
  return [canvas, h("p", { class: "sr", id: `${id}-${panel}-d`, "data-describe": panel })];
}

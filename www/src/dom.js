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

// Light or dark: `theme="light"` and `theme="dark"` say so; `theme="auto"`
// (the default) follows the host page's own marker where it has one, else
// the OS. Markers, in the order checked, on <html> then <body>:
//   data-theme="dark|light"     pydata-sphinx-theme (Jupyter Book 1), Furo (on body), Docusaurus
//   data-bs-theme="dark|light"  Bootstrap 5.3
//   data-md-color-scheme="slate|default"  MkDocs Material (on body)
//   class="dark" / class="light" Tailwind-style sites, MyST's book theme
//   class="quarto-dark" / "quarto-light"  Quarto (on body)
//   class="dark-mode"           PreTeXt (on html; its light mode has no class)
//   color-scheme: dark | light  (computed on the widget; "light dark" defers to the OS)
// A value such as data-theme="auto" is no decision, so the next marker or the
// OS decides. One MutationObserver per page watches those attributes and
// tells every widget, so a host switching theme at run time repaints them.

export const THEMES = ["auto", "light", "dark"];
const ATTRS = ["data-theme", "data-bs-theme", "data-md-color-scheme", "class", "style"];

/** The host page's marker for `el`, or null if it has none. @param {Element} el */
export function hostTheme(el) {
  const marked = [document.documentElement, document.body].filter(Boolean);
  for (const name of ["data-theme", "data-bs-theme"]) {
    for (const m of marked) {
      const v = (m.getAttribute(name) ?? "").trim().toLowerCase();
      if (v === "dark" || v === "light") return v;
    }
  }
  for (const m of marked) {
    const v = (m.getAttribute("data-md-color-scheme") ?? "").trim().toLowerCase();
    if (v === "slate") return "dark";
    if (v === "default") return "light";
  }
  for (const m of marked) {
    const c = m.classList;
    if (c.contains("dark") || c.contains("quarto-dark") || c.contains("dark-mode")) return "dark";
    if (c.contains("light") || c.contains("quarto-light")) return "light";
  }
  const scheme = el.parentElement ? getComputedStyle(el.parentElement).colorScheme.trim() : "";
  if (scheme === "dark" || scheme === "only dark") return "dark";
  if (scheme === "light" || scheme === "only light") return "light";
  return null;
}

const os = () => matchMedia("(prefers-color-scheme: dark)");

/** "light" or "dark" for a widget with theme setting `setting`. @param {Element} el @param {string} setting */
export function resolveTheme(el, setting) {
  if (setting === "light" || setting === "dark") return setting;
  return hostTheme(el) ?? (os().matches ? "dark" : "light");
}

/** @type {Set<{ themeChanged(): void }>} */
const widgets = new Set();
/** @type {MutationObserver | null} */
let observer = null;
const notify = () => {
  for (const w of widgets) w.themeChanged();
};

/** Calls `w.themeChanged()` whenever the host's markers or the OS scheme change (until unwatched). */
export function watchTheme(w) {
  widgets.add(w);
  if (observer) return;
  observer = new MutationObserver(notify);
  observer.observe(document.documentElement, { attributes: true, attributeFilter: ATTRS });
  if (document.body) observer.observe(document.body, { attributes: true, attributeFilter: ATTRS });
  os().addEventListener("change", notify);
}

export function unwatchTheme(w) {
  widgets.delete(w);
}

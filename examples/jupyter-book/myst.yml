# A Jupyter Book 2 (MyST) example: the widget on a book page through the
# {anywidget} directive, and in a notebook through the Python package.
#
# Build the module first, from the repository root:
#   npm run build && bash scripts/build-anywidget.sh      (writes dist/anywidget.mjs)
# then, here:  jupyter book start   (or: myst start; myst build --html)
#
# Path rules: the directive's argument is a local path relative to the page
# (or, starting with "/", to this folder), or an absolute https:// URL. MyST
# copies a local module into the site under a hashed name (and downloads a
# URL at build time), so the module may not load anything beside itself:
# dist/anywidget.mjs carries the wasm inline for that reason.
version: 1
project:
  id: washing-machine-sim-example
  title: Vibrations of a washing machine
  description: The washing-machine vibration widget in a Jupyter Book 2 page and notebook.
  license: MIT
  toc:
    - file: index.md
    - file: notebook.ipynb
site:
  template: book-theme
  options:
    hide_footer_links: true

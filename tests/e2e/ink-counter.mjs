// A page script (add it with page.addInitScript) that measures the device
// pixels each on-page canvas has written since the last reset: every 2D
// context's clearRect, fillRect, strokeRect, drawImage, putImageData, fill,
// stroke and text is measured by the box it can touch (its rectangle, or its
// path's bounding box, through the transform, plus the line's width and a
// pixel of antialiasing, clipped to the canvas), and a canvas's boxes are
// joined into one: the damaged rectangle, which an engine must rasterise
// again and hand to the compositor (WebKit pays by its area). It counts what
// is written, not what changes, so repainting an identical picture counts.
// Offscreen canvases (layers not in the page) are not counted: writing them
// hands nothing on. `window.__ink` holds:
//   __ink.reset()              start a frame's count
//   __ink.total                device px damaged, over all canvases
//   __ink.copies               drawImage calls that wrote ≥ 90 % of an on-page canvas
//   __ink.byCanvas             Map canvas → device px damaged
export const INK_COUNTER = () => {
  const P = CanvasRenderingContext2D.prototype;
  const boxes = new Map(); // canvas → its damaged box [x0, y0, x1, y1]
  const ink = {
    copies: 0,
    reset() {
      this.copies = 0;
      boxes.clear();
    },
    get byCanvas() {
      return new Map([...boxes].map(([c, b]) => [c, (b[2] - b[0]) * (b[3] - b[1])]));
    },
    get total() {
      let n = 0;
      for (const b of boxes.values()) n += (b[2] - b[0]) * (b[3] - b[1]);
      return n;
    },
  };
  Object.defineProperty(window, "__ink", { value: ink });
  const path = new WeakMap(); // context → [x0, y0, x1, y1] of the path so far, device px
  const onPage = (c) => c.isConnected || c.getRootNode() instanceof ShadowRoot && c.getRootNode().host.isConnected;
  const add = (ctx, x0, y0, x1, y1, whole = false) => {
    const c = ctx.canvas;
    if (!(c instanceof HTMLCanvasElement) || !onPage(c)) return;
    x0 = Math.max(0, Math.floor(x0));
    y0 = Math.max(0, Math.floor(y0));
    x1 = Math.min(c.width, Math.ceil(x1));
    y1 = Math.min(c.height, Math.ceil(y1));
    if (!(x1 > x0 && y1 > y0)) return;
    const b = boxes.get(c);
    boxes.set(c, b ? [Math.min(b[0], x0), Math.min(b[1], y0), Math.max(b[2], x1), Math.max(b[3], y1)] : [x0, y0, x1, y1]);
    if (whole && (x1 - x0) * (y1 - y0) >= 0.9 * c.width * c.height) ink.copies++;
  };
  /** The device box of a CSS-px rectangle through the context's transform. */
  const box = (ctx, x, y, w, h) => {
    const m = ctx.getTransform();
    const xs = [];
    const ys = [];
    for (const [px, py] of [[x, y], [x + w, y], [x, y + h], [x + w, y + h]]) {
      xs.push(m.a * px + m.c * py + m.e);
      ys.push(m.b * px + m.d * py + m.f);
    }
    return [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)];
  };
  const grow = (ctx, x, y, r = 0) => {
    const [a, b, c, d] = box(ctx, x - r, y - r, 2 * r, 2 * r);
    const p = path.get(ctx);
    if (!p) path.set(ctx, [a, b, c, d]);
    else path.set(ctx, [Math.min(p[0], a), Math.min(p[1], b), Math.max(p[2], c), Math.max(p[3], d)]);
  };
  const wrap = (name, fn) => {
    const orig = P[name];
    P[name] = function (...args) {
      fn(this, ...args);
      return orig.apply(this, args);
    };
  };
  wrap("beginPath", (ctx) => path.delete(ctx));
  for (const name of ["moveTo", "lineTo"]) wrap(name, (ctx, x, y) => grow(ctx, x, y));
  wrap("rect", (ctx, x, y, w, h) => {
    grow(ctx, x, y);
    grow(ctx, x + w, y + h);
  });
  wrap("roundRect", (ctx, x, y, w, h) => {
    grow(ctx, x, y);
    grow(ctx, x + w, y + h);
  });
  wrap("arc", (ctx, x, y, r) => grow(ctx, x, y, r));
  wrap("ellipse", (ctx, x, y, rx, ry) => grow(ctx, x, y, Math.max(rx, ry)));
  wrap("arcTo", (ctx, x1, y1, x2, y2) => {
    grow(ctx, x1, y1);
    grow(ctx, x2, y2);
  });
  for (const name of ["quadraticCurveTo", "bezierCurveTo"]) {
    wrap(name, (ctx, ...a) => {
      for (let i = 0; i + 1 < a.length; i += 2) grow(ctx, a[i], a[i + 1]);
    });
  }
  const paintPath = (ctx, stroke) => {
    const p = path.get(ctx);
    if (!p) return;
    const m = ctx.getTransform();
    const lw = stroke ? (ctx.lineWidth * Math.hypot(m.a, m.b)) / 2 + 2 : 1;
    add(ctx, p[0] - lw, p[1] - lw, p[2] + lw, p[3] + lw);
  };
  wrap("fill", (ctx) => paintPath(ctx, false));
  wrap("stroke", (ctx) => paintPath(ctx, true));
  for (const name of ["clearRect", "fillRect"]) wrap(name, (ctx, x, y, w, h) => add(ctx, ...box(ctx, x, y, w, h)));
  wrap("strokeRect", (ctx, x, y, w, h) => {
    const [a, b, c, d] = box(ctx, x, y, w, h);
    add(ctx, a - 2, b - 2, c + 2, d + 2);
  });
  wrap("drawImage", (ctx, img, ...a) => {
    const [dx, dy, dw, dh] = a.length === 8 ? a.slice(4) : a.length === 4 ? a : [a[0], a[1], img.width, img.height];
    add(ctx, ...box(ctx, dx, dy, dw, dh), true);
  });
  wrap("putImageData", (ctx, img, dx, dy) => add(ctx, dx, dy, dx + img.width, dy + img.height, true));
  for (const name of ["fillText", "strokeText"]) {
    wrap(name, (ctx, text, x, y) => {
      const size = parseFloat(ctx.font) || 12;
      const w = ctx.measureText(text).width;
      add(ctx, ...box(ctx, x - w, y - size * 1.2, 2 * w, size * 1.6));
    });
  }
};

// An engine that draws only every `?interval=` ms (issue 10, frame pacing):
// requestAnimationFrame becomes a timer, before the widget's module runs.
{
  const interval = Number(new URLSearchParams(location.search).get("interval") || 300);
  let next = 0;
  const timers = new Map();
  window.requestAnimationFrame = (cb) => {
    const id = ++next;
    timers.set(id, setTimeout(() => { timers.delete(id); const now = performance.now(); window.__frameAt = now; cb(now); }, interval));
    return id;
  };
  window.cancelAnimationFrame = (id) => (clearTimeout(timers.get(id)), timers.delete(id));
}

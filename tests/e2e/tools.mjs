// The widget's tools (www/src/tools/index.js) come with a figure's first use:
// the read-off cursor with a plot's first pointer or focus, the drag with the
// scene's first pointer. Tests about what a tool does start where a student's
// hand does, with a pointer already come over the figure and the tool there;
// the first use itself (events kept while the module loads) is tested on its
// own (cursor.spec.mjs, drag.spec.mjs).

/**
 * Brings every widget's cursor and drag modules, as a pointer passing over
 * each figure would, and waits until each tool is made (a figure whose tool
 * is not there yet gets the pointer again, which a load under way ignores).
 */
export async function wakeTools(page) {
  await page.waitForFunction(
    () => {
      let all = true;
      for (const el of document.querySelectorAll("washing-machine-sim")) {
        for (const [name, panel] of Object.entries(el.panels)) {
          if (!panel.surface || name === "energy") continue;
          const made = name === "scene" ? !!el.drag : !!el.cursors?.byPanel[name];
          if (!made) panel.surface.canvas.dispatchEvent(new PointerEvent("pointerover", { bubbles: true }));
          all &&= made;
        }
      }
      return all;
    },
    null,
    { timeout: 60_000, polling: 100 },
  );
}

// The standalone page's address after a student's change (www/src/attributes.js
// queryAfterChange): what changed is rewritten, in one spelling; every other
// key of the shared link stays.
import { test } from "node:test";
import assert from "node:assert/strict";
import { queryAfterChange, attributesFromQuery } from "../../www/src/attributes.js";

const detail = { preset: "isolation", params: { damping: 439.00000001, drumSpeed: 117.3, floorContact: "fixed" }, timeScale: 0.05, magnification: 20 };

test("a change keeps the link's view and comparison, and rewrites the parameters it reports", () => {
  const link = "?preset=spin&compare-stiffness=1e6&panels=scene+chart+transmissibility&theme=dark&window=2&y-range=5&drum-speed=40&Damping=800&time-scale=0.5";
  const q = new URLSearchParams(queryAfterChange(link, detail));
  assert.equal(q.get("preset"), "isolation");
  assert.equal(q.get("damping"), "439");
  assert.equal(q.get("drumSpeed"), "117.3");
  assert.equal(q.get("timeScale"), "0.05");
  assert.equal(q.get("magnification"), "20");
  for (const [k, v] of [["compare-stiffness", "1e6"], ["panels", "scene chart transmissibility"], ["theme", "dark"], ["window", "2"], ["y-range", "5"]]) assert.equal(q.get(k), v, k);
  // No second spelling of what was rewritten survives to fight it on the next load.
  for (const k of ["drum-speed", "Damping", "time-scale"]) assert.equal(q.get(k), null, k);
  // Read back as the page reads a link: every attribute once, with the new values.
  const { apply, ignored } = attributesFromQuery(`?${q}`);
  const attrs = new Map(apply);
  assert.equal(attrs.get("damping"), "439");
  assert.equal(attrs.get("compare-stiffness"), "1e6");
  assert.equal(attrs.get("theme"), "dark");
  assert.deepEqual(ignored, []);
});

test("keys the page ignored stay in the address, still ignored", () => {
  const q = new URLSearchParams(queryAfterChange("?onclick=alert(1)&preset=spin", detail));
  assert.equal(q.get("onclick"), "alert(1)");
  assert.deepEqual(attributesFromQuery(`?${q}`).ignored, ["onclick"]);
});

test("a comparison's key in camelCase is the compare- attribute", () => {
  const { apply, ignored } = attributesFromQuery("?compareStiffness=1e6&compareDrumSpeed=50&compareNothing=1");
  assert.deepEqual(apply, [["compare-stiffness", "1e6"], ["compare-drumspeed", "50"]]);
  assert.deepEqual(ignored, ["compareNothing"]);
});

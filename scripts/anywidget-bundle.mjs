// The anywidget front-end module
// (www/src/platform/anywidget.js → dist/anywidget.mjs; esbuild options in bundle-inline.mjs), used by
// scripts/build-anywidget.sh and the stand-in host test
// (tests/e2e/anywidget.spec.mjs), which bundles it in memory.
//   node scripts/anywidget-bundle.mjs <out.mjs>
import { writeFile } from "node:fs/promises";
import { bundleInline } from "./bundle-inline.mjs";

/** The module's text: one minified ES module with the wasm inline. */
export async function anywidgetBundle() {
  return bundleInline("www/src/platform/anywidget.js");
}

if (import.meta.url === `file://${process.argv[1]}`) {
  await writeFile(process.argv[2], await anywidgetBundle());
}

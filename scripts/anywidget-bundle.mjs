// The anywidget front-end module
// (www/src/platform/anywidget.js → dist/anywidget.mjs; esbuild options in bundle-inline.mjs), used by
// scripts/build-anywidget.sh and the stand-in host test
// (tests/e2e/anywidget.spec.mjs), which bundles it in memory.
//   node scripts/anywidget-bundle.mjs <out.mjs>
import { rename, writeFile } from "node:fs/promises";
import { bundleInline } from "./bundle-inline.mjs";

/** The module's text: one minified ES module with the wasm inline. */
export async function anywidgetBundle() {
  return bundleInline("www/src/platform/anywidget.js");
}

if (import.meta.url === `file://${process.argv[1]}`) {
  // Written whole, then renamed over the old one: the notebook stages rebuild
  // it while the browser suites may be reading dist/ (scripts/test.sh).
  const out = process.argv[2];
  await writeFile(`${out}.${process.pid}.tmp`, await anywidgetBundle());
  await rename(`${out}.${process.pid}.tmp`, out);
}

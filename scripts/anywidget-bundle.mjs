// The one esbuild configuration of the anywidget front-end module
// (www/src/anywidget.js → dist/anywidget.mjs), shared by
// scripts/build-anywidget.sh and the stand-in host test
// (tests/e2e/anywidget.spec.mjs), which bundles it in memory.
//   node scripts/anywidget-bundle.mjs <out.mjs>
import { build } from "esbuild";
import { writeFile } from "node:fs/promises";
import { fileURLToPath } from "node:url";

const root = fileURLToPath(new URL("..", import.meta.url));

/** The module's text: one minified ES module with the wasm inline (esbuild's binary loader). */
export async function anywidgetBundle() {
  const { outputFiles } = await build({
    absWorkingDir: root,
    entryPoints: ["www/src/anywidget.js"],
    bundle: true,
    format: "esm",
    minify: true,
    target: "es2022",
    legalComments: "none",
    loader: { ".wasm": "binary" },
    write: false,
    logLevel: "warning",
  });
  return outputFiles[0].text;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  await writeFile(process.argv[2], await anywidgetBundle());
}

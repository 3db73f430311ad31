// The one esbuild configuration of the builds that carry the wasm inside
// their JS (esbuild's binary loader): the single file
// (scripts/single-file.mjs) and the anywidget module
// (scripts/anywidget-bundle.mjs). Returns the bundle's text.
// Not split: a dynamic import() of a module in the bundle is inlined.
import { build } from "esbuild";
import { fileURLToPath } from "node:url";

const root = fileURLToPath(new URL("..", import.meta.url));

/** @param {string} entry a path relative to the project root */
export async function bundleInline(entry) {
  const { outputFiles } = await build({
    absWorkingDir: root,
    entryPoints: [entry],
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

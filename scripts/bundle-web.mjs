// The multi-file build of the element (run by scripts/build.sh): the
// element's bundle, dist/washing-machine-sim.js, and each module it loads on
// demand as a file of its own under dist/src/ (the panels of
// www/src/panels/index.js's LAZY list and what they share, and the tools of
// www/src/tools/index.js), kept where the
// element's import() finds it. An import of an on-demand module stays an
// import (external, its path made relative to the importing file's place in
// dist/); everything else is bundled in. No code splitting: esbuild's would
// put shared helpers into chunks that every page must fetch at start.
import { build } from "esbuild";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { readFile } from "node:fs/promises";

const root = fileURLToPath(new URL("..", import.meta.url));
const www = path.join(root, "www");
/** The modules fetched on demand, relative to www/ (and so to dist/). */
export const ON_DEMAND = [
  "src/panels/equation.js",
  "src/panels/energy.js",
  "src/panels/transmissibility.js",
  "src/panels/phase.js",
  "src/panels/ratio-plot.js",
  "src/tools/cursor.js",
  "src/tools/drag.js",
  "src/tools/compare.js",
  "src/tools/csv.js",
];

/** Bundles `entry` (relative to www/) into dist/ at the same place. */
async function bundle(entry) {
  const outDir = path.dirname(path.join(root, "dist", entry));
  const onDemand = {
    name: "on-demand",
    setup(b) {
      b.onResolve({ filter: /^\.\.?\// }, (args) => {
        const target = path.relative(www, path.resolve(args.resolveDir, args.path));
        if (!ON_DEMAND.includes(target) || target === entry) return undefined;
        let rel = path.relative(outDir, path.join(root, "dist", target));
        if (!rel.startsWith(".")) rel = `./${rel}`;
        return { path: rel, external: true };
      });
    },
  };
  await build({
    absWorkingDir: root,
    entryPoints: [path.join("www", entry)],
    outfile: path.join("dist", entry),
    bundle: true,
    format: "esm",
    minify: true,
    target: "es2022",
    legalComments: "none",
    logLevel: "warning",
    plugins: [onDemand],
  });
}

await Promise.all(["washing-machine-sim.js", ...ON_DEMAND].map(bundle));

// The element's bundle asks for every on-demand module by import() and
// imports none of them statically (a static import would fetch it at start;
// a module left off the list would be bundled in without a word).
const main = await readFile(path.join(root, "dist", "washing-machine-sim.js"), "utf8");
for (const m of ON_DEMAND) {
  if (!main.includes(`import("./${m}")`)) throw new Error(`dist/washing-machine-sim.js does not import("./${m}"): is it still loaded on demand?`);
  if (new RegExp(`from\\s*"\\./${m.replace(/[.]/g, "\\.")}"`).test(main)) throw new Error(`dist/washing-machine-sim.js imports ./${m} statically`);
}
const lazy = [...main.matchAll(/import\("\.\/([^"]+)"\)/g)].map((x) => x[1]).filter((m) => !ON_DEMAND.includes(m));
if (lazy.length) throw new Error(`dist/washing-machine-sim.js imports ${lazy.join(", ")} on demand, but scripts/bundle-web.mjs does not build them`);

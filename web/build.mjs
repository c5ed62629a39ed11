#!/usr/bin/env node
// Builds the playground (docs/playground.md) into OUT: index.html,
// playground.js (web/src bundled with its npm packages by esbuild),
// playground.css and favicon.svg. CMake runs it (http/CMakeLists.txt) and embeds the four
// files into phongd.
//
//   node web/build.mjs --out DIR
//
// The gallery is every scene file there is at build time: docs/scenes/*.json,
// docs/*.json and tests/stability/**/*.json, read here and bundled as a module.
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const repo = path.resolve(here, "..");

function parseArguments(argv) {
  let out = null;
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === "--out") out = path.resolve(argv[++i]);
    else throw new Error(`unknown argument ${argv[i]}`);
  }
  if (!out) throw new Error("--out DIR is required");
  return { out };
}

function jsonFilesIn(dir, recursive) {
  const full = path.join(repo, dir);
  if (!fs.existsSync(full)) return [];
  const files = [];
  for (const entry of fs.readdirSync(full, { withFileTypes: true }).sort((a, b) => a.name.localeCompare(b.name))) {
    const relative = path.join(dir, entry.name);
    if (entry.isDirectory() && recursive) files.push(...jsonFilesIn(relative, true));
    else if (entry.isFile() && entry.name.endsWith(".json")) files.push(relative);
  }
  return files;
}

function isSceneOrMalformed(text) {
  try {
    const value = JSON.parse(text);
    return value === null || typeof value !== "object" || Array.isArray(value) || "objects" in value;
  } catch {
    return true;
  }
}

// Each scene as {group, name, file, text}; the text as it is in the file, so
// the editor shows it as written.
function galleryScenes() {
  const groups = [
    ["documentation", [...jsonFilesIn("docs", false), ...jsonFilesIn("docs/scenes", false)]],
    ["stability", jsonFilesIn("tests/stability", true)],
  ];
  const scenes = [];
  for (const [group, files] of groups) {
    for (const file of files) {
      // Taken as it is, valid or not: a case of malformed input is worth
      // showing too, and the editor marks what is wrong with it. A valid
      // file with no "objects" is no scene but a list of them
      // (tests/stability/catalogue.json): rendering it could only give a 422.
      const text = fs.readFileSync(path.join(repo, file), "utf8");
      if (!isSceneOrMalformed(text)) continue;
      scenes.push({ group, name: path.basename(file, ".json"), file, text });
    }
  }
  return scenes;
}

const galleryPlugin = {
  name: "gallery",
  setup(build) {
    build.onResolve({ filter: /^gallery:scenes$/ }, () => ({ path: "scenes", namespace: "gallery" }));
    build.onLoad({ filter: /.*/, namespace: "gallery" }, () => ({
      contents: `export default ${JSON.stringify(galleryScenes())};`,
      loader: "js",
    }));
  },
};

async function main() {
  const { out } = parseArguments(process.argv.slice(2));
  let esbuild;
  try {
    esbuild = await import("esbuild");
  } catch {
    throw new Error("esbuild is missing: run `npm ci --prefix web` (scripts/setup.sh does)");
  }
  fs.mkdirSync(out, { recursive: true });
  await esbuild.build({
    entryPoints: [path.join(here, "src/main.js")],
    bundle: true,
    minify: true,
    format: "iife",
    target: ["es2020"],
    legalComments: "eof",
    outfile: path.join(out, "playground.js"),
    plugins: [galleryPlugin],
    logLevel: "warning",
  });
  fs.copyFileSync(path.join(here, "src/index.html"), path.join(out, "index.html"));
  fs.copyFileSync(path.join(here, "src/playground.css"), path.join(out, "playground.css"));
  fs.copyFileSync(path.join(here, "src/favicon.svg"), path.join(out, "favicon.svg"));
}

main().catch((error) => {
  console.error(`web/build.mjs: ${error.message}`);
  process.exit(1);
});

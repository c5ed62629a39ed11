#!/usr/bin/env node
// The playground page (docs/playground.md) in a real browser: Debian's
// Chromium, headless, driven by playwright-core (web/node_modules).
//
//   node tests/browser/playground.js --phongd build/phongd [--screenshots DIR]
//   node tests/browser/playground.js --base-url http://127.0.0.1:8080/ [--screenshots DIR]
//
// With --phongd it starts `phongd serve` on a free loopback port with the
// default limits; with --base-url it uses a server (or a proxy in front of
// one) that is running already, at any path.
//
// Images are read as the PNG's own samples (createImageBitmap with
// colorSpaceConversion "none"): phongd's PNGs are linear (gAMA 1.0), and a
// colour-managed read would give the display's values instead.
"use strict";

const fs = require("node:fs");
const path = require("node:path");
const { startPhongd } = require("../node/startPhongd");

const repo = path.resolve(__dirname, "../..");
const { chromium } = require(path.join(repo, "web/node_modules/playwright-core"));

// One 8-bit step is the PNG's quantisation; the centre pixel is half a pixel
// off the sphere's pole, and "auto" works to 0.5/255 in the interior: 2/255
// covers all three with room to spare, and a wrong term (kd ignored, the
// light elsewhere) moves the value by far more.
const kToleranceSteps = 2;

function parseArguments(argv) {
  const options = { phongd: null, baseUrl: null, screenshots: null,
                    chromium: process.env.PHONGD_CHROMIUM || "/usr/bin/chromium" };
  for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    if (a === "--phongd") options.phongd = path.resolve(argv[++i]);
    else if (a === "--base-url") options.baseUrl = argv[++i];
    else if (a === "--screenshots") options.screenshots = path.resolve(argv[++i]);
    else if (a === "--chromium") options.chromium = argv[++i];
    else throw new Error(`unknown argument ${a}`);
  }
  if (!options.phongd === !options.baseUrl) throw new Error("give one of --phongd PATH and --base-url URL");
  if (options.baseUrl && !options.baseUrl.endsWith("/")) options.baseUrl += "/";
  return options;
}

let checks = 0;
function check(ok, what) {
  ++checks;
  if (!ok) throw new Error(`check failed: ${what}`);
  console.log(`ok - ${what}`);
}

// The textbook sphere's pole, lit by the point light at [2,2,2] and seen from
// [0,0,3]: N = V = (0,0,1), L = (2,2,1)/3, so N·L = 1/3 and R·V = 1/3, whose
// 32nd power is nothing. I = Ia ka + Ip kd (N·L) = 0.1 + kd/3 (grey, Od = 1).
function poleIntensity(kd, ka = 0.1) {
  return ka + kd / 3;
}

// The samples of an <img> on the page, read in the page and handed back: at
// one pixel ({x, y}, or fractions {fx, fy} of the size), or summed up
// ("coverage": how much of it is not black, and its brightest channel).
async function readImage(page, selector, what) {
  return page.evaluate(async ({ selector, what }) => {
    const img = document.querySelector(selector);
    const blob = await (await fetch(img.src)).blob();
    const bitmap = await createImageBitmap(blob, { colorSpaceConversion: "none", premultiplyAlpha: "none" });
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const context = canvas.getContext("2d");
    context.drawImage(bitmap, 0, 0);
    if (what !== "coverage") {
      const px = what.x ?? Math.floor(what.fx * bitmap.width);
      const py = what.y ?? Math.floor(what.fy * bitmap.height);
      return [...context.getImageData(px, py, 1, 1).data.slice(0, 3)];
    }
    const data = context.getImageData(0, 0, bitmap.width, bitmap.height).data;
    let lit = 0;
    let max = 0;
    for (let i = 0; i < data.length; i += 4) {
      const m = Math.max(data[i], data[i + 1], data[i + 2]);
      if (m > 0) ++lit;
      max = Math.max(max, m);
    }
    return { fraction: lit / (bitmap.width * bitmap.height), max, width: bitmap.width, height: bitmap.height };
  }, { selector, what });
}

// A unit cube as a .gltf whose buffer is the file cube.bin (8 corners as
// floats, 36 uint16 indices), as {name, bytes} for the page.
function cubeGltfFiles() {
  const positions = new Float32Array(24);
  for (let i = 0; i < 8; ++i) positions.set([i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5], 3 * i);
  const indices = new Uint16Array([0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 4, 6, 0, 6, 2,
                                   1, 3, 7, 1, 7, 5, 0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3]);
  const bin = Buffer.concat([Buffer.from(positions.buffer), Buffer.from(indices.buffer)]);
  const gltf = {
    asset: { version: "2.0" }, scene: 0, scenes: [{ nodes: [0] }], nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, indices: 1 }] }],
    accessors: [
      { bufferView: 0, componentType: 5126, count: 8, type: "VEC3", min: [-0.5, -0.5, -0.5], max: [0.5, 0.5, 0.5] },
      { bufferView: 1, componentType: 5123, count: 36, type: "SCALAR" }],
    bufferViews: [{ buffer: 0, byteOffset: 0, byteLength: 96 }, { buffer: 0, byteOffset: 96, byteLength: 72 }],
    buffers: [{ uri: "cube.bin", byteLength: bin.length }],
  };
  return [{ name: "cube.gltf", bytes: [...Buffer.from(JSON.stringify(gltf))] }, { name: "cube.bin", bytes: [...bin] }];
}

const pixelOf = (page, selector, where) => readImage(page, selector, where);
const coverageOf = (page, selector) => readImage(page, selector, "coverage");

function near(rgb, intensity) {
  const want = intensity * 255;
  return rgb.every((c) => Math.abs(c - want) <= kToleranceSteps);
}

// Waits until the image shows the editor's scene: a render newer than
// `after` has finished ("done" or, with expectError, "error").
async function settled(page, after, expectError = false) {
  await page.waitForFunction(({ after, state }) => {
    const generation = Number(document.getElementById("render").dataset.generation || 0);
    const current = document.body.dataset.renderState;
    return current === state && (state === "error" || generation > after);
  }, { after, state: expectError ? "error" : "done" }, { timeout: 30000 });
  return page.evaluate(() => Number(document.getElementById("render").dataset.generation || 0));
}

async function shoot(page, options, name) {
  if (!options.screenshots) return;
  fs.mkdirSync(options.screenshots, { recursive: true });
  await page.screenshot({ path: path.join(options.screenshots, `${name}.png`), fullPage: true });
}

async function errorLines(page) {
  return page.$$eval("#gutter div.error", (divs) => divs.map((d) => Number(d.dataset.line)));
}

// The playground's routes, as HTTP: types, ETag revalidation, HEAD, 404, 405.
async function checkRoutes(base) {
  const page = await fetch(base);
  check(page.status === 200 && page.headers.get("content-type").startsWith("text/html"), "GET / is the HTML page");
  const html = await page.text();
  check(!/(src|href)="\//.test(html) && !/https?:\/\//.test(html), "the page's own URLs are all relative");
  const etag = page.headers.get("etag");
  check(Boolean(etag), "GET / has an ETag");
  const again = await fetch(base, { headers: { "If-None-Match": etag } });
  check(again.status === 304, `If-None-Match with its ETag gives 304 (got ${again.status})`);
  const script = await fetch(new URL("assets/playground.js", base));
  check(script.status === 200 && script.headers.get("content-type").startsWith("text/javascript"),
        "the script is served as JavaScript");
  const head = await fetch(new URL("assets/playground.css", base), { method: "HEAD" });
  check(head.status === 200 && head.headers.get("content-type").startsWith("text/css"), "HEAD of the style sheet");
  const missing = await fetch(new URL("assets/nothing.js", base));
  check(missing.status === 404, `an asset that is not there is 404 (got ${missing.status})`);
  const post = await fetch(base, { method: "POST", body: "x" });
  check(post.status === 405 && /GET/.test(post.headers.get("allow") || ""), "POST / is 405 with Allow");
}

async function main() {
  const options = parseArguments(process.argv.slice(2));
  let server = null;
  let browser = null;
  try {
    if (options.phongd) server = await startPhongd(options.phongd);
    const base = options.baseUrl || `${server.base}/`;
    await checkRoutes(base);

    browser = await chromium.launch({ executablePath: options.chromium, headless: true });
    const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
    const pageErrors = [];
    page.on("pageerror", (e) => pageErrors.push(e.message));

    // 1. The page renders the gallery's first scene, the textbook sphere.
    await page.goto(base);
    let generation = await settled(page, 0);
    const gallery = await page.$$eval("#gallery option", (os) => os.map((o) => o.textContent));
    check(gallery.includes("textbook-sphere") && gallery.includes("light-spot"),
          `the gallery has the documented scenes (${gallery.length} scenes)`);
    const pole = await pixelOf(page, "#render", { fx: 0.5, fy: 0.5 });
    check(near(pole, poleIntensity(0.7)),
          `the sphere's centre is ${pole} = (0.1 + 0.7/3)·255 = ${(poleIntensity(0.7) * 255).toFixed(1)} ± ${kToleranceSteps}`);
    const corner = await pixelOf(page, "#render", { x: 2, y: 2 });
    check(corner.every((c) => c === 0), `the background is black (${corner})`);
    const timing = await page.$$eval("#timing th", (ths) => ths.map((t) => t.textContent));
    check(timing.includes("render") && timing.includes("parse"), `Server-Timing is shown (${timing.join(", ")})`);
    await shoot(page, options, "1-textbook-sphere");

    // 1b. A full queue: the server's 503 with Retry-After (given here by
    // page.route, once) is waited out and the render sent again.
    let refused = false;
    await page.route("**/v1/render", (route) => {
      if (refused) return route.continue();
      refused = true;
      return route.fulfill({ status: 503, headers: { "Retry-After": "1" }, contentType: "application/problem+json",
                             body: JSON.stringify({ status: 503, title: "Service Unavailable", detail: "the queue is full" }) });
    });
    await page.focus("#ks");
    await page.keyboard.press("ArrowLeft");
    await page.waitForFunction(() => /busy \(503\)/.test(document.getElementById("status").textContent));
    generation = await settled(page, generation);
    await page.unroute("**/v1/render");
    check(refused, "after a 503 with Retry-After the page tried again and rendered");

    // 2. A JSON syntax error, at its line.
    const syntaxError = ["{", '  "image": {"width": 128, "height": 128},', '  "objects": [',
                         '    {"type": "sphere" "radius": 1}', "  ]", "}"].join("\n");
    await page.fill("#editor", syntaxError);
    await settled(page, generation, true);
    check(JSON.stringify(await errorLines(page)) === "[4]", `the missing comma is marked at line 4 (${await errorLines(page)})`);
    const syntaxProblem = await page.textContent("#problems li");
    check(/^line 4: /.test(syntaxProblem), `the problem list names line 4: "${syntaxProblem}"`);
    await shoot(page, options, "2-syntax-error");

    // 3. The server's problem pointer (a negative kd), at the line it names.
    const negativeKd = ["{", '  "image": {"width": 128, "height": 128},',
                        '  "lights": [{"type": "point", "position": [2, 2, 2]}],', '  "objects": [',
                        "    {", '      "type": "sphere",', '      "material": {', '        "ka": 0.1,',
                        '        "kd": -0.5', "      }", "    }", "  ]", "}"].join("\n");
    await page.fill("#editor", negativeKd);
    await settled(page, generation, true);
    const pointerProblem = await page.textContent("#problems li");
    check(/\/objects\/0\/material\/kd/.test(pointerProblem), `the server names /objects/0/material/kd: "${pointerProblem}"`);
    check(JSON.stringify(await errorLines(page)) === "[9]", `kd's problem is marked at line 9 (${await errorLines(page)})`);
    await shoot(page, options, "3-pointer-error");

    // 4. A slider: kd of object 0, moved by the keyboard as a person would,
    // five steps in quick succession: the debounce and the aborts must leave
    // the image of the last value.
    await page.fill("#editor", fs.readFileSync(path.join(repo, "docs/textbook-sphere.json"), "utf8"));
    generation = await settled(page, generation);
    await page.focus("#kd");
    for (let i = 0; i < 5; ++i) await page.keyboard.press("ArrowLeft");
    generation = await settled(page, generation);
    const kd = Number(await page.inputValue("#kd"));
    check(Math.abs(kd - 0.65) < 1e-9, `five steps left put kd at ${kd}`);
    check((await page.inputValue("#editor")).includes('"kd": 0.65'), "the slider wrote kd into the scene text");
    const dimmer = await pixelOf(page, "#render", { fx: 0.5, fy: 0.5 });
    check(near(dimmer, poleIntensity(kd)) && dimmer[0] < pole[0],
          `the new image's centre is ${dimmer} = (0.1 + ${kd}/3)·255 = ${(poleIntensity(kd) * 255).toFixed(1)}`);
    const kdBox = await page.locator("#kd").boundingBox();
    await page.mouse.click(kdBox.x + kdBox.width * 0.2, kdBox.y + kdBox.height / 2);
    generation = await settled(page, generation);
    const clickedKd = Number(await page.inputValue("#kd"));
    const clicked = await pixelOf(page, "#render", { fx: 0.5, fy: 0.5 });
    check(clickedKd < 0.4 && near(clicked, poleIntensity(clickedKd)),
          `a click on the slider set kd ${clickedKd}: centre ${clicked}`);
    await shoot(page, options, "4-slider");

    // 4b. A change while a render is in flight aborts it: the superseded
    // image never reaches the screen. The first render is held at the
    // network (page.route) until the next change has sent its own, so it is
    // surely in flight; then it is let go, and its fate (aborted, or
    // answered) is awaited before the image is looked at.
    let release;
    const held = new Promise((resolve) => { release = resolve; });
    let heldRequest = null;
    await page.route("**/v1/render", async (route) => {
      if (heldRequest) return route.continue();
      heldRequest = route.request();
      await held;
      await route.continue().catch(() => {});  // aborted by the page meanwhile: nothing to continue
    });
    await page.focus("#kd");
    await page.keyboard.press("End");
    await page.waitForFunction(() => document.body.dataset.renderState === "rendering");
    const fate = new Promise((resolve) => {
      page.on("requestfailed", (r) => { if (r === heldRequest) resolve("aborted"); });
      page.on("requestfinished", (r) => { if (r === heldRequest) resolve("answered"); });
    });
    const second = page.waitForRequest((r) => r.url().endsWith("/v1/render") && r !== heldRequest);
    await page.keyboard.press("Home");
    await second;
    release();
    const heldFate = await fate;
    const afterAbort = await settled(page, generation);
    await page.unroute("**/v1/render");
    const unlit = await pixelOf(page, "#render", { fx: 0.5, fy: 0.5 });
    check(heldFate === "aborted" && afterAbort === generation + 1 && near(unlit, poleIntensity(0)),
          `the render in flight was ${heldFate}; ${afterAbort - generation} new image, of kd 0 (centre ${unlit})`);
    generation = afterAbort;

    // 5. Compare, on flat shading at level 16, whose error against the
    // reference shows (flat at "auto" tessellates to level 512 to meet
    // max_error: seconds a frame on llvmpipe).
    await page.selectOption("#tessellation", "16");
    generation = await settled(page, generation);
    await page.selectOption("#method", "flat");
    generation = await settled(page, generation);
    await page.click("#compare");
    await page.waitForFunction(() => document.getElementById("heatmap-figure").dataset.state === "done" &&
                                     document.getElementById("heatmap").complete, null, { timeout: 60000 });
    const heat = await coverageOf(page, "#heatmap");
    check(heat.width === 512 && heat.height === 512, `the heat map is the image's size (${heat.width}×${heat.height})`);
    // Flat at level 16 with kd 0 errs in the highlight and along the
    // silhouette (about 8 % of the image here): a blank map has none.
    check(heat.fraction > 0.02 && heat.max > 128,
          `the heat map is not blank: ${(heat.fraction * 100).toFixed(1)} % of pixels show error, brightest ${heat.max}`);
    const interiorMax = Number(await page.textContent("#metrics tbody tr:nth-child(2) td"));
    check(interiorMax > 1, `flat shading's interior max error is ${interiorMax}/255`);
    await shoot(page, options, "5-compare");

    // 6. The textbook figure: twenty spheres, one scene; along the kd row
    // (the second) each centre is brighter than the one before.
    await page.click("#textbook");
    await page.waitForFunction(() => {
      const img = document.getElementById("textbook-image");
      return img.src && img.complete && img.naturalWidth > 0;
    }, null, { timeout: 30000 });
    const kdRow = [];
    for (let c = 0; c < 5; ++c) kdRow.push((await pixelOf(page, "#textbook-image", { fx: (c + 0.5) / 5, fy: 1.5 / 4 }))[0]);
    check(kdRow.every((v, i) => i === 0 || v > kdRow[i - 1]), `the kd row brightens left to right (${kdRow})`);
    await page.locator("#textbook-panel").scrollIntoViewIfNeeded();
    await shoot(page, options, "6-textbook");

    // 7. The speed/accuracy sweep, on a small image so that it is quick.
    const small = fs.readFileSync(path.join(repo, "docs/textbook-sphere.json"), "utf8")
      .replace('"width": 512, "height": 512', '"width": 96, "height": 96');
    await page.fill("#editor", small);
    generation = await settled(page, generation);
    await page.click("#sweep");
    await page.waitForFunction(() => /^16\/16/.test(document.getElementById("sweep-status").textContent),
                               null, { timeout: 120000 });
    const chartInk = await page.$eval("#chart", (canvas) => {
      const data = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height).data;
      const colours = new Set();
      for (let i = 0; i < data.length; i += 4) if (data[i + 3] > 0) colours.add(`${data[i]},${data[i + 1]},${data[i + 2]}`);
      return colours.size;
    });
    check(chartInk > 10, `the chart is drawn (${chartInk} colours on the canvas)`);
    await page.locator("#chart-panel").scrollIntoViewIfNeeded();
    await shoot(page, options, "7-chart");

    // 8. A file set dropped on the scene panel: a .gltf and its .bin, which
    // the scene names by "file"; every request then carries them (multipart).
    const cube = cubeGltfFiles();
    await page.evaluate(({ files }) => {
      const transfer = new DataTransfer();
      for (const { name, bytes } of files) transfer.items.add(new File([new Uint8Array(bytes)], name));
      const panel = document.getElementById("scene-panel");
      panel.dispatchEvent(new DragEvent("drop", { dataTransfer: transfer, bubbles: true, cancelable: true }));
    }, { files: cube });
    const listed = await page.$$eval("#files li", (lis) => lis.map((li) => li.textContent));
    check(listed.length === 2 && listed.some((t) => t.startsWith("cube.bin")), `the dropped files are listed (${listed})`);
    await page.fill("#editor", JSON.stringify({
      image: { width: 96, height: 96 }, camera: { fit: true },
      lights: [{ type: "directional", direction: [-1, -1, -2] }],
      objects: [{ type: "mesh", file: "cube.gltf" }] }, null, 2));
    generation = await settled(page, generation);
    const cubeCoverage = await coverageOf(page, "#render");
    check(cubeCoverage.fraction > 0.1 && cubeCoverage.max > 100,
          `the dropped .gltf and .bin render a framed cube (${(cubeCoverage.fraction * 100).toFixed(0)} % lit)`);
    await shoot(page, options, "8-file-set");

    check(pageErrors.length === 0, `no script errors on the page${pageErrors.length ? `: ${pageErrors.join("; ")}` : ""}`);
    console.log(`playground: ${checks} checks passed`);
  } finally {
    if (browser) await browser.close();
    if (server) server.child.kill("SIGTERM");
  }
}

main().catch((error) => {
  console.error(`playground: ${error.stack || error.message}`);
  process.exit(1);
});

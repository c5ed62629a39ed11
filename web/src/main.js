// The playground page (docs/playground.md): the editor is the one source of
// the scene; every control writes into its text, and any change re-renders,
// debounced, aborting the request before it.
import gallery from "gallery:scenes";
import { compare, Problem, render } from "./api.js";
import { lineOfPointer, parsedScene, syntaxErrors, withValue } from "./sceneText.js";
import { drawChart, sweep, sweepRuns } from "./speedChart.js";
import { kRows, textbookGridScene } from "./textbookGrid.js";

const $ = (id) => document.getElementById(id);
const editor = $("editor");
const kEditDelayMs = 400;  // typing: wait for a pause
const kSliderDelayMs = 120;  // dragging: a frame now and then, not one per pixel moved
// The defaults of docs/scene-format.md, for members a scene leaves out.
const kMaterialDefaults = { ka: 0.1, kd: 0.7, ks: 0.5, shininess: 32 };

// Files dropped on the scene panel, by name: sent with every request, so a
// mesh's "file" can name them.
const droppedFiles = new Map();

let renderController = null;
let renderTimer = null;
let imageUrl = null;

function setStatus(text, isError = false) {
  $("status").textContent = text;
  $("status").classList.toggle("error", isError);
}

// --- the editor: line numbers, and problems at their lines ---

function showProblems(problems) {
  const lines = editor.value.split("\n").length;
  const marked = new Map();
  for (const p of problems) marked.set(p.line, [...(marked.get(p.line) || []), p.text]);
  const gutter = $("gutter");
  gutter.replaceChildren();
  for (let line = 1; line <= lines; ++line) {
    const div = document.createElement("div");
    div.dataset.line = line;
    div.textContent = line;
    if (marked.has(line)) {
      div.className = "error";
      div.title = marked.get(line).join("\n");
    }
    gutter.append(div);
  }
  gutter.scrollTop = editor.scrollTop;
  $("problems").replaceChildren(...problems.map((p) => {
    const li = document.createElement("li");
    li.dataset.line = p.line;
    li.textContent = `line ${p.line}: ${p.text}`;
    return li;
  }));
}

// The server's problem+json: each errors[].pointer at the line it names.
function problemsOfAnswer(error, text) {
  const errors = error.body.errors || [];
  if (errors.length === 0) return [{ line: 1, text: error.message }];
  return errors.map((e) => ({
    line: lineOfPointer(text, e.pointer),
    text: `${e.pointer || "/"}: ${e.detail}`,
  }));
}

// --- the controls, read from the scene and written into it ---

function sceneOrNull() {
  return parsedScene(editor.value);
}

function setControl(id, value) {
  const input = $(id);
  input.value = value;
  const out = document.querySelector(`output[for="${id}"]`);
  if (out) out.textContent = input.value;
}

function syncControls() {
  const scene = sceneOrNull();
  if (!scene || typeof scene !== "object") return;
  const renderOptions = scene.render || {};
  setControl("method", renderOptions.shading || "auto");
  setControl("specular", renderOptions.specular || "phong");
  const tessellation = String(renderOptions.tessellation ?? "auto");
  if (![...$("tessellation").options].some((o) => o.value === tessellation)) $("tessellation").add(new Option(tessellation));
  setControl("tessellation", tessellation);
  setControl("max-error", +((renderOptions.max_error ?? 0.5 / 255) * 255).toFixed(3));

  const objects = Array.isArray(scene.objects) ? scene.objects : [];
  const select = $("object");
  const chosen = Math.min(Number(select.value) || 0, Math.max(objects.length - 1, 0));
  select.replaceChildren(...objects.map((o, i) => new Option(`object ${i} (${o.type})`, i)));
  select.value = chosen;
  const material = { ...kMaterialDefaults, ...(objects[chosen]?.material || {}) };
  for (const key of ["ka", "kd", "ks", "shininess"]) setControl(key, material[key]);

  const light = Array.isArray(scene.lights) ? scene.lights[0] : undefined;
  const position = light && lightPosition(light);
  $("light-controls").disabled = !position;
  if (position) ["x", "y", "z"].forEach((axis, i) => setControl(`light-${axis}`, position[i]));
}

// Where a light is, defaults included (docs/scene-format.md); null for a
// directional light, which has no position.
function lightPosition(light) {
  if (light.type === "area") return light.center || [0, 2, 0];
  if (light.type === "point" || light.type === "spot") return light.position || [2, 2, 2];
  return null;
}

// The member a light-position slider writes: the whole position, as it is
// now with the moved axis changed, so a light that left it to its default
// gets all three.
function lightPositionEdit(scene, axis, value) {
  const light = scene.lights[0];
  const position = [...lightPosition(light)];
  position[axis] = value;
  return { path: ["lights", 0, light.type === "area" ? "center" : "position"], value: position };
}

// Each control: the path it writes and the value it writes there.
const kControls = [
  { id: "method", delay: 0, path: () => ["render", "shading"], value: (v) => v },
  { id: "specular", delay: 0, path: () => ["render", "specular"], value: (v) => v },
  { id: "tessellation", delay: 0, path: () => ["render", "tessellation"], value: (v) => (v === "auto" ? v : Number(v)) },
  { id: "max-error", delay: kEditDelayMs, path: () => ["render", "max_error"], value: (v) => Number(v) / 255 },
  ...["ka", "kd", "ks", "shininess"].map((key) => ({
    id: key, delay: kSliderDelayMs, path: () => ["objects", Number($("object").value), "material", key], value: Number,
  })),
  ...["x", "y", "z"].map((axis, i) => ({
    id: `light-${axis}`, delay: kSliderDelayMs, edit: (scene, v) => lightPositionEdit(scene, i, Number(v)),
  })),
];

function wireControls() {
  for (const control of kControls) {
    const input = $(control.id);
    input.addEventListener("input", () => {
      const scene = sceneOrNull();
      if (!scene) {
        setStatus("fix the scene's JSON first", true);
        return;
      }
      const out = document.querySelector(`output[for="${control.id}"]`);
      if (out) out.textContent = input.value;
      const edit = control.edit ? control.edit(scene, input.value)
                                : { path: control.path(scene), value: control.value(input.value) };
      editor.value = withValue(editor.value, edit.path, edit.value);
      scheduleRender(control.delay);
    });
  }
  $("object").addEventListener("change", syncControls);
}

// --- rendering ---

// What the image shows, for people and for the browser test: "pending" (a
// change waits for its debounce), "rendering", "done" or "error".
function setRenderState(state) {
  document.body.dataset.renderState = state;
}

function scheduleRender(delayMs) {
  setRenderState("pending");
  clearTimeout(renderTimer);
  renderTimer = setTimeout(renderNow, delayMs);
}

async function renderNow() {
  renderController?.abort();
  const text = editor.value;
  const syntax = syntaxErrors(text);
  if (syntax.length > 0) {
    renderController = null;
    showProblems(syntax.map((e) => ({ line: e.line, text: `column ${e.column}: ${e.message}` })));
    setStatus("the scene is not valid JSON", true);
    setRenderState("error");
    return;
  }
  const controller = new AbortController();
  renderController = controller;
  setStatus("rendering…");
  setRenderState("rendering");
  const started = performance.now();
  try {
    const result = await render(text, {
      files: droppedFiles,
      signal: controller.signal,
      onBusy: (s, attempt) => setStatus(`the server is busy (503): trying again in ${s} s (${attempt})`),
    });
    if (imageUrl) URL.revokeObjectURL(imageUrl);
    imageUrl = URL.createObjectURL(result.blob);
    const img = $("render");
    img.src = imageUrl;
    img.dataset.generation = Number(img.dataset.generation || 0) + 1;
    showTiming(result.timing);
    $("plan").textContent = result.plan ? `(${result.plan})` : "";
    showProblems([]);
    setStatus(`rendered in ${(performance.now() - started).toFixed(0)} ms, round trip`);
    $("heatmap-figure").dataset.stale = "true";
    setRenderState("done");
  } catch (error) {
    if (error.name === "AbortError") return;
    showFailure(error, text);
    setRenderState("error");
  } finally {
    if (renderController === controller) renderController = null;
  }
}

function showFailure(error, text) {
  if (error instanceof Problem) {
    showProblems(problemsOfAnswer(error, text));
    setStatus(`${error.status}: ${error.message}`, true);
  } else {
    setStatus(`no answer: ${error.message}`, true);
  }
}

function showTiming(timing) {
  $("timing").tBodies[0].replaceChildren(...timing.map((t) => {
    const row = document.createElement("tr");
    row.innerHTML = "<th></th><td></td>";
    row.cells[0].textContent = t.name;
    row.cells[1].textContent = t.dur !== null ? t.dur.toFixed(3) : t.desc || "";
    return row;
  }));
}

// --- compare ---

async function runCompare() {
  const text = editor.value;
  const scene = sceneOrNull();
  if (!scene) return setStatus("the scene is not valid JSON", true);
  if (scene.render?.shading === "reference") {
    return setStatus("compare measures a GL method against the reference: pick another method", true);
  }
  setStatus("comparing with the reference…");
  $("compare").disabled = true;
  $("heatmap-figure").dataset.state = "comparing";
  try {
    const { comparison, timing } = await compare(text, {
      files: droppedFiles,
      onBusy: (s) => setStatus(`the server is busy (503): trying again in ${s} s`),
    });
    $("heatmap").src = `data:image/png;base64,${comparison.heatmap_png_base64}`;
    $("heatmap-figure").hidden = false;
    $("heatmap-figure").dataset.stale = "false";
    $("heatmap-figure").dataset.state = "done";
    const rows = [["all pixels", comparison.all], ["interior", comparison.interior]].map(([name, m]) => {
      const row = document.createElement("tr");
      const cells = [name, (m.max_error * 255).toFixed(3), (m.mean_error * 255).toFixed(4), (m.rms_error * 255).toFixed(4),
        m.psnr_db === null ? "∞" : m.psnr_db.toFixed(1),
        `${(m.fraction_over_1_255 * 100).toFixed(2)} %`, `${(m.fraction_over_4_255 * 100).toFixed(2)} %`];
      row.innerHTML = cells.map((_, i) => (i === 0 ? "<th></th>" : "<td></td>")).join("");
      cells.forEach((c, i) => { row.cells[i].textContent = c; });
      return row;
    });
    $("metrics").tBodies[0].replaceChildren(...rows);
    $("metrics").hidden = false;
    showTiming(timing);
    setStatus(`${comparison.method} against the reference: GL ${comparison.time_ms.method.toFixed(1)} ms, ` +
              `reference ${comparison.time_ms.reference.toFixed(1)} ms`);
  } catch (error) {
    showFailure(error, text);
    $("heatmap-figure").dataset.state = "error";
  } finally {
    $("compare").disabled = false;
  }
}

// --- the speed/accuracy sweep ---

let chart = null;
let sweepController = null;

async function runSweep() {
  if (sweepController) {
    sweepController.abort();
    return;
  }
  const text = editor.value;
  if (!sceneOrNull()) return setStatus("the scene is not valid JSON", true);
  sweepController = new AbortController();
  $("sweep").textContent = "stop";
  const total = sweepRuns().length;
  try {
    await sweep(text, {
      signal: sweepController.signal,
      onBusy: (s) => { $("sweep-status").textContent = `busy (503): waiting ${s} s`; },
      onPoint: (run, point, points) => {
        $("sweep-status").textContent = `${points.length}/${total}; reference ${point.referenceMs.toFixed(0)} ms`;
        chart = drawChart($("chart"), points, chart);
      },
    });
  } catch (error) {
    if (error.name !== "AbortError") $("sweep-status").textContent = `stopped: ${error.message}`;
  } finally {
    sweepController = null;
    $("sweep").textContent = "sweep this scene";
  }
}

// --- the textbook figure ---

function textbookText() {
  const scene = sceneOrNull();
  return JSON.stringify(textbookGridScene({
    shading: scene?.render?.shading === "reference" ? "reference" : "phong",
    specular: scene?.render?.specular || "phong",
  }), null, 2);
}

async function renderTextbook() {
  $("textbook-rows").replaceChildren(...kRows.map((row) => {
    const div = document.createElement("div");
    div.textContent = `${row.label} ${row.values[0]} → ${row.values[row.values.length - 1]}`;
    return div;
  }));
  try {
    const { blob } = await render(textbookText(), {
      onBusy: (s) => setStatus(`the server is busy (503): trying again in ${s} s`),
    });
    const img = $("textbook-image");
    if (img.src) URL.revokeObjectURL(img.src);
    img.src = URL.createObjectURL(blob);
    img.hidden = false;
  } catch (error) {
    setStatus(`textbook figure: ${error.message}`, true);
  }
}

// --- start ---

function loadScene(text) {
  editor.value = text;
  syncControls();
  showProblems([]);
  renderNow();
}

// --- a file set: files dropped on the scene panel ---

function showFiles() {
  const list = $("files");
  list.replaceChildren();
  for (const [name, file] of droppedFiles) {
    const li = document.createElement("li");
    li.textContent = `${name} (${file.size} bytes)`;
    list.append(li);
  }
  $("clear-files").hidden = droppedFiles.size === 0;
}

function wireFileDrop() {
  const panel = $("scene-panel");
  panel.addEventListener("dragover", (event) => {
    event.preventDefault();
    panel.classList.add("dropping");
  });
  panel.addEventListener("dragleave", () => panel.classList.remove("dropping"));
  panel.addEventListener("drop", (event) => {
    event.preventDefault();
    panel.classList.remove("dropping");
    // A file's name is its name in the set; a .json dropped alone is a scene.
    const files = [...(event.dataTransfer?.files || [])];
    for (const file of files) {
      if (file.name.toLowerCase().endsWith(".json")) {
        file.text().then(loadScene);
      } else {
        droppedFiles.set(file.name, file);
      }
    }
    showFiles();
    scheduleRender(0);
  });
  $("clear-files").addEventListener("click", () => {
    droppedFiles.clear();
    showFiles();
    scheduleRender(0);
  });
}

function start() {
  const select = $("gallery");
  const groups = new Map();
  gallery.forEach((scene, i) => {
    if (!groups.has(scene.group)) {
      const group = document.createElement("optgroup");
      group.label = scene.group;
      groups.set(scene.group, group);
      select.append(group);
    }
    groups.get(scene.group).append(new Option(scene.name, i));
  });
  const first = Math.max(gallery.findIndex((s) => s.name === "textbook-sphere"), 0);
  select.value = first;
  select.addEventListener("change", () => loadScene(gallery[Number(select.value)].text));
  editor.addEventListener("input", () => {
    const syntax = syntaxErrors(editor.value);
    if (syntax.length === 0) syncControls();
    scheduleRender(kEditDelayMs);
  });
  editor.addEventListener("scroll", () => { $("gutter").scrollTop = editor.scrollTop; });
  wireControls();
  wireFileDrop();
  $("compare").addEventListener("click", runCompare);
  $("sweep").addEventListener("click", runSweep);
  $("textbook").addEventListener("click", renderTextbook);
  $("textbook-edit").addEventListener("click", () => loadScene(textbookText()));
  loadScene(gallery[first]?.text || "{}");
}

start();

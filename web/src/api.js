// Requests to phongd, by URLs relative to the page, so that it works behind a
// reverse proxy at any path. A 503 (a full queue) is retried after its
// Retry-After, a few times; an aborted request rejects with an AbortError.

const kMaxRetries = 4;

export class Problem extends Error {
  constructor(status, body) {
    super(body && body.detail ? body.detail : `HTTP ${status}`);
    this.status = status;
    this.body = body || {};
  }
}

function sleep(ms, signal) {
  return new Promise((resolve, reject) => {
    const timer = setTimeout(resolve, ms);
    signal?.addEventListener("abort", () => {
      clearTimeout(timer);
      reject(new DOMException("aborted", "AbortError"));
    }, { once: true });
  });
}

// "parse;dur=0.131, cache;desc=\"miss\", ..." as [{name, dur, desc}].
export function parseServerTiming(header) {
  if (!header) return [];
  return header.split(",").map((part) => {
    const [name, ...params] = part.trim().split(";");
    const entry = { name: name.trim(), dur: null, desc: null };
    for (const param of params) {
      const [key, value = ""] = param.trim().split("=");
      if (key === "dur") entry.dur = Number(value);
      if (key === "desc") entry.desc = value.replace(/^"|"$/g, "");
    }
    return entry;
  }).filter((e) => e.name);
}

// The request body: the scene alone, or, with files (a Map of name → File or
// Blob), multipart/form-data with the scene in the part "scene" and each file
// in a part named by its name (docs/scene-format.md, "File sets").
function sceneRequest(sceneText, files) {
  if (!files || files.size === 0) {
    return { headers: { "Content-Type": "application/json" }, body: sceneText };
  }
  const form = new FormData();
  form.append("scene", new Blob([sceneText], { type: "application/json" }), "scene.json");
  for (const [name, file] of files) form.append(name, file, name);
  return { headers: {}, body: form };  // the browser writes the multipart boundary
}

// POSTs the scene text (and its files) to route; onBusy(seconds, attempt) is
// told of each 503 wait.
export async function postScene(route, sceneText, { signal, onBusy, files } = {}) {
  for (let attempt = 0; ; ++attempt) {
    const response = await fetch(route, {
      method: "POST",
      ...sceneRequest(sceneText, files),
      signal,
    });
    if (response.status === 503 && attempt < kMaxRetries) {
      const seconds = Math.min(Number(response.headers.get("Retry-After")) || 1, 10);
      onBusy?.(seconds, attempt + 1);
      await sleep(seconds * 1000, signal);
      continue;
    }
    if (!response.ok) {
      let body = null;
      try {
        body = await response.json();
      } catch {
        body = { detail: `HTTP ${response.status}` };
      }
      throw new Problem(response.status, body);
    }
    return response;
  }
}

export async function render(sceneText, options) {
  const response = await postScene("v1/render", sceneText, options);
  return {
    blob: await response.blob(),
    timing: parseServerTiming(response.headers.get("Server-Timing")),
    plan: response.headers.get("Phongd-Plan"),
  };
}

export async function compare(sceneText, options) {
  const response = await postScene("v1/compare?heatmap=1", sceneText, options);
  return {
    comparison: await response.json(),
    timing: parseServerTiming(response.headers.get("Server-Timing")),
  };
}

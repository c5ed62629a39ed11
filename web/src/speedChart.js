// Render time against error for the current scene: each method at each
// tessellation level (and "auto" at the scene's max_error), one /v1/compare
// after another, drawn on log axes with Chart.js.
import {
  Chart, Legend, LinearScale, LineElement, LogarithmicScale, PointElement, ScatterController, Title, Tooltip,
} from "chart.js";
import { compare } from "./api.js";
import { withValue } from "./sceneText.js";

Chart.register(ScatterController, PointElement, LineElement, LinearScale, LogarithmicScale, Legend, Tooltip, Title);

export const kLevels = [4, 8, 16, 32, 64];
export const kMethods = ["flat", "gouraud", "phong"];
const kColours = { flat: "#d62728", gouraud: "#1f77b4", phong: "#2ca02c", auto: "#111111" };
// Errors of 0 would fall off a log axis: drawn at this floor (0.01/255).
const kErrorFloor = 0.01;

// The runs of the sweep: [{method, level}], level null for auto.
export function sweepRuns() {
  const runs = [];
  for (const method of kMethods) for (const level of kLevels) runs.push({ method, level });
  runs.push({ method: "auto", level: null });
  return runs;
}

// Sweeps sceneText one run at a time (the queue is shared with everyone);
// onPoint(run, point) after each. Points are {x: ms, y: interior max /255}.
export async function sweep(sceneText, { signal, onPoint, onBusy }) {
  const points = [];
  for (const run of sweepRuns()) {
    let text = withValue(sceneText, ["render", "shading"], run.method);
    if (run.level !== null) text = withValue(text, ["render", "tessellation"], run.level);
    const { comparison } = await compare(text, { signal, onBusy });
    const point = {
      ...run,
      x: comparison.time_ms.method,
      y: Math.max(comparison.interior.max_error * 255, kErrorFloor),
      referenceMs: comparison.time_ms.reference,
    };
    points.push(point);
    onPoint?.(run, point, points);
  }
  return points;
}

// The runs no other run beats in both time and error, fastest first
// (as phongd bench draws it: docs/accuracy.md).
export function paretoFront(points) {
  const front = points.filter((p) => !points.some((q) => q !== p && q.x <= p.x && q.y <= p.y && (q.x < p.x || q.y < p.y)));
  return front.sort((a, b) => a.x - b.x);
}

export function drawChart(canvas, points, existing) {
  existing?.destroy();
  const methods = [...kMethods, "auto"];
  const datasets = methods.map((method) => ({
    label: method,
    data: points.filter((p) => p.method === method),
    backgroundColor: kColours[method],
    borderColor: kColours[method],
    pointStyle: method === "auto" ? "rect" : "circle",
    pointRadius: method === "auto" ? 6 : 4,
  }));
  datasets.push({
    label: "Pareto front",
    data: paretoFront(points),
    showLine: true,
    pointRadius: 0,
    borderColor: "#888",
    borderDash: [4, 3],
  });
  return new Chart(canvas, {
    type: "scatter",
    data: { datasets },
    options: {
      animation: false,
      responsive: false,
      plugins: {
        title: { display: true, text: "render time against interior max error (log axes)" },
        tooltip: {
          callbacks: {
            label: (c) => `${c.raw.method}${c.raw.level ? ` level ${c.raw.level}` : ""}: ` +
                          `${c.raw.x.toFixed(2)} ms, ${c.raw.y.toFixed(2)}/255`,
          },
        },
      },
      scales: {
        x: { type: "logarithmic", title: { display: true, text: "GL render time, ms" } },
        y: { type: "logarithmic", title: { display: true, text: `interior max error, /255 (floor ${kErrorFloor})` } },
      },
    },
  });
}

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

// Log-axis tick labels at 1, 2 and 5 of each decade only: Chart.js's own
// labels every tick, and 90 and 100 run into each other ("90100").
export function tickLabel(value) {
  if (!(value > 0)) return "";
  const decade = 10 ** Math.floor(Math.log10(value) + 1e-9);
  const leading = Math.round(value / decade);
  if (Math.abs(value / decade - leading) > 1e-6 || ![1, 2, 5].includes(leading)) return "";
  return Number(value.toPrecision(3)).toString();
}

// Each point's tessellation level beside it ("auto" for auto), drawn by the
// chart itself so that the labels stay with the points at any scale.
const levelLabels = {
  id: "levelLabels",
  afterDatasetsDraw(chart) {
    const { ctx } = chart;
    let labelled = 0;
    ctx.save();
    ctx.font = "10px system-ui, sans-serif";
    ctx.fillStyle = "#444";
    ctx.textBaseline = "middle";
    chart.data.datasets.forEach((dataset, i) => {
      if (!dataset.levelLabels) return;
      chart.getDatasetMeta(i).data.forEach((element, j) => {
        const point = dataset.data[j];
        ctx.fillText(point.level === null ? "auto" : String(point.level), element.x + 6, element.y - 6);
        ++labelled;
      });
    });
    ctx.restore();
    chart.canvas.dataset.levelLabels = labelled;
  },
};

// budget: the scene's max_error in /255, drawn as a horizontal line (the
// interior max "auto" promises to stay under).
export function drawChart(canvas, points, existing, { budget } = {}) {
  existing?.destroy();
  const methods = [...kMethods, "auto"];
  const datasets = methods.map((method) => ({
    label: method,
    data: points.filter((p) => p.method === method),
    backgroundColor: kColours[method],
    borderColor: kColours[method],
    pointStyle: method === "auto" ? "rect" : "circle",
    pointRadius: method === "auto" ? 6 : 4,
    levelLabels: true,
  }));
  if (budget > 0 && points.length > 0) {
    const xs = points.map((p) => p.x);
    datasets.push({
      label: `max_error ${Number(budget.toPrecision(3))}/255`,
      data: [{ x: Math.min(...xs) * 0.8, y: budget }, { x: Math.max(...xs) * 1.25, y: budget }],
      showLine: true,
      pointRadius: 0,
      borderColor: "#b60",
      borderWidth: 1.5,
      borderDash: [8, 4],
    });
  }
  datasets.push({
    label: "Pareto front",
    data: paretoFront(points),
    showLine: true,
    pointRadius: 0,
    borderColor: "#888",
    borderDash: [4, 3],
  });
  const drawn = new Chart(canvas, {
    type: "scatter",
    data: { datasets },
    plugins: [levelLabels],
    options: {
      animation: false,
      responsive: false,
      plugins: {
        title: { display: true, text: "render time against interior max error (log axes)" },
        tooltip: {
          filter: (item) => item.raw.method !== undefined,  // not the budget line's ends
          callbacks: {
            label: (c) => `${c.raw.method}${c.raw.level ? ` level ${c.raw.level}` : ""}: ` +
                          `${c.raw.x.toFixed(2)} ms, ${c.raw.y.toFixed(2)}/255`,
          },
        },
      },
      scales: {
        x: { type: "logarithmic", title: { display: true, text: "GL render time, ms" },
             ticks: { autoSkip: false, maxRotation: 0, callback: tickLabel } },
        y: { type: "logarithmic", title: { display: true, text: `interior max error, /255 (floor ${kErrorFloor})` },
             ticks: { autoSkip: false, callback: tickLabel } },
      },
    },
  });
  // What the axes say, on the canvas for whoever reads the page (the browser
  // test): the labels and the narrowest gap between two of them, in pixels.
  for (const axis of ["x", "y"]) {
    const scale = drawn.scales[axis];
    const labelled = scale.ticks.filter((t) => t.label !== "" && t.label !== undefined);
    const at = labelled.map((t) => scale.getPixelForValue(t.value)).sort((a, b) => a - b);
    const gaps = at.slice(1).map((p, i) => p - at[i]);
    canvas.dataset[`${axis}Ticks`] = labelled.map((t) => t.label).join(",");
    canvas.dataset[`${axis}TickGap`] = gaps.length ? Math.min(...gaps).toFixed(1) : "";
  }
  return drawn;
}

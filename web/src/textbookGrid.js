// The textbook figure: one scene of spheres in a grid, each row sweeping one
// coefficient of the model (ka, kd, ks, n) with the others held, as the
// illustrations of Phong's model in the textbooks do. One scene, so one
// request: a grid drawn as twenty renders would queue twenty scenes.

export const kColumns = 5;

export const kRows = [
  { label: "ka", values: [0, 0.25, 0.5, 0.75, 1], material: (v) => ({ ka: v, kd: 0.4, ks: 0 }) },
  { label: "kd", values: [0, 0.25, 0.5, 0.75, 1], material: (v) => ({ ka: 0.1, kd: v, ks: 0 }) },
  { label: "ks", values: [0, 0.25, 0.5, 0.75, 1], material: (v) => ({ ka: 0.1, kd: 0.4, ks: v, shininess: 32 }) },
  { label: "n", values: [1, 4, 16, 64, 256], material: (v) => ({ ka: 0.1, kd: 0.4, ks: 0.6, shininess: v }) },
];

const kSpacing = 1;
const kRadius = 0.42;

// The grid's scene; method and specular as the controls have them.
export function textbookGridScene({ shading = "phong", specular = "phong" } = {}) {
  const objects = [];
  kRows.forEach((row, r) => {
    row.values.forEach((value, c) => {
      objects.push({
        type: "sphere",
        center: [(c - (kColumns - 1) / 2) * kSpacing, ((kRows.length - 1) / 2 - r) * kSpacing, 0],
        radius: kRadius,
        material: { color: [0.9, 0.35, 0.2], ...row.material(value) },
      });
    });
  });
  return {
    image: { width: 100 * kColumns, height: 100 * kRows.length, background: 0.02 },
    // Orthographic, so every sphere is seen the same way and only its
    // coefficients differ.
    camera: { projection: "orthographic", position: [0, 0, 10], target: [0, 0, 0], height: kRows.length * kSpacing },
    ambient: 1,
    lights: [{ type: "directional", direction: [-1, -1, -2], intensity: 1 }],
    objects,
    render: { shading, specular },
  };
}

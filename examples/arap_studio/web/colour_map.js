// The rigidity overlay's colour map, without the page (the unit tests run it in Node): a ramp from
// the surface's colour at 0 through amber to red at the clamp, and the clamp itself, a high
// percentile of the errors in the region, so that one extreme vertex does not wash out the rest.

// The ramp's stops, at 0, a third and two thirds of the clamp, and the clamp: #aeb4be (the outside
// colour of colours.js), #f9d057, #f0662a, #b8162a, in linear RGB as three.js keeps vertex colours.
export const RAMP = [
  [0.4233, 0.4564, 0.5149],
  [0.9473, 0.6308, 0.0953],
  [0.8714, 0.1329, 0.0232],
  [0.4793, 0.0080, 0.0232],
];

// The clamp's percentile of the errors above 0 (the vertices outside the region are 0).
export const CLAMP_PERCENTILE = 0.95;

// The error at `percentile` among the positive entries of `errors`; 0 if none is positive.
export function clampValue(errors, percentile = CLAMP_PERCENTILE) {
  const positive = [];
  for (const e of errors) if (e > 0 && Number.isFinite(e)) positive.push(e);
  if (positive.length === 0) return 0;
  positive.sort((a, b) => a - b);
  return positive[Math.min(positive.length - 1, Math.floor(percentile * positive.length))];
}

// Writes the colour of error `e` at clamp `clamp` into out[at..at+2]: the first stop for 0 (and for
// any error when the clamp is 0: a rigid shape), the last for `clamp` and above.
export function rampColour(e, clamp, out, at) {
  let t = clamp > 0 && e > 0 ? Math.min(e / clamp, 1) : 0;
  t *= RAMP.length - 1;
  const k = Math.min(Math.floor(t), RAMP.length - 2);
  const f = t - k, a = RAMP[k], b = RAMP[k + 1];
  for (let c = 0; c < 3; ++c) out[at + c] = a[c] + f * (b[c] - a[c]);
}

// The legend's CSS gradient, in sRGB.
export function rampGradient() {
  const srgb = (x) => Math.round(255 * (x <= 0.0031308 ? 12.92 * x : 1.055 * Math.pow(x, 1 / 2.4) - 0.055));
  const stops = RAMP.map((c, i) => `rgb(${c.map(srgb).join(',')}) ${Math.round((100 * i) / (RAMP.length - 1))}%`);
  return `linear-gradient(to right, ${stops.join(', ')})`;
}

// The viewer's colour scales (viewer/render/src/colour_map.cpp: MapColour, DefaultFieldScale,
// NiceTicks), so a section looks and reads the same in the page as in the viewer. The experiment's
// [ranges] override the default span where it gives one (temperature_c, as the viewer does).

function hsvToRgb(hueDeg, s, v) {
  let h = hueDeg % 360;
  if (h < 0) h += 360;
  const c = v * s;
  const sector = h / 60;
  const x = c * (1 - Math.abs((sector % 2) - 1));
  const m = v - c;
  const table = [[c, x, 0], [x, c, 0], [0, c, x], [0, x, c], [x, 0, c], [c, 0, x]];
  const [r, g, b] = table[Math.min(5, Math.floor(sector))];
  return [r + m, g + m, b + m];
}

const SCALES = {
  temperature: (t) => hsvToRgb(240 * (1 - t), 1, 1),
  optical_density: (t) => [1 - t, 1 - t, 1 - t],
  gas: (t) => hsvToRgb(120 * (1 - t), 1, 1),
  visibility: (t) => hsvToRgb(120 * t, 1, 1),
};

// field -> [scale, unit, lo, hi, range key of [ranges], label]
const FIELDS = {
  temperature: ['temperature', '°C', 0, 1000, 'temperature_c', 'Temperature'],
  visibility: ['visibility', 'm', 0, 30, 'visibility_m', 'Visibility'],
  co: ['gas', 'ppm', 0, 2000, 'co_ppm', 'CO'],
  co2: ['gas', '%', 0, 6, 'co2_pct', 'CO₂'],
  o2: ['gas', '%', 21, 12, 'o2_pct', 'O₂'],
  optical_density: ['optical_density', '1/m', 0, 1, 'optical_density_per_m', 'Optical density'],
  extinction: ['optical_density', '1/m', 0, 2.3, 'extinction_per_m', 'Extinction coefficient'],
};

export const FIELD_NAMES = Object.keys(FIELDS);

/** The scale of a field: {field, label, unit, lo, hi, colour(t) -> [r,g,b] in 0..1}. */
export function fieldScale(field, ranges) {
  const [scale, unit, lo0, hi0, rangeKey, label] = FIELDS[field];
  let lo = lo0;
  let hi = hi0;
  const range = ranges && ranges[rangeKey];
  if (range && range.max > range.min) {
    // o2 runs from high (clean) to low (harmful), as the default does.
    [lo, hi] = field === 'o2' ? [range.max, range.min] : [range.min, range.max];
  }
  return { field, label, unit, lo, hi, colour: SCALES[scale] };
}

export function normalise(value, lo, hi) {
  if (!Number.isFinite(value) || lo === hi) return 0;
  return Math.min(1, Math.max(0, (value - lo) / (hi - lo)));
}

export function niceTicks(lo, hi, maxTicks = 6) {
  const ticks = [];
  if (!Number.isFinite(lo) || !Number.isFinite(hi) || lo === hi || maxTicks < 2) return ticks;
  const a = Math.min(lo, hi);
  const b = Math.max(lo, hi);
  const raw = (b - a) / (maxTicks - 1);
  const power = 10 ** Math.floor(Math.log10(raw));
  let step = power * 10;
  for (const m of [1, 2, 5, 10]) {
    if (m * power >= raw) {
      step = m * power;
      break;
    }
  }
  for (let v = Math.ceil(a / step - 1e-3) * step; v <= b + 1e-3 * step; v += step) {
    ticks.push(Math.abs(v) < 1e-9 * step ? 0 : Number(v.toPrecision(12)));
  }
  return ticks;
}

// Plots (uPlot) and the page's exports: a chart as a PNG with its title and legend drawn in, any
// table as CSV. Every number plotted or exported is one the server sent.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';

export const COLOURS = { fed: '#111', gas: '#1f77b4', co2: '#2ca02c', heat: '#d62728', vis: '#1f77b4', temp: '#d62728' };

/** A uPlot chart in `parent`; series: [{label, stroke, scale?, dash?}], axes: [{label, scale?, side?}]. */
export function makeChart(parent, { title, xLabel, series, axes, height = 240, markers = [] }) {
  parent.innerHTML = '';
  const width = Math.max(320, parent.clientWidth || 560);
  const scales = { x: { time: false } };
  for (const a of axes) scales[a.scale || 'y'] = a.range ? { auto: false, range: a.range } : {};
  const opts = {
    title,
    width,
    height,
    scales,
    legend: { live: true },
    cursor: { drag: { x: true, y: false } },
    series: [
      { label: xLabel, value: (u, v) => (v == null ? '–' : v.toFixed(1)) },
      ...series.map((s) => ({
        label: s.label,
        stroke: s.stroke,
        width: s.width || 1.8,
        dash: s.dash,
        scale: s.scale || 'y',
        points: { show: s.points || false, size: 6, fill: s.stroke },
        spanGaps: false,
        value: (u, v) => (v == null ? '–' : s.format ? s.format(v) : v.toPrecision(4)),
      })),
    ],
    axes: [
      { label: xLabel, labelSize: 20, size: 36 },
      ...axes.map((a) => ({ label: a.label, scale: a.scale || 'y', side: a.side ?? 3, labelSize: 20, size: 62, grid: { show: a.side !== 1 } })),
    ],
    hooks: { draw: [(u) => drawMarkers(u, markers)] },
  };
  const chart = new uPlot(opts, [[]], parent);
  chart.tsTitle = title;
  chart.tsMarkers = markers;
  return chart;
}

/** Vertical and horizontal reference lines with labels, drawn over the plot. */
function drawMarkers(u, markers) {
  const c = u.ctx;
  c.save();
  const dpr = uPlot.pxRatio;
  c.font = `${12 * dpr}px sans-serif`;
  for (const m of markers) {
    if (m.value == null || !Number.isFinite(m.value)) continue;
    c.strokeStyle = m.colour || '#555';
    c.fillStyle = m.colour || '#555';
    c.lineWidth = 1.2 * dpr;
    c.setLineDash([6 * dpr, 4 * dpr]);
    c.beginPath();
    if (m.axis === 'x') {
      const px = u.valToPos(m.value, 'x', true);
      c.moveTo(px, u.bbox.top);
      c.lineTo(px, u.bbox.top + u.bbox.height);
      c.stroke();
      c.textAlign = 'left';
      c.fillText(m.label, px + 4 * dpr, u.bbox.top + 14 * dpr);
    } else {
      const py = u.valToPos(m.value, m.scale || 'y', true);
      if (py < u.bbox.top || py > u.bbox.top + u.bbox.height) continue;
      c.moveTo(u.bbox.left, py);
      c.lineTo(u.bbox.left + u.bbox.width, py);
      c.stroke();
      c.textAlign = 'right';
      c.fillText(m.label, u.bbox.left + u.bbox.width - 4 * dpr, py - 4 * dpr);
    }
  }
  c.restore();
}

/** The chart as a PNG data URL: its title, the plot, and a legend line per series. */
export function chartPng(charts, heading, lines = []) {
  const list = Array.isArray(charts) ? charts : [charts];
  const dpr = uPlot.pxRatio;
  const pad = 12 * dpr;
  const lineH = 18 * dpr;
  const measure = document.createElement('canvas').getContext('2d');
  measure.font = `bold ${14 * dpr}px sans-serif`;
  const textWidth = Math.max(measure.measureText(heading).width, ...lines.map((l) => measure.measureText(l).width));
  const width = Math.ceil(Math.max(textWidth, ...list.map((u) => u.ctx.canvas.width))) + 2 * pad;
  let height = pad + lineH * (1 + lines.length);
  for (const u of list) height += lineH * 2 + u.ctx.canvas.height + pad;
  const out = document.createElement('canvas');
  out.width = width;
  out.height = height;
  const c = out.getContext('2d');
  c.fillStyle = '#fff';
  c.fillRect(0, 0, width, height);
  c.fillStyle = '#111';
  c.textBaseline = 'top';
  c.font = `bold ${14 * dpr}px sans-serif`;
  let y = pad;
  c.fillText(heading, pad, y);
  y += lineH;
  c.font = `${12 * dpr}px sans-serif`;
  for (const line of lines) {
    c.fillText(line, pad, y);
    y += lineH;
  }
  for (const u of list) {
    c.font = `bold ${13 * dpr}px sans-serif`;
    c.fillText(u.tsTitle || '', pad, y);
    y += lineH;
    let x = pad;
    c.font = `${12 * dpr}px sans-serif`;
    for (const s of u.series.slice(1)) {
      if (!s.show) continue;
      c.fillStyle = typeof s.stroke === 'function' ? s.stroke(u, 1) : s.stroke || '#111';
      c.fillRect(x, y + 6 * dpr, 18 * dpr, 3 * dpr);
      c.fillStyle = '#111';
      c.fillText(s.label, x + 22 * dpr, y);
      x += c.measureText(s.label).width + 40 * dpr;
    }
    y += lineH;
    c.drawImage(u.ctx.canvas, pad, y);
    y += u.ctx.canvas.height + pad;
  }
  return out.toDataURL('image/png');
}

/** CSV text from a header row and rows of numbers/strings (numbers at full precision). */
export function toCsv(header, rows) {
  const cell = (v) => {
    if (v == null || (typeof v === 'number' && !Number.isFinite(v))) return '';
    const s = String(v);
    return /[",\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
  };
  return [header, ...rows].map((r) => r.map(cell).join(',')).join('\n') + '\n';
}

/** Offers `content` (text, or a data: URL with isDataUrl) as a download named `name`. */
export function download(name, content, type = 'text/csv') {
  const a = document.createElement('a');
  a.download = name;
  if (typeof content === 'string' && content.startsWith('data:')) a.href = content;
  else a.href = URL.createObjectURL(new Blob([content], { type }));
  document.body.appendChild(a);
  a.click();
  a.remove();
}

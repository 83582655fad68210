// A heat map of one section of the tunnel on a canvas: the plan (a horizontal plane z = const,
// x across, y up) or the side (the vertical plane y = const, x across, z up), with the sensors, the
// fire, and what the page overlays (a route, dose crossings, a sight line). The tunnel is far
// longer than it is wide, so the across axis is stretched; the view says by how much.
import { normalise, niceTicks } from './colour.js';

const MARGIN = { left: 62, right: 16, top: 26, bottom: 34 };

export class SectionView {
  /** kind: 'plan' (x, y) or 'side' (x, z). */
  constructor(canvas, kind) {
    this.canvas = canvas;
    this.kind = kind;
    this.ctx = canvas.getContext('2d');
    this.image = document.createElement('canvas');
    this.overlays = [];
    this.frame = null;
    this.title = '';
  }

  setGeometry(meta) {
    this.meta = meta;
    const t = meta.tunnel;
    this.xLo = 0;
    this.xHi = t.length_m;
    [this.vLo, this.vHi] = this.kind === 'plan' ? [-t.width_m / 2, t.width_m / 2] : [0, t.height_m];
    this.resize();
  }

  resize() {
    const dpr = window.devicePixelRatio || 1;
    const cssWidth = this.canvas.clientWidth || 1200;
    const cssHeight = this.canvas.clientHeight || 200;
    this.canvas.width = Math.round(cssWidth * dpr);
    this.canvas.height = Math.round(cssHeight * dpr);
    this.dpr = dpr;
    this.w = cssWidth;
    this.h = cssHeight;
    this.plotW = cssWidth - MARGIN.left - MARGIN.right;
    this.plotH = cssHeight - MARGIN.top - MARGIN.bottom;
  }

  /** Tunnel (x, v) to canvas CSS pixels; v is y on the plan, z on the side. */
  toPx(x, v) {
    const px = MARGIN.left + ((x - this.xLo) / (this.xHi - this.xLo)) * this.plotW;
    const py = MARGIN.top + (1 - (v - this.vLo) / (this.vHi - this.vLo)) * this.plotH;
    return [px, py];
  }

  /** Canvas CSS pixels to tunnel (x, v), or null outside the section. */
  fromPx(px, py) {
    const u = (px - MARGIN.left) / this.plotW;
    const w = 1 - (py - MARGIN.top) / this.plotH;
    if (u < 0 || u > 1 || w < 0 || w > 1) return null;
    return [this.xLo + u * (this.xHi - this.xLo), this.vLo + w * (this.vHi - this.vLo)];
  }

  /** The stretch of the across axis against the along axis, e.g. 9.6 (shown in the title). */
  exaggeration() {
    const metresPerPxX = (this.xHi - this.xLo) / this.plotW;
    const metresPerPxV = (this.vHi - this.vLo) / this.plotH;
    return metresPerPxX / metresPerPxV;
  }

  /** grid: the Keyframe's Grid; values: Float32Array; scale: colour.fieldScale(). */
  setFrame(grid, values, scale, title) {
    this.frame = { grid, values, scale };
    this.title = title;
    const nu = grid.nx;
    const nv = this.kind === 'plan' ? grid.ny : grid.nz;
    this.image.width = nu;
    this.image.height = nv;
    const ictx = this.image.getContext('2d');
    const data = ictx.createImageData(nu, nv);
    const lut = colourTable(scale);
    const last = lut.length / 3 - 1;
    for (let i = 0; i < nu; i++) {
      for (let j = 0; j < nv; j++) {
        const value = values[i * nv + j]; // one of ny, nz is 1: index (i*ny + j)*nz + k
        const o = ((nv - 1 - j) * nu + i) * 4;
        if (Number.isFinite(value)) {
          const c = Math.round(normalise(value, scale.lo, scale.hi) * last) * 3;
          data.data[o] = lut[c];
          data.data[o + 1] = lut[c + 1];
          data.data[o + 2] = lut[c + 2];
        } else {
          data.data[o] = data.data[o + 1] = data.data[o + 2] = 150; // unknown: grey
        }
        data.data[o + 3] = 255;
      }
    }
    ictx.putImageData(data, 0, 0);
    this.draw();
  }

  /** The value of the current frame nearest to tunnel (x, v), or NaN. */
  valueAt(x, v) {
    if (!this.frame) return NaN;
    const { grid, values } = this.frame;
    const nv = this.kind === 'plan' ? grid.ny : grid.nz;
    const i = Math.round((x - grid.origin_m.x) / (grid.spacing_m.x || 1));
    const vOrigin = this.kind === 'plan' ? grid.origin_m.y : grid.origin_m.z;
    const vStep = this.kind === 'plan' ? grid.spacing_m.y : grid.spacing_m.z;
    const j = Math.round((v - vOrigin) / (vStep || 1));
    if (i < 0 || i >= grid.nx || j < 0 || j >= nv) return NaN;
    return values[i * nv + j];
  }

  draw() {
    const c = this.ctx;
    c.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    c.fillStyle = '#fff';
    c.fillRect(0, 0, this.w, this.h);
    if (!this.meta) return;
    const [x0, y0] = this.toPx(this.xLo, this.vHi);
    if (this.frame) {
      c.imageSmoothingEnabled = true;
      c.drawImage(this.image, x0, y0, this.plotW, this.plotH);
    } else {
      c.fillStyle = '#ddd';
      c.fillRect(x0, y0, this.plotW, this.plotH);
    }
    c.strokeStyle = '#222';
    c.lineWidth = 1;
    c.strokeRect(x0, y0, this.plotW, this.plotH);
    this.drawFire();
    this.drawSensors();
    for (const overlay of this.overlays) overlay(c, this);
    this.drawAxes();
  }

  drawFire() {
    const f = this.meta.fire;
    const b = f.base_centre_m;
    const s = f.size_m;
    const v0 = this.kind === 'plan' ? b.y - s.y / 2 : b.z;
    const v1 = this.kind === 'plan' ? b.y + s.y / 2 : b.z + Math.max(s.z, 0.05);
    const [px0, py1] = this.toPx(b.x - s.x / 2, v1);
    const [px1, py0] = this.toPx(b.x + s.x / 2, v0);
    const c = this.ctx;
    c.save();
    c.strokeStyle = '#000';
    c.setLineDash([4, 2]);
    c.lineWidth = 1.5;
    c.strokeRect(px0, py1, Math.max(2, px1 - px0), Math.max(2, py0 - py1));
    c.restore();
    c.fillStyle = '#000';
    c.font = '11px sans-serif';
    c.textAlign = 'center';
    c.fillText('fire', (px0 + px1) / 2, MARGIN.top - 4);
  }

  /** Sensor marks: [{sensor, px, py}] for hit tests. */
  drawSensors() {
    const c = this.ctx;
    this.sensorMarks = [];
    // Temperature sensors last, on top: they make the field; the others share their places.
    const sensors = [...this.meta.sensors].sort((a, b) => (a.quantity === 'temperature') - (b.quantity === 'temperature'));
    for (const s of sensors) {
      const v = this.kind === 'plan' ? s.position_m.y : s.position_m.z;
      const [px, py] = this.toPx(s.position_m.x, v);
      this.sensorMarks.push({ sensor: s, px, py });
      c.beginPath();
      c.arc(px, py, 2.2, 0, 2 * Math.PI);
      c.fillStyle = s.quantity === 'temperature' ? '#fff' : '#000';
      c.strokeStyle = '#000';
      c.lineWidth = 0.8;
      c.fill();
      c.stroke();
    }
  }

  /** The sensor whose mark is within `radius` CSS pixels of (px, py), or null; the top one on ties. */
  sensorNear(px, py, radius = 6) {
    let best = null;
    let bestD = radius * radius;
    for (const m of this.sensorMarks || []) {
      const d = (m.px - px) ** 2 + (m.py - py) ** 2;
      if (d <= bestD) {
        best = m.sensor;
        bestD = d;
      }
    }
    return best;
  }

  drawAxes() {
    const c = this.ctx;
    c.fillStyle = '#111';
    c.font = '12px sans-serif';
    c.textAlign = 'center';
    c.textBaseline = 'top';
    const yBottom = MARGIN.top + this.plotH;
    for (const x of niceTicks(this.xLo, this.xHi, 10)) {
      const [px] = this.toPx(x, this.vLo);
      c.fillRect(px, yBottom, 1, 4);
      c.fillText(String(x), px, yBottom + 5);
    }
    c.textAlign = 'right';
    c.fillText('x (m from the x = 0 portal)', MARGIN.left + this.plotW, yBottom + 19);
    c.textBaseline = 'middle';
    for (const v of niceTicks(this.vLo, this.vHi, 4)) {
      const [, py] = this.toPx(this.xLo, v);
      c.fillRect(MARGIN.left - 4, py, 4, 1);
      c.fillText(String(v), MARGIN.left - 6, py);
    }
    c.save();
    c.translate(14, MARGIN.top + this.plotH / 2);
    c.rotate(-Math.PI / 2);
    c.textAlign = 'center';
    c.fillText(this.kind === 'plan' ? 'y (m)' : 'z (m)', 0, 0);
    c.restore();
    c.textAlign = 'left';
    c.textBaseline = 'alphabetic';
    c.font = 'bold 13px sans-serif';
    c.fillText(this.title, MARGIN.left, MARGIN.top - 8);
    c.font = '11px sans-serif';
    c.textAlign = 'right';
    const stretch = this.exaggeration();
    c.fillText(`${this.kind === 'plan' ? 'width' : 'height'} drawn ×${stretch.toFixed(0)}`, MARGIN.left + this.plotW, MARGIN.top - 8);
  }
}

// The scale's colours at 1,024 steps (finer than 8-bit colour can tell apart), made once per scale.
const tables = new Map();
function colourTable(scale) {
  const key = `${scale.field}:${scale.lo}:${scale.hi}`;
  let lut = tables.get(key);
  if (!lut) {
    lut = new Uint8ClampedArray(1024 * 3);
    for (let n = 0; n < 1024; n++) {
      const [r, g, b] = scale.colour(n / 1023);
      lut.set([r * 255, g * 255, b * 255], n * 3);
    }
    tables.set(key, lut);
  }
  return lut;
}

/** Draws a colour bar for a scale into a canvas: swatches, ticks, the field and its unit. */
export function drawColourBar(canvas, scale) {
  const dpr = window.devicePixelRatio || 1;
  const w = canvas.clientWidth || 600;
  const h = canvas.clientHeight || 48;
  canvas.width = Math.round(w * dpr);
  canvas.height = Math.round(h * dpr);
  const c = canvas.getContext('2d');
  c.setTransform(dpr, 0, 0, dpr, 0, 0);
  c.fillStyle = '#fff';
  c.fillRect(0, 0, w, h);
  const x0 = 62;
  const barW = w - x0 - 16;
  for (let i = 0; i < barW; i++) {
    const [r, g, b] = scale.colour(i / (barW - 1));
    c.fillStyle = `rgb(${r * 255},${g * 255},${b * 255})`;
    c.fillRect(x0 + i, 4, 1.5, 16);
  }
  c.strokeStyle = '#222';
  c.strokeRect(x0, 4, barW, 16);
  c.fillStyle = '#111';
  c.font = '12px sans-serif';
  c.textAlign = 'center';
  c.textBaseline = 'top';
  for (const v of niceTicks(scale.lo, scale.hi, 8)) {
    const px = x0 + normalise(v, scale.lo, scale.hi) * barW;
    c.fillRect(px, 20, 1, 4);
    c.fillText(String(v), px, 25);
  }
  c.textAlign = 'left';
  c.textBaseline = 'middle';
  c.font = 'bold 12px sans-serif';
  c.fillText(scale.unit, 8, 12);
}

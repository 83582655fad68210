// The route editor on the plan view, the dose along the route (DoseRequest) and the departure
// sweep (SweepRequest): the server's answers drawn and tabled, nothing computed here.
import { has } from './proto.js';
import { makeChart, chartPng, toCsv, download, COLOURS } from './charts.js';
import { fmtFed, fmtTime, fmtPos, el, table } from './format.js';

/** The height of a person's eyes and breath: 1.8 m full scale (1.8 / N at 1:N), half the tunnel's
 * height where that is lower (a small FDS case imported as full scale). */
export function eyeHeight(meta) {
  const eye = meta.scale === 'model' ? 1.8 / meta.scale_factor : 1.8;
  return Number((eye < meta.tunnel.height_m ? eye : meta.tunnel.height_m / 2).toPrecision(3));
}

export class Route {
  constructor(page) {
    this.page = page;
    this.waypoints = []; // [{x, y, z}]
    this.dose = null;
    this.sweep = null;
    this.metrics = { doseMs: [] };
    const $ = (id) => document.getElementById(id);
    this.$ = $;
    $('route-undo').onclick = () => this.edit(() => this.waypoints.pop());
    $('route-clear').onclick = () => this.edit(() => (this.waypoints.length = 0));
    $('dose-go').onclick = () => this.runDose();
    $('sweep-go').onclick = () => this.runSweep();
    $('dose-csv').onclick = () => this.doseCsv();
    $('dose-png').onclick = () => download(`${this.page.meta.name}-dose.png`, this.dosePng());
    $('sweep-csv').onclick = () => this.sweepCsv();
    $('sweep-png').onclick = () => download(`${this.page.meta.name}-sweep.png`, this.sweepPng());
  }

  reset(meta) {
    this.waypoints = [];
    this.dose = null;
    this.sweep = null;
    this.$('walk-z').value = String(eyeHeight(meta));
    this.$('dose-summary').innerHTML = '';
    this.$('sweep-summary').innerHTML = '';
    for (const id of ['dose-chart', 'cond-chart', 'sweep-chart']) this.$(id).innerHTML = '';
    for (const id of ['dose-csv', 'dose-png', 'sweep-csv', 'sweep-png']) this.$(id).disabled = true;
    this.list();
  }

  edit(change) {
    change();
    this.dose = null;
    this.list();
    this.page.redraw();
  }

  /** A plan-view click at tunnel (x, y). */
  add(x, y) {
    const z = Number(this.$('walk-z').value);
    this.edit(() => this.waypoints.push({ x: Number(x.toFixed(1)), y: Number(y.toFixed(2)), z }));
  }

  list() {
    const ol = this.$('waypoints');
    ol.innerHTML = '';
    for (const w of this.waypoints) ol.append(el('li', {}, fmtPos(w)));
  }

  request() {
    const meta = this.page.meta;
    return {
      experiment: meta.name,
      waypoints: this.waypoints.map((p) => ({ position_m: p })),
      speed_m_s: Number(this.$('walk-speed').value),
      start_time_s: meta.ignition_s + Number(this.$('walk-start').value),
      band_sigmas: 1, // as the CLI's default band
    };
  }

  async runDose() {
    if (this.waypoints.length < 1) return this.page.error('Click on the plan to place the route first.');
    this.page.error('');
    const started = performance.now();
    try {
      const reply = await this.page.client.request('dose_request', this.request());
      this.dose = reply;
      this.drawDose();
      this.page.redraw();
      await new Promise((r) => requestAnimationFrame(() => r()));
      const ms = performance.now() - started;
      this.metrics.doseMs.push(ms);
      this.$('dose-summary').dataset.ms = ms.toFixed(1);
      this.$('dose-summary').dataset.done = String(this.metrics.doseMs.length);
    } catch (e) {
      this.page.error(`dose: ${e.message}`);
    }
  }

  drawDose() {
    const d = this.dose;
    const ig = this.page.meta.ignition_s;
    const t = d.totals;
    const crossing = (c, id) => (c ? `${fmtTime(c.time_s - ig)} after ignition at ${fmtPos(c.position_m)}` : 'not reached');
    const rows = [
      ['FED (the largest part)', el('span', { class: t.fed >= 0.3 ? 'fed-high' : '', 'data-id': 'fed' }, fmtFed(t.fed))],
      ['governing part', t.governing, 'governing'],
      ['gas (CO, hypoxia)', fmtFed(t.gas), 'fed-gas'],
      ['CO₂', fmtFed(t.co2), 'fed-co2'],
      ['heat', fmtFed(t.heat), 'fed-heat'],
      ['FED 0.3 reached', crossing(has(d, 'fed_0_3') ? d.fed_0_3 : null), 'fed-0.3'],
      ['FED 1.0 reached', crossing(has(d, 'fed_1') ? d.fed_1 : null), 'fed-1'],
    ];
    if (has(d, 'band')) {
      const b = d.band;
      rows.push([`band (inputs moved by ${b.sigmas} error estimate)`, `FED low ${fmtFed(b.low.fed)}, expected ${fmtFed(t.fed)}, high ${fmtFed(b.high.fed)}`, 'band']);
      rows.push(['earliest FED 0.3 / 1.0', `${has(b, 'earliest_fed_0_3') ? fmtTime(b.earliest_fed_0_3.time_s - ig) : 'not reached'} / ${has(b, 'earliest_fed_1') ? fmtTime(b.earliest_fed_1.time_s - ig) : 'not reached'}`, 'earliest']);
    }
    const steps = d.steps;
    const last = steps[steps.length - 1];
    rows.push(['walk', `${fmtTime(steps[0].time_s - ig)} → ${fmtTime(last.time_s - ig)} after ignition, ${steps.length} sub-steps`]);
    const summary = this.$('dose-summary');
    summary.innerHTML = '';
    summary.append(table(rows));
    if (this.page.meta.scale === 'model') {
      summary.append(el('p', { class: 'warn' }, d.full_scale_time ? 'Model scale: the dose is integrated over full-scale time.' : 'Model scale: this walk was integrated over the model’s own time, not full scale.'));
    }
    if (d.data && d.data.live && d.data.reaches_s > d.data.until_s) {
      summary.append(el('p', { class: 'warn' }, `Live experiment: the walk reaches ${fmtTime(d.data.reaches_s - ig)}, beyond the data (${fmtTime(d.data.until_s - ig)}); the last data is held, which in a growing fire under-states the dose.`));
    }
    const x = steps.map((s) => s.time_s - ig);
    // A walk into the fire reaches FED in the tens: the axis stops at 1.5 so that 0.3 and 1.0 read.
    const maxFed = Math.max(...steps.map((s) => s.fed));
    const cut = maxFed > 1.5;
    const markers = [
      { axis: 'y', value: 0.3, label: 'FED 0.3', colour: '#e08000' },
      { axis: 'y', value: 1.0, label: 'FED 1.0', colour: '#b00020' },
    ];
    this.doseChart = makeChart(this.$('dose-chart'), {
      title: cut ? `FED along the walk (axis cut at 1.5; the walk ends at ${fmtFed(t.fed)})` : 'FED along the walk',
      xLabel: 's after ignition',
      series: [
        { label: 'FED', stroke: COLOURS.fed, width: 2.6, format: fmtFed },
        { label: 'gas', stroke: COLOURS.gas, format: fmtFed },
        { label: 'CO₂', stroke: COLOURS.co2, format: fmtFed },
        { label: 'heat', stroke: COLOURS.heat, format: fmtFed },
      ],
      axes: [{ label: 'FED (–)', range: cut ? [0, 1.5] : [0, Math.max(0.5, maxFed * 1.1)] }],
      markers,
    });
    this.doseChart.setData([x, steps.map((s) => s.fed), steps.map((s) => s.fed_gas), steps.map((s) => s.fed_co2), steps.map((s) => s.fed_heat)]);
    this.condChart = makeChart(this.$('cond-chart'), {
      title: 'Conditions along the walk',
      xLabel: 's after ignition',
      series: [
        { label: 'visibility (m)', stroke: COLOURS.vis, scale: 'm', format: (v) => v.toFixed(1) },
        { label: 'temperature (°C)', stroke: COLOURS.temp, scale: 'C', format: (v) => v.toFixed(1) },
      ],
      axes: [
        { label: 'visibility (m)', scale: 'm', range: [0, Math.max(1, this.page.meta.thresholds.max_visibility_m || 30)] },
        { label: 'temperature (°C)', scale: 'C', side: 1 },
      ],
    });
    this.condChart.setData([x, steps.map((s) => s.visibility_m), steps.map((s) => s.temperature_c)]);
    for (const id of ['dose-csv', 'dose-png']) this.$(id).disabled = false;
  }

  /** Plan overlay: the route, and where FED 0.3 and 1.0 are reached. */
  drawOnPlan(c, view) {
    if (this.waypoints.length === 0) return;
    c.save();
    c.strokeStyle = '#000';
    c.lineWidth = 2.5;
    c.beginPath();
    this.waypoints.forEach((w, i) => {
      const [px, py] = view.toPx(w.x, w.y);
      if (i === 0) c.moveTo(px, py);
      else c.lineTo(px, py);
    });
    c.stroke();
    c.font = 'bold 11px sans-serif';
    this.waypoints.forEach((w, i) => {
      const [px, py] = view.toPx(w.x, w.y);
      c.fillStyle = i === 0 ? '#0a0' : '#000';
      c.fillRect(px - 4, py - 4, 8, 8);
      c.fillStyle = '#000';
      c.fillText(String(i + 1), px + 6, py - 6);
    });
    const d = this.dose;
    if (d) {
      const ig = this.page.meta.ignition_s;
      for (const [key, colour, label] of [['fed_0_3', '#e08000', 'FED 0.3'], ['fed_1', '#b00020', 'FED 1.0']]) {
        if (!has(d, key)) continue;
        const p = d[key].position_m;
        const [px, py] = view.toPx(p.x, p.y);
        c.beginPath();
        c.arc(px, py, 7, 0, 2 * Math.PI);
        c.fillStyle = colour;
        c.fill();
        c.strokeStyle = '#fff';
        c.lineWidth = 2;
        c.stroke();
        const text = `${label} at ${fmtTime(d[key].time_s - ig)}`;
        const ty = key === 'fed_1' ? py + 18 : py - 11;
        c.strokeStyle = '#fff';
        c.lineWidth = 3;
        c.strokeText(text, px + 9, ty);
        c.fillStyle = '#000';
        c.fillText(text, px + 9, ty);
      }
    }
    c.restore();
  }

  doseCsv() {
    const ig = this.page.meta.ignition_s;
    const rows = this.dose.steps.map((s) => [s.time_s, s.time_s - ig, s.position_m.x, s.position_m.y, s.position_m.z, s.temperature_c, s.o2_pct, s.co_ppm, s.co2_pct, s.optical_density_per_m, s.visibility_m, s.fed_gas, s.fed_co2, s.fed_heat, s.fed]);
    const header = ['t_s', 't_since_ignition_s', 'x_m', 'y_m', 'z_m', 'temperature_c', 'o2_pct', 'co_ppm', 'co2_pct', 'optical_density_per_m', 'visibility_m', 'fed_gas', 'fed_co2', 'fed_heat', 'fed'];
    download(`${this.page.meta.name}-dose.csv`, toCsv(header, rows));
  }

  dosePng() {
    const t = this.dose.totals;
    const meta = this.page.meta;
    const r = this.request();
    const lines = [
      `${this.waypoints.length} waypoints at ${r.speed_m_s} m/s, leaving ${fmtTime(r.start_time_s - meta.ignition_s)} after ignition`,
      `FED ${fmtFed(t.fed)} (gas ${fmtFed(t.gas)}, CO₂ ${fmtFed(t.co2)}, heat ${fmtFed(t.heat)}), governed by ${t.governing}`,
    ];
    return chartPng([this.doseChart, this.condChart], `${meta.title} — dose along the route`, lines);
  }

  async runSweep() {
    if (this.waypoints.length < 1) return this.page.error('Click on the plan to place the route first.');
    this.page.error('');
    const meta = this.page.meta;
    const ig = meta.ignition_s;
    const base = this.request();
    const req = {
      experiment: meta.name,
      waypoints: base.waypoints,
      speed_m_s: base.speed_m_s,
      from_s: ig + Number(this.$('sweep-from').value),
      to_s: ig + Number(this.$('sweep-to').value),
      every_s: Number(this.$('sweep-every').value),
      band_sigmas: 1,
    };
    try {
      this.sweep = await this.page.client.request('sweep_request', req);
    } catch (e) {
      return this.page.error(`sweep: ${e.message}`);
    }
    const s = this.sweep;
    const safe = has(s, 'latest_safe_start_s') ? `${fmtTime(s.latest_safe_start_s - ig)} after ignition` : 'none: the first departure already reaches FED 0.3';
    const safeHigh = has(s, 'latest_safe_start_high_s') ? `${fmtTime(s.latest_safe_start_high_s - ig)} after ignition` : 'none';
    const summary = this.$('sweep-summary');
    summary.innerHTML = '';
    summary.append(table([
      ['latest safe departure (FED stays below 0.3)', safe, 'latest-safe'],
      ['the same with every input at its error estimate’s unsafe side', safeHigh, 'latest-safe-high'],
      ['departures', `${s.departures.length}, every ${req.every_s} s; ${s.departures.filter((d) => !has(d, 't_fed_0_3_s')).length} never reach FED 0.3 (no point on the curve)`],
    ]));
    const x = s.departures.map((d) => d.start_s - ig);
    const after = (d, k) => (has(d, k) ? d[k] - d.start_s : null);
    this.sweepChart = makeChart(this.$('sweep-chart'), {
      title: 'Time from departure until FED is reached',
      xLabel: 'departure, s after ignition',
      series: [
        { label: 'to FED 0.3 (s)', stroke: '#e08000', points: true, format: (v) => v.toFixed(1) },
        { label: 'to FED 1.0 (s)', stroke: '#b00020', points: true, format: (v) => v.toFixed(1) },
        { label: 'to FED 0.3, unsafe side (s)', stroke: '#e08000', dash: [4, 4], format: (v) => v.toFixed(1) },
      ],
      axes: [{ label: 's after departure' }],
      markers: [{ axis: 'x', value: has(s, 'latest_safe_start_s') ? s.latest_safe_start_s - ig : null, label: 'latest safe departure', colour: '#0a6' }],
    });
    this.sweepChart.setData([x, s.departures.map((d) => after(d, 't_fed_0_3_s')), s.departures.map((d) => after(d, 't_fed_1_s')), s.departures.map((d) => after(d, 'earliest_t_fed_0_3_s'))]);
    for (const id of ['sweep-csv', 'sweep-png']) this.$(id).disabled = false;
  }

  sweepCsv() {
    const ig = this.page.meta.ignition_s;
    const opt = (d, k) => (has(d, k) ? d[k] : '');
    const rows = this.sweep.departures.map((d) => [d.start_s, d.start_s - ig, opt(d, 't_fed_0_3_s'), opt(d, 't_fed_1_s'), opt(d, 'earliest_t_fed_0_3_s'), opt(d, 'earliest_t_fed_1_s')]);
    download(`${this.page.meta.name}-sweep.csv`, toCsv(['start_s', 'start_since_ignition_s', 't_fed_0_3_s', 't_fed_1_s', 'earliest_t_fed_0_3_s', 'earliest_t_fed_1_s'], rows));
  }

  sweepPng() {
    const s = this.sweep;
    const ig = this.page.meta.ignition_s;
    const lines = [`latest safe departure: ${has(s, 'latest_safe_start_s') ? `${fmtTime(s.latest_safe_start_s - ig)} after ignition` : 'none'}`];
    return chartPng(this.sweepChart, `${this.page.meta.title} — departure sweep`, lines);
  }
}

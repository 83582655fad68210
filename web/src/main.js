// The page: connects to the server's /ws, lists the experiments, and for the chosen one shows its
// metadata, the plan and side sections on the server's playback clock, the route dose and sweep,
// sight distances and sensor series. window.tsPage exposes the state and timings the browser test
// reads (tests/browser/); the page works the same without anyone reading it.
import './style.css';
import { Client, defaultSocketUrl } from './client.js';
import { Scenes } from './scenes.js';
import { SectionView, drawColourBar } from './section_view.js';
import { fieldScale, FIELD_NAMES } from './colour.js';
import { playheadAt, keyframeIndexAt } from './playback.js';
import { Route, eyeHeight } from './route.js';
import { makeChart } from './charts.js';
import { fmtTime, fmtPos, el, table, unitText } from './format.js';
import { has } from './proto.js';

const $ = (id) => document.getElementById(id);

class Page {
  constructor() {
    this.meta = null;
    this.metrics = { passed: 0, drawnOnTime: 0, dropped: 0, framesDrawn: 0 };
    this.plan = new SectionView($('plan'), 'plan');
    this.side = new SectionView($('side'), 'side');
    this.route = new Route(this);
    this.plan.overlays.push((c, v) => this.route.drawOnPlan(c, v));
    this.side.overlays.push((c, v) => this.drawSight(c, v));
    this.sight = null;
    this.drawn = { plan: '', side: '' };
    for (const f of FIELD_NAMES) $('field').append(el('option', { value: f }, fieldScale(f, {}).label));
    $('connect-form').onsubmit = (e) => {
      e.preventDefault();
      this.connect();
    };
    $('field').onchange = () => this.respec();
    $('plan-z').onchange = () => this.respec();
    $('side-y').onchange = () => this.respec();
    $('play').onclick = () => this.togglePlay();
    $('speed').onchange = () => this.scenes.playback({ speed: Number($('speed').value) });
    $('seek').oninput = () => this.seek();
    $('seek').onpointerdown = () => (this.dragging = true);
    window.addEventListener('pointerup', () => (this.dragging = false));
    $('join').onclick = () => this.join();
    $('own').onclick = () => this.select(this.meta.name);
    $('plan').onclick = (e) => this.planClick(e);
    $('side').onclick = (e) => this.sideClick(e);
    $('plan').onmousemove = (e) => this.readout(e, this.plan, 'plan-readout');
    $('side').onmousemove = (e) => this.readout(e, this.side, 'side-readout');
    $('sensor-select').onchange = () => this.series($('sensor-select').value);
    window.addEventListener('resize', () => this.layout());
    requestAnimationFrame(() => this.tick());
  }

  error(text) {
    $('error').textContent = text;
  }

  status(text) {
    $('conn-status').textContent = text;
  }

  async connect() {
    if (this.client) this.client.close();
    this.error('');
    const client = new Client(window.tsSocketUrl || defaultSocketUrl(window.location));
    this.client = client;
    this.status('connecting…');
    try {
      const hello = await client.connect($('token').value);
      performance.mark('ts-hello');
      this.hello = hello;
      if (hello.role === 'none') {
        this.status('connected, no access');
        this.error('This server needs a read token: enter it above and connect.');
        $('token').focus();
        client.close();
        return;
      }
      this.status(`connected to ${hello.server_version} as ${hello.role}`);
      client.onClose((why) => this.client === client && (this.status('disconnected'), this.error(`The connection closed: ${why}`)));
      // The clock matters from the first scene on; the list need not wait for it.
      this.synced = client.syncClock(8);
      clearInterval(this.clockTimer);
      this.clockTimer = setInterval(() => client.syncClock(4).catch(() => {}), 10000);
      this.scenes = new Scenes(client);
      this.scenes.onState = () => this.showSession();
      await this.list();
    } catch (e) {
      this.status('not connected');
      this.error(e.message);
    }
  }

  async list() {
    const reply = await this.client.request('list_experiments_request', {});
    const body = $('experiments').querySelector('tbody');
    body.innerHTML = '';
    for (const x of reply.experiments) {
      const tr = el('tr', { 'data-name': x.name }, el('td', {}, x.name), el('td', {}, x.title), el('td', {}, x.scale), el('td', {}, x.sensor_count), el('td', {}, `${(x.start_time_s - x.ignition_s).toFixed(0)} to ${(x.end_time_s - x.ignition_s).toFixed(0)} s after ignition${x.live ? ' (live, growing)' : ''}`));
      tr.onclick = () => this.select(x.name);
      body.append(tr);
    }
    this.experiments = reply.experiments;
    performance.mark('ts-listed');
    if (reply.experiments.length === 0) this.error('The server holds no experiments.');
    else await this.select(reply.experiments[0].name);
  }

  async metadata(name) {
    return this.client.request('get_metadata_request', { experiment: name });
  }

  async select(name) {
    try {
      await this.scenes.closeAll();
      const meta = await this.metadata(name);
      this.useMeta(meta);
      performance.mark('ts-metadata');
      await this.synced;
      await this.scenes.openOwn(...this.sectionArgs());
      performance.mark('ts-scenes-open');
    } catch (e) {
      this.error(`${name}: ${e.message}`);
    }
  }

  useMeta(meta) {
    this.meta = meta;
    for (const tr of $('experiments').querySelectorAll('tbody tr')) tr.classList.toggle('selected', tr.dataset.name === meta.name);
    for (const id of ['metadata-panel', 'sections-panel', 'route-panel', 'sensor-panel']) $(id).hidden = false;
    this.showMeta(meta);
    $('plan-z').value = String(eyeHeight(meta));
    $('plan-z').max = String(meta.tunnel.height_m);
    $('side-y').value = String(meta.fire.base_centre_m.y);
    $('seek').min = String(meta.start_time_s - meta.ignition_s);
    $('seek').max = String(meta.end_time_s - meta.ignition_s);
    $('sweep-to').value = String(Math.round(Math.min(1200, meta.end_time_s - meta.ignition_s)));
    this.route.reset(meta);
    this.sight = null;
    $('visibility').innerHTML = '';
    this.plan.setGeometry(meta);
    this.side.setGeometry(meta);
    this.plan.frame = this.side.frame = null;
    this.drawn = { plan: '', side: '' };
    const select = $('sensor-select');
    select.innerHTML = '';
    for (const s of meta.sensors) select.append(el('option', { value: s.id }, `${s.id} (${s.quantity}, ${fmtPos(s.position_m)})`));
    this.layout();
  }

  showMeta(m) {
    $('meta-title').textContent = `${m.name}: ${m.title}`;
    const t = m.tunnel;
    const f = m.fire;
    const v = m.ventilation;
    const kinds = {};
    for (const s of m.sensors) kinds[s.kind] = (kinds[s.kind] || 0) + 1;
    const peak = has(f, 'peak_hrr_kw') ? (f.peak_hrr_kw >= 1000 ? `${(f.peak_hrr_kw / 1000).toFixed(1)} MW` : `${f.peak_hrr_kw.toFixed(1)} kW`) : 'unknown';
    const dl = $('metadata');
    dl.innerHTML = '';
    const rows = [
      ['Scale', m.scale === 'model' ? `model, 1:${m.scale_factor}` : 'full'],
      ['Tunnel', `${t.length_m.toFixed(1)} m long × ${t.width_m.toFixed(1)} m wide × ${t.height_m.toFixed(1)} m high (${t.cross_section})`],
      ['Fire', `at x = ${f.base_centre_m.x.toFixed(1)} m, ${f.size_m.x.toFixed(1)} × ${f.size_m.y.toFixed(1)} × ${f.size_m.z.toFixed(1)} m, nominal peak ${peak}`],
      ['Ventilation', `${v.kind}${has(v, 'velocity_m_s') ? `, ${v.velocity_m_s.toFixed(2)} m/s` : ''} towards ${v.direction}`],
      ['Sensors', `${m.sensors.length}: ${Object.entries(kinds).map(([k, n]) => `${n} ${k.replace(/_/g, ' ')}`).join(', ')}`],
      ['Record', `${fmtTime(m.start_time_s - m.ignition_s)} to ${fmtTime(m.end_time_s - m.ignition_s)} after ignition (ignition at experiment time ${m.ignition_s.toFixed(1)} s); ${m.keyframe_times_s.length} sample times`],
      ['Thresholds', `flame above ${m.thresholds.fire_temperature_c} °C; visibility S = ${m.thresholds.visibility_factor}/K, capped at ${m.thresholds.max_visibility_m} m; ambient ${m.ambient_temperature_c} °C`],
    ];
    if (m.live && m.live.live) rows.push(['Live', `still recording; data up to ${fmtTime(m.live.readings_until_s - m.ignition_s)}`]);
    for (const [k, val] of rows) dl.append(el('dt', {}, k), el('dd', {}, val));
    $('meta-description').textContent = m.description;
    $('meta-source').textContent = m.source;
  }

  layout() {
    this.plan.resize();
    this.side.resize();
    this.drawn = { plan: '', side: '' };
    this.redraw();
    if (this.meta) drawColourBar($('colour-bar'), this.scale());
  }

  scale() {
    return fieldScale($('field').value, this.meta.ranges);
  }

  redraw() {
    this.plan.draw();
    this.side.draw();
  }

  async respec() {
    if (!this.meta) return;
    this.drawn = { plan: '', side: '' };
    drawColourBar($('colour-bar'), this.scale());
    try {
      await this.scenes.update(...this.sectionArgs());
    } catch (e) {
      this.error(e.message);
    }
  }

  /** What the sections show: [meta, field, plan height z, side position y]. */
  sectionArgs() {
    return [this.meta, $('field').value, Number($('plan-z').value), Number($('side-y').value)];
  }

  playhead() {
    return playheadAt(this.scenes && this.scenes.state, this.client ? this.client.serverNow() : 0);
  }

  togglePlay() {
    const s = this.scenes.state;
    this.scenes.playback({ play: !(s && s.playing) }).catch((e) => this.error(e.message));
  }

  /** One seek in flight at a time; the slider's latest value goes when it is answered. */
  seek() {
    if (this.seekPending) return;
    this.seekPending = true;
    const value = $('seek').value;
    this.scenes
      .playback({ seek_s: this.meta.ignition_s + Number(value) })
      .catch((e) => this.error(e.message))
      .finally(() => {
        this.seekPending = false;
        if ($('seek').value !== value) this.seek();
      });
  }

  async join() {
    const name = $('join-name').value.trim();
    if (!name) return;
    try {
      await this.scenes.follow(name, async (experiment) => {
        this.useMeta(await this.metadata(experiment));
        return this.sectionArgs();
      });
    } catch (e) {
      this.error(`session ${name}: ${e.message}`);
    }
  }

  showSession() {
    const sc = this.scenes;
    const info = sc.sessionInfo;
    const members = info ? info.members : 1;
    $('session-info').textContent = sc.leading ? `Leading session “${sc.session}” (${members} member${members === 1 ? '' : 's'}): others can follow it by this name.` : `Following session “${sc.session}” (${members} members): its lead moves the clock.`;
    for (const id of ['play', 'speed', 'seek']) $(id).disabled = !sc.leading;
    $('own').hidden = sc.leading;
    const s = sc.state;
    if (!s) return;
    $('play').textContent = s.playing ? '❚❚ Pause' : '▶ Play';
    if ([...$('speed').options].some((o) => Number(o.value) === s.speed)) $('speed').value = String(s.speed);
  }

  /** Each animation frame: the playhead from the server's clock, the keyframe at it drawn. */
  tick() {
    requestAnimationFrame(() => this.tick());
    if (!this.meta || !this.scenes || !this.scenes.state) return;
    const s = this.scenes.state;
    const t = this.playhead();
    const ig = this.meta.ignition_s;
    $('seek').max = String(s.end_s - ig); // a live record grows
    if (!this.seekPending && !this.dragging) $('seek').value = String(t - ig);
    let frameTime = null;
    for (const kind of ['plan', 'side']) {
      const scene = this.scenes.byKind[kind];
      // The scenes of the experiment before are still open while another one's metadata arrives.
      if (!scene || scene.experiment !== this.meta.name || scene.times.length === 0) continue;
      const index = keyframeIndexAt(scene.times, t);
      const frame = scene.frames.get(index);
      if (kind === 'plan' && index !== this.lastIndex) {
        if (s.playing && this.lastIndex !== undefined) {
          // Keyframes the playhead jumped over between two animation frames were never shown:
          // they count as dropped (a wrap-around of a looping clock counts as one step).
          const jump = Math.abs(index - this.lastIndex);
          const steps = s.loop && Math.sign(index - this.lastIndex) !== Math.sign(s.speed) ? 1 : jump;
          this.metrics.passed += steps;
          this.metrics.dropped += steps - 1;
          if (frame) {
            this.metrics.drawnOnTime++;
            // How long before the playhead reached it the keyframe was there.
            const lead = performance.now() - frame.arrived;
            this.metrics.minLeadMs = Math.min(this.metrics.minLeadMs ?? Infinity, lead);
          }
          else this.metrics.dropped++;
        }
        this.lastIndex = index;
      }
      // A frame is drawn with the scale of its own field, so a frame of the spec before a change
      // of field never shows in the new field's colours.
      const key = frame && `${frame.version}:${index}`;
      if (frame && this.drawn[kind] !== key) {
        const view = this[kind];
        const scale = fieldScale(frame.field, this.meta.ranges);
        const where = kind === 'plan' ? `plan at z = ${scene_pos(kind)} m` : `side at y = ${scene_pos(kind)} m`;
        const drawStart = performance.now();
        view.setFrame(frame.grid, frame.values, scale, `${scale.label} (${scale.unit}), ${where}, frame at ${fmtTime(frame.time_s - ig)} after ignition`);
        this.drawn[kind] = key;
        $(`${kind}-readout`).textContent = ''; // it read the frame before
        this.metrics.framesDrawn++;
        this.metrics.maxDrawMs = Math.max(this.metrics.maxDrawMs || 0, performance.now() - drawStart);
        if (this.metrics.framesDrawn === 2) performance.mark('ts-heat-maps');
      }
      if (frame) frameTime = frame.time_s;
    }
    $('clock').textContent = `${fmtTime(t - ig)} after ignition · ${s.playing ? `playing ${s.speed}×` : 'paused'}${frameTime != null ? ` · frame ${fmtTime(frameTime - ig)}` : ''}`;
    $('clock').dataset.t = String(t - ig);
  }

  planClick(e) {
    const p = this.plan.fromPx(e.offsetX, e.offsetY);
    if (p) this.route.add(p[0], p[1]);
  }

  async sideClick(e) {
    const sensor = this.side.sensorNear(e.offsetX, e.offsetY);
    if (sensor) return this.series(sensor.id);
    const p = this.side.fromPx(e.offsetX, e.offsetY);
    if (!p) return;
    const [dx, dy, dz] = $('sight-dir').value.split(',').map(Number);
    const from = { x: p[0], y: Number($('side-y').value), z: p[1] };
    const t = this.playhead();
    try {
      const r = await this.client.request('visibility_request', { experiment: this.meta.name, time_s: t, from_m: from, direction: { x: dx, y: dy, z: dz }, method: '', fixed_step_m: 0 });
      this.sight = { from, reply: r, t };
      const ig = this.meta.ignition_s;
      const box = $('visibility');
      box.innerHTML = '';
      box.append(table([
        ['Sight distance', `${r.distance_m.toFixed(1)} m${r.full_scale ? ' (full scale)' : ''}`, 'sight-distance'],
        ['ended by', SIGHT_REASONS[r.reason] || r.reason, 'sight-reason'],
        ['from', `${fmtPos(from)}, looking ${$('sight-dir').selectedOptions[0].textContent}`],
        ['to', fmtPos(r.end_m)],
        ['at', `${fmtTime(t - ig)} after ignition; optical depth ${r.optical_depth.toFixed(3)}`],
      ]));
      this.side.draw();
    } catch (err) {
      this.error(`sight distance: ${err.message}`);
    }
  }

  drawSight(c, view) {
    if (!this.sight) return;
    const { from, reply } = this.sight;
    const [x0, y0] = view.toPx(from.x, from.z);
    const [x1, y1] = view.toPx(reply.end_m.x, reply.end_m.z);
    c.save();
    c.strokeStyle = '#000';
    c.lineWidth = 3;
    c.beginPath();
    c.moveTo(x0, y0);
    c.lineTo(x1, y1);
    c.stroke();
    c.strokeStyle = '#fff';
    c.lineWidth = 1.2;
    c.stroke();
    c.fillStyle = '#000';
    c.beginPath();
    c.arc(x0, y0, 4, 0, 2 * Math.PI);
    c.fill();
    c.font = 'bold 11px sans-serif';
    const label = `sees ${reply.distance_m.toFixed(1)} m`;
    c.strokeStyle = '#fff';
    c.lineWidth = 3;
    c.strokeText(label, Math.min(x0, x1), Math.min(y0, y1) - 8);
    c.fillText(label, Math.min(x0, x1), Math.min(y0, y1) - 8);
    c.restore();
  }

  readout(e, view, id) {
    const p = view.fromPx(e.offsetX, e.offsetY);
    if (!p || !view.frame) return ($(id).textContent = '');
    const v = view.valueAt(p[0], p[1]);
    const scale = view.frame.scale;
    $(id).textContent = `x ${p[0].toFixed(1)} m, ${view.kind === 'plan' ? 'y' : 'z'} ${p[1].toFixed(2)} m: ${Number.isFinite(v) ? `${v.toPrecision(4)} ${scale.unit}` : 'unknown'} (server's frame)`;
  }

  async series(id) {
    $('sensor-select').value = id;
    try {
      const r = await this.client.request('sensor_series_request', { experiment: this.meta.name, sensor_id: id });
      const ig = this.meta.ignition_s;
      const values = Array.from(r.values, (v) => (Number.isFinite(v) ? v : null));
      const missing = values.filter((v) => v == null).length;
      $('sensor-summary').innerHTML = '';
      $('sensor-summary').append(table([
        ['Sensor', `${r.id}: ${r.kind.replace(/_/g, ' ')}, ${r.quantity} in ${unitText(r.unit)}, at ${fmtPos(r.position_m)}`, 'sensor-id'],
        ['Samples', `${r.times_s.length} (${missing} missing)`],
      ]));
      const chart = makeChart($('sensor-chart'), {
        title: `${r.id} (${r.quantity}, ${unitText(r.unit)})`,
        xLabel: 's after ignition',
        series: [{ label: `${r.quantity} (${unitText(r.unit)})`, stroke: '#1f4e9c', points: true, format: (v) => v.toFixed(2) }],
        axes: [{ label: `${r.quantity} (${unitText(r.unit)})` }],
        markers: [{ axis: 'x', value: this.playhead() - ig, label: 'playhead', colour: '#888' }],
      });
      chart.setData([Array.from(r.times_s, (t) => t - ig), values]);
      this.sensorChart = chart;
      $('sensor-panel').scrollIntoView({ block: 'nearest' });
    } catch (e) {
      this.error(`sensor ${id}: ${e.message}`);
    }
  }
}

const SIGHT_REASONS = {
  threshold: 'smoke: the optical depth reached the visibility factor',
  cap: 'nothing: clear up to the experiment’s visibility cap',
  wall: 'a wall',
  ceiling: 'the ceiling',
  road: 'the road',
  portal: 'a portal',
};

function scene_pos(kind) {
  return kind === 'plan' ? $('plan-z').value : $('side-y').value;
}

performance.mark('ts-script');
const page = new Page();
window.tsPage = page;
page.connect();

// The two sections the page shows (plan and side) as server scenes on one shared-session clock.
// By default the page leads a session of its own (so both sections move together and others may
// follow it); joining another session makes the page a follower of that session's clock
// (proto/README.md, "Scenes", "Playback", "Shared sessions").
import { Axis, Follow, Encoding, float32s, num } from './proto.js';
import { newerState } from './playback.js';

const MAX_CACHED = 400; // keyframes kept per scene; a long record drops the oldest-used

export class Scenes {
  constructor(client) {
    this.client = client;
    this.scenes = new Map(); // scene_id -> {kind, version, times, frames: Map(index -> frame)}
    this.early = new Map(); // scene_id -> keyframes that came before the scene's OpenSceneReply
    this.highestId = 0;
    this.byKind = {};
    this.state = null;
    this.session = '';
    this.leading = false;
    this.onState = () => {};
    client.onPush('keyframe', (k) => this.keyframe(k));
    client.onPush('session_state', (s) => this.sessionState(s));
    client.onPush('scene_extended', (e) => this.extended(e));
  }

  /** The specs of the plan (z = planZ) and side (y = sideY) sections of `field`. */
  specs(meta, field, planZ, sideY) {
    const t = meta.tunnel;
    const nx = Math.max(50, Math.min(800, Math.round(t.length_m / 1.5) + 1));
    const across = 25;
    const base = { experiment: meta.name, fields: [field], encoding: Encoding.ENCODING_FLOAT32, method: '' };
    return {
      plan: { ...base, plane: { axis: Axis.AXIS_Z, position_m: planZ }, nx, ny: across, nz: 1 },
      side: { ...base, plane: { axis: Axis.AXIS_Y, position_m: sideY }, nx, ny: 1, nz: across },
    };
  }

  /** Leads a new session of this page's own on `meta`'s experiment and opens both sections. */
  async openOwn(meta, field, planZ, sideY) {
    await this.closeAll();
    const name = `web-${Array.from(crypto.getRandomValues(new Uint8Array(4)), (b) => b.toString(16).padStart(2, '0')).join('')}`;
    const reply = await this.client.request('join_session_request', {
      session: name,
      experiment: meta.name,
      lead: true,
      follow: Follow.FOLLOW_CLOCK,
    });
    this.joined(name, reply);
    await this.openScenes(meta, field, planZ, sideY);
  }

  /** Follows the clock of session `name`; `prepare(experiment)` resolves with the section
   * arguments [meta, field, planZ, sideY] for the session's experiment. */
  async follow(name, prepare) {
    await this.closeAll();
    const reply = await this.client.request('join_session_request', { session: name, experiment: '', lead: false, follow: Follow.FOLLOW_CLOCK });
    this.joined(name, reply);
    await this.openScenes(...(await prepare(reply.state.experiment)));
  }

  joined(name, reply) {
    this.session = name;
    this.leading = reply.leading;
    this.memberId = num(reply.member_id);
    this.state = reply.state.playback;
    this.sessionInfo = reply.state;
    this.onState();
  }

  async openScenes(meta, field, planZ, sideY) {
    const specs = this.specs(meta, field, planZ, sideY);
    // Both at once, so the server computes their first keyframes side by side. Each scene is
    // registered as its own reply is handled (a microtask, before the next message): its first
    // keyframes may follow its reply before the other reply comes.
    const open = (kind) =>
      this.client.request('open_scene_request', { spec: specs[kind], session: this.session, lookahead_s: 4 }).then((reply) => {
        const scene = { kind, experiment: meta.name, id: reply.scene_id, version: num(reply.spec_version), times: reply.keyframe_times_s.slice(), frames: new Map() };
        this.scenes.set(reply.scene_id, scene);
        this.byKind[kind] = scene;
        this.highestId = Math.max(this.highestId, reply.scene_id);
        this.state = newerState(this.state, reply.playback);
        const early = this.early.get(reply.scene_id) || [];
        this.early.delete(reply.scene_id);
        this.earlyKeyframes = (this.earlyKeyframes || 0) + early.length;
        for (const k of early) this.keyframe(k);
      });
    await Promise.all([open('plan'), open('side')]);
    this.onState();
  }

  /** Moves both sections to another field or plane position (UpdateSceneRequest). */
  async update(meta, field, planZ, sideY) {
    const specs = this.specs(meta, field, planZ, sideY);
    for (const scene of this.scenes.values()) scene.frames.clear();
    for (const kind of ['plan', 'side']) {
      const scene = this.byKind[kind];
      if (!scene) continue;
      const reply = await this.client.request('update_scene_request', { scene_id: scene.id, spec: specs[kind] });
      if (num(reply.spec_version) > scene.version) {
        scene.version = num(reply.spec_version);
        scene.frames.clear();
      }
    }
  }

  async closeAll() {
    for (const scene of this.scenes.values()) {
      await this.client.request('close_scene_request', { scene_id: scene.id }).catch(() => {});
    }
    this.scenes.clear();
    this.byKind = {};
    if (this.session) await this.client.request('leave_session_request', { session: this.session }).catch(() => {});
    this.session = '';
    this.leading = false;
    this.state = null;
  }

  /** A playback action on the session's clock, e.g. {play: true}, {speed: 4}, {seek_s: 600}. */
  async playback(action) {
    const reply = await this.client.request('playback_request', { session: this.session, ...action });
    this.state = newerState(this.state, reply.playback);
    this.onState();
    return reply.playback;
  }

  keyframe(k) {
    const scene = this.scenes.get(k.scene_id);
    if (!scene && k.scene_id > this.highestId) {
      // A scene being opened: its first keyframes may overtake its reply (they are what a paused
      // clock gets, and are not sent again). Kept until the reply comes, a few at most.
      const list = this.early.get(k.scene_id) || [];
      if (list.length < 16) list.push(k);
      this.early.set(k.scene_id, list);
      return;
    }
    if (!scene || num(k.spec_version) < scene.version) return; // closed or stale: drop it
    if (num(k.spec_version) > scene.version) {
      // The new spec's keyframes may overtake its UpdateSceneReply.
      scene.version = num(k.spec_version);
      scene.frames.clear();
    }
    const field = k.fields[0];
    scene.frames.delete(k.index);
    scene.frames.set(k.index, { index: k.index, version: scene.version, time_s: k.time_s, grid: k.grid, field: field.name, unit: field.unit, values: float32s(field.values), arrived: performance.now() });
    if (scene.frames.size > MAX_CACHED) scene.frames.delete(scene.frames.keys().next().value);
  }

  sessionState(s) {
    if (s.name !== this.session) return;
    this.sessionInfo = s;
    if (s.playback) this.state = newerState(this.state, s.playback);
    this.leading = num(s.lead_member_id) === this.memberId;
    this.onState();
  }

  extended(e) {
    const scene = this.scenes.get(e.scene_id);
    if (!scene) return;
    scene.times.splice(e.first_index, scene.times.length - e.first_index, ...e.keyframe_times_s);
    if (e.playback) this.state = newerState(this.state, e.playback);
    this.onState();
  }
}

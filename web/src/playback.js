// The experiment time a PlaybackState gives at a server time (proto/README.md, "Playback"): the
// same formula the server uses, so the page's playhead is the server's.
export function playheadAt(state, serverNow) {
  if (!state) return 0;
  if (state.live) return state.end_s;
  if (!state.playing) return state.time_s;
  const t = state.time_s + state.speed * (serverNow - state.server_time_s);
  const lo = state.start_s;
  const hi = state.end_s;
  if (t >= lo && t <= hi) return t;
  if (!state.loop || hi <= lo) return Math.min(hi, Math.max(lo, t));
  const span = hi - lo;
  return lo + ((((t - lo) % span) + span) % span);
}

/** The index of the last keyframe time at or before t (0 before the first). */
export function keyframeIndexAt(times, t) {
  let lo = 0;
  let hi = times.length - 1;
  if (hi < 0 || t <= times[0]) return 0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/** Keeps the newer of two clock states (by version), as pushes and replies may cross. */
export function newerState(current, next) {
  if (!next) return current;
  if (!current) return next;
  return Number(next.version) >= Number(current.version) ? next : current;
}

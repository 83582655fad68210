// How the page writes numbers: with their units, times as time since ignition. The digits follow
// the CLI's readable output (FED to 4 decimals, times to 0.1 s) so the two can be read side by side.
export const fmtFed = (v) => v.toFixed(4);
export const fmtTime = (sinceIgnition) => `${sinceIgnition.toFixed(1)} s`;
/** The server's unit names as people write them ("C" is degrees Celsius). */
export const unitText = (u) => (u === 'C' ? '°C' : u);
export const fmtPos = (p) => `(${p.x.toFixed(1)}, ${p.y.toFixed(1)}, ${p.z.toFixed(1)}) m`;

export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('data-')) e.setAttribute(k, v);
    else e[k] = v;
  }
  for (const c of children) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return e;
}

/** A two-column table of [label, value, raw?] rows; `raw` goes into data-value for scripts. */
export function table(rows) {
  return el('table', {}, ...rows.map(([label, value, id]) => el('tr', {}, el('td', {}, label), el('td', id ? { 'data-id': id } : {}, value))));
}

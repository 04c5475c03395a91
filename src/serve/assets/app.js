// shadelab serve: the page. It shows what the API returns and nothing else: every picture
// and every number is computed by the server with the library (no lighting here). The state
// lives in the URL, so a set-up can be shared by copying the address.
'use strict';

const $ = (id) => document.getElementById(id);
const SHADED = ['flat', 'gouraud', 'phong'];
const TITLES = { flat: 'Flat', gouraud: 'Gouraud', phong: 'Phong', reference: 'Analytic reference' };

// ---------------------------------------------------------------------------------------
// State

const state = {
  object: 'default', tessellation: null, width: 512, height: 512, model: 'phong',
  precision: 'f64', interpolation: 'linear', ka: '0.1', kd: '0.7,0.5,0.3', ks: '0.5', n: '32',
  ia: '1', lights: [], specular: 'phong', viewer: 'local', wireframe: false, normals: 'none',
  overlay: 'none', fix: 'none', x: null, y: null, incidence: 45,
};
let info = { reference: true, tessellation: true, material_of: '', camera: null };
let objects = [];
let selectedLight = 0;
let pixelModel = 'phong';

// ---------------------------------------------------------------------------------------
// Numbers and colours (display only)

function fmt(v) {
  if (v === null || v === undefined || Number.isNaN(v)) return '—';
  const s = Number(v).toFixed(5);
  return /^-0\.0+$/.test(s) ? s.slice(1) : s;
}
function short(v) {
  return String(Number(Number(v).toFixed(4)));
}
function parseTriple(text) {
  const parts = String(text).split(',').map(Number);
  return parts.length === 1 ? [parts[0], parts[0], parts[0]] : parts.slice(0, 3);
}
function rgbText(c) {
  const [r, g, b] = c.map(short);
  return r === g && g === b ? r : `${r},${g},${b}`;
}
// A colour term for its label: three decimals.
function label(text) {
  return rgbText(parseTriple(text).map((v) => Number(v.toFixed(3))));
}
function vec(v) {
  return v ? `(${v.map(fmt).join(', ')})` : '—';
}
function colourCell(c) {
  if (!c) return '—';
  return c[0] === c[1] && c[1] === c[2] ? fmt(c[0]) : `(${c.map(fmt).join(', ')})`;
}
function swatch(c) {
  const to8 = (v) => Math.round(Math.min(1, Math.max(0, v)) * 255);
  return `<span class="swatch" style="background: rgb(${c.map(to8).join(',')})"></span>`;
}
function toHex(c) {
  return '#' + c.map((v) => Math.round(Math.min(1, Math.max(0, v)) * 255).toString(16).padStart(2, '0')).join('');
}
function fromHex(hex) {
  return [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255);
}
// A colour term as a strength (its largest channel) and a hue (the channels over it).
function split(text) {
  const c = parseTriple(text);
  const strength = Math.max(...c);
  return { strength, hue: strength > 0 ? c.map((v) => v / strength) : [1, 1, 1] };
}
function joined(strength, hue) {
  return rgbText(hue.map((h) => h * strength));
}
function escapeHtml(s) {
  return String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
}

// ---------------------------------------------------------------------------------------
// The URL: the API's own parameters

function lightParams(params) {
  for (const l of state.lights) {
    const v = l.v.map(short).join(',');
    params.append('light', l.kind === 'point' ? `at:${v}` : v);
    params.append('ip', l.ip);
    params.append('attenuation', l.att);
  }
}

function query(extra = {}) {
  const p = new URLSearchParams();
  p.set('object', state.object);
  if (state.tessellation && info.tessellation) p.set('tessellation', state.tessellation);
  p.set('width', state.width);
  p.set('height', state.height);
  p.set('model', extra.model || state.model);
  for (const k of ['precision', 'interpolation', 'ka', 'kd', 'ks', 'n', 'ia']) p.set(k, state[k]);
  lightParams(p);
  p.set('specular', state.specular);
  p.set('viewer', state.viewer);
  if (state.wireframe) p.set('wireframe', '1');
  if (state.normals !== 'none') p.set('normals', state.normals);
  if (state.overlay !== 'none') p.set('overlay', state.overlay);
  if (state.fix !== 'none') p.set('fix', state.fix);
  for (const [k, v] of Object.entries(extra)) if (k !== 'model') p.set(k, v);
  return p;
}

function saveUrl() {
  const p = query();
  if (state.x !== null) { p.set('x', state.x); p.set('y', state.y); }
  if (state.incidence !== 45) p.set('incidence', state.incidence);
  history.replaceState(null, '', `?${p}`);
}

function lightFromParams(spec, ip, att) {
  const point = spec.startsWith('at:');
  return { kind: point ? 'point' : 'dir', v: parseTriple(point ? spec.slice(3) : spec), ip: ip || '1', att: att || 'none' };
}

// Reads the state from the URL; returns the parameters it gave.
function loadUrl() {
  const p = new URLSearchParams(location.search);
  for (const k of ['object', 'model', 'precision', 'interpolation', 'ka', 'kd', 'ks', 'n', 'ia', 'specular', 'viewer', 'normals', 'overlay', 'fix']) {
    if (p.has(k)) state[k] = p.get(k);
  }
  for (const k of ['tessellation', 'width', 'height', 'incidence']) if (p.has(k)) state[k] = Number(p.get(k));
  state.wireframe = p.get('wireframe') === '1';
  if (p.has('x') && p.has('y')) { state.x = Number(p.get('x')); state.y = Number(p.get('y')); }
  const specs = p.getAll('light'); const ips = p.getAll('ip'); const atts = p.getAll('attenuation');
  if (specs.length) {
    const pick = (list, i, d) => (list.length === 0 ? d : list.length === 1 ? list[0] : list[i]);
    state.lights = specs.map((s, i) => lightFromParams(s, pick(ips, i, '1'), pick(atts, i, 'none')));
  }
  return new Set(p.keys());
}

// ---------------------------------------------------------------------------------------
// Requests: per channel at most one in flight; while it runs only the newest request waits,
// superseded ones are dropped before they are sent, and a stale answer is never shown.

const channels = new Set();
function updateBusy() {
  document.body.dataset.busy = [...channels].some((c) => c.inFlight || c.pending) ? '1' : '0';
}

class Channel {
  constructor() { this.inFlight = false; this.pending = null; this.sequence = 0; this.shown = 0; this.controller = null; channels.add(this); }
  request(url, handle, options = {}) {
    this.sequence += 1;
    const job = { url, handle, options, sequence: this.sequence };
    if (this.inFlight) { this.pending = job; updateBusy(); return; }
    this.send(job);
  }
  cancel() {
    this.sequence += 1;
    this.shown = this.sequence;
    this.pending = null;
    if (this.controller) this.controller.abort();
  }
  async send(job) {
    this.inFlight = true; updateBusy();
    this.controller = new AbortController();
    try {
      const response = await fetch(job.url, { ...job.options, signal: this.controller.signal });
      // Answers come back in the order sent (one in flight); an answer older than one shown,
      // or to a cancelled request, is dropped.
      if (job.sequence > this.shown) {
        this.shown = job.sequence;
        await job.handle(response);
      }
    } catch (e) {
      if (e.name !== 'AbortError') status(`${e}`, true);
    } finally {
      this.inFlight = false; this.controller = null;
      const next = this.pending; this.pending = null;
      if (next) this.send(next); else updateBusy();
    }
  }
}

async function errorOf(response) {
  try { const j = await response.json(); return j.error || response.statusText; } catch { return response.statusText; }
}

function status(text, isError = false) {
  const s = $('status');
  s.textContent = text;
  s.classList.toggle('error', isError);
}

// ---------------------------------------------------------------------------------------
// Frames

const frames = new Map(); // model → { element, img, channel, url }

function shownModels() {
  if (state.model !== 'all') return [state.model];
  return info.reference ? [...SHADED, 'reference'] : SHADED;
}

function buildFrames() {
  const box = $('frames');
  const models = shownModels();
  if (models.join() === [...frames.keys()].join()) return;
  for (const f of frames.values()) f.channel.cancel();
  frames.clear();
  box.innerHTML = '';
  box.classList.toggle('four', models.length > 1);
  for (const model of models) {
    const element = document.createElement('div');
    element.className = 'frame';
    element.dataset.model = model;
    element.innerHTML = `<div class="picture"><img alt="${TITLES[model]} rendering" draggable="false"></div>
      <div class="caption"><span class="name">${TITLES[model]}</span><span class="counts">…</span><span class="ms"></span></div>`;
    const img = element.querySelector('img');
    img.addEventListener('click', (e) => clickPixel(e, model, img));
    box.appendChild(element);
    frames.set(model, { element, img, channel: new Channel(), url: null });
  }
}

function requestFrames() {
  buildFrames();
  for (const [model, frame] of frames) {
    frame.channel.request(`api/render?${query({ model })}`, async (response) => showFrame(model, frame, response));
  }
}

async function showFrame(model, frame, response) {
  const old = frame.element.querySelector('.error');
  if (old) old.remove();
  if (!response.ok) {
    const message = await errorOf(response);
    const div = document.createElement('div');
    div.className = 'error';
    div.textContent = message;
    frame.element.querySelector('.picture').appendChild(div);
    status(message, true);
    return;
  }
  const blob = await response.blob();
  const url = URL.createObjectURL(blob);
  await new Promise((resolve) => { frame.img.onload = resolve; frame.img.onerror = resolve; frame.img.src = url; });
  if (frame.url) URL.revokeObjectURL(frame.url);
  frame.url = url;
  const h = (name) => response.headers.get(name);
  const evaluations = Number(h('x-shadelab-evaluations'));
  frame.element.querySelector('.counts').innerHTML =
    `<b>${evaluations.toLocaleString('en-US')}</b> evaluations (1 per ${h('x-shadelab-evaluated-per')})`;
  frame.element.querySelector('.ms').textContent = `${Number(h('x-shadelab-render-ms')).toFixed(1)} ms`;
  const analysis = h('x-shadelab-analysis');
  if (model === shownModels().find((m) => m !== 'reference')) showAnalysis(analysis ? JSON.parse(analysis) : null);
  placeMarkers();
  document.body.dataset.frames = String(Number(document.body.dataset.frames) + 1);
  status(`${TITLES[model]}: ${evaluations.toLocaleString('en-US')} lighting evaluations in ${Number(h('x-shadelab-render-ms')).toFixed(1)} ms · server ${Number(h('x-shadelab-total-ms')).toFixed(1)} ms`);
}

function placeMarkers() {
  for (const [model, frame] of frames) {
    let marker = frame.element.querySelector('.marker');
    if (state.x === null) { if (marker) marker.remove(); continue; }
    if (!marker) {
      marker = document.createElement('div');
      marker.className = 'marker';
      frame.element.querySelector('.picture').appendChild(marker);
    }
    marker.style.left = `${((state.x + 0.5) / state.width) * 100}%`;
    marker.style.top = `${((state.y + 0.5) / state.height) * 100}%`;
    marker.style.borderColor = model === pixelModel ? '' : 'rgba(255,255,255,0.5)';
  }
}

// ---------------------------------------------------------------------------------------
// The pixel breakdown

const pixelChannel = new Channel();

function clickPixel(event, model, img) {
  const rect = img.getBoundingClientRect();
  state.x = Math.min(state.width - 1, Math.max(0, Math.floor(((event.clientX - rect.left) / rect.width) * state.width)));
  state.y = Math.min(state.height - 1, Math.max(0, Math.floor(((event.clientY - rect.top) / rect.height) * state.height)));
  pixelModel = model;
  saveUrl();
  placeMarkers();
  requestPixel();
}

function requestPixel() {
  $('export-exercise').disabled = state.x === null;
  if (state.x === null) return;
  if (!shownModels().includes(pixelModel)) pixelModel = shownModels()[state.model === 'all' ? 2 : 0];
  $('pixel-where').textContent = `(${state.x}, ${state.y}) · ${TITLES[pixelModel]}`;
  pixelChannel.request(`api/pixel?${query({ model: pixelModel, x: state.x, y: state.y })}`, async (response) => {
    if (!response.ok) { $('breakdown').innerHTML = `<p class="delta-far">${escapeHtml(await errorOf(response))}</p>`; return; }
    showBreakdown(await response.json());
    document.body.dataset.pixels = String(Number(document.body.dataset.pixels || 0) + 1);
  });
}

// The cells of a value: three for a vector or a coloured triple, one for a number.
const cells = {
  vector: (v) => (v ? v.map(fmt) : ['—']),
  colour: (c) => (!c ? ['—'] : c[0] === c[1] && c[1] === c[2] ? [fmt(c[0])] : c.map(fmt)),
  number: (v) => [fmt(v)],
};

function rows(terms, specularModel) {
  // [label, cells] of one evaluation, in the order eval prints them.
  const out = [['N (unit)', cells.vector(terms.n)], ['V (unit)', cells.vector(terms.v)]];
  if (terms.eye_distance !== null && terms.eye_distance !== undefined) out.push(['eye distance', cells.number(terms.eye_distance)]);
  out.push(['ambient I<sub>a</sub>k<sub>a</sub>', cells.colour(terms.ambient)]);
  (terms.lights || []).forEach((l, i) => {
    out.push([`group:Light ${i + 1}`, []]);
    out.push(['L', cells.vector(l.l)]);
    if (l.distance !== null && l.distance !== undefined) out.push(['distance', cells.number(l.distance)]);
    out.push(['N·L', cells.number(l.n_dot_l)]);
    if (specularModel === 'blinn') { out.push(['H = norm(L + V)', cells.vector(l.reflection)]); out.push(['N·H', cells.number(l.cos_alpha)]); }
    else { out.push(['R = 2(N·L)N − L', cells.vector(l.reflection)]); out.push(['V·R', cells.number(l.cos_alpha)]); }
    out.push(['f<sub>att</sub>', cells.number(l.attenuation)]);
    out.push(['diffuse', cells.colour(l.diffuse)]);
    out.push(['specular', cells.colour(l.specular)]);
  });
  out.push(['group:All lights', []]);
  out.push(['diffuse', cells.colour(terms.diffuse)]);
  out.push(['specular', cells.colour(terms.specular)]);
  if (terms.transmitted && terms.transmitted.some((v) => v !== 0)) out.push(['transmitted', cells.colour(terms.transmitted)]);
  out.push(['total:total I', cells.colour(terms.total)]);
  out.push(['swatch:as shown', terms.total]);
  return out;
}

function tds(values, first) {
  const cls = first ? ' class="side"' : '';
  if (values.length === 3) return values.map((v, k) => `<td${k === 0 ? cls : ''}>${v}</td>`).join('');
  return `<td colspan="3"${cls}>${values[0] === undefined ? '' : values[0]}</td>`;
}

function bar(c) {
  const to8 = (v) => Math.round(Math.min(1, Math.max(0, v)) * 255);
  return `<span class="bar" style="background: rgb(${c.map(to8).join(',')})"></span>`;
}

function showBreakdown(j) {
  const box = $('breakdown');
  if (!j.covered) {
    box.innerHTML = `<p class="muted">No surface covers pixel (${j.x}, ${j.y}): it shows the background.</p>`;
    return;
  }
  const ref = j.reference && j.reference.available && j.reference.covered ? j.reference : null;
  const model = rows(j, j.specular_model);
  const exact = ref ? rows(ref, ref.specular_model) : [];
  const header = `<tr><th></th><th colspan="3">${TITLES[j.model]}${j.model === 'gouraud' ? ' (interpolated)' : ''}</th>${ref ? '<th colspan="3" class="side">Reference</th>' : ''}</tr>`;
  const body = model.map(([label, values], i) => {
    if (label.startsWith('group:')) return `<tr class="group"><td colspan="7">${label.slice(6)}</td></tr>`;
    if (label.startsWith('swatch:')) {
      return `<tr class="swatches"><td>${label.slice(7)}</td><td colspan="3">${bar(values)}</td>${ref ? `<td colspan="3" class="side">${bar(exact[i][1])}</td>` : ''}</tr>`;
    }
    const cls = label.startsWith('total:') ? ' class="total"' : '';
    const name = label.replace(/^total:/, '');
    const other = ref ? tds(exact[i] ? exact[i][1] : ['—'], true) : '';
    return `<tr${cls}><td>${name}</td>${tds(values, false)}${other}</tr>`;
  }).join('');
  let html = `<table><thead>${header}</thead><tbody>${body}</tbody></table>`;
  html += `<p class="note">Rendered pixel: ${swatch(j.pixel)}${colourCell(j.pixel)} · polygon ${j.object_polygon} of object ${j.object}`;
  if (ref) {
    const d = Math.max(...j.total.map((v, k) => Math.abs(v - ref.total[k])));
    html += ` · |${TITLES[j.model]} − reference| = <span class="${d < 1 / 255 ? 'delta-ok' : 'delta-far'}">${fmt(d)}</span>`;
  } else if (j.reference && !j.reference.available) {
    html += ` · no reference: ${escapeHtml(j.reference.why)}`;
  }
  html += '</p>';
  if (j.point) {
    html += `<p class="note">Lit at P = ${vec(j.point.position)} with ${j.model === 'flat' ? 'the face normal' : 'the interpolated normal'} ${vec(j.point.normal)}</p>`;
  }
  if (j.model === 'gouraud') {
    const cornerRows = j.corners.map((c) => `<tr><td>vertex ${c.vertex}</td><td>${fmt(c.weight)}</td><td>${fmt(c.terms.lights[0] ? c.terms.lights[0].n_dot_l : NaN)}</td><td>${swatch(c.terms.total)}${colourCell(c.terms.total)}</td></tr>`).join('');
    html += `<p class="note">Gouraud lights the corners and interpolates their colours at the pixel with these weights:</p>
      <table><thead><tr><th>corner</th><th>weight</th><th>N·L (1)</th><th>total</th></tr></thead><tbody>${cornerRows}</tbody></table>`;
  }
  const printed = j.breakdown ? j.breakdown.join('\n') : '';
  if (j.eval) {
    html += `<details open><summary>As <code>shadelab eval</code> prints it</summary><pre id="breakdown-text">${escapeHtml(printed)}</pre>
      <div class="command"><code id="eval-command">${escapeHtml(j.eval.replace(/ --json$/, ''))}</code><button id="copy-eval">Copy</button></div></details>`;
  } else if (j.corners && j.corners[0] && j.corners[0].eval) {
    html += `<details><summary>Each corner as <code>shadelab eval</code> prints it</summary>${j.corners.map((c) =>
      `<pre>${escapeHtml(c.terms.breakdown.join('\n'))}</pre><div class="command"><code>${escapeHtml(c.eval.replace(/ --json$/, ''))}</code></div>`).join('')}</details>`;
  }
  if (ref) {
    html += `<details><summary>The reference as <code>shadelab eval</code> prints it</summary><pre>${escapeHtml(ref.breakdown.join('\n'))}</pre>
      <div class="command"><code>${escapeHtml(ref.eval.replace(/ --json$/, ''))}</code></div></details>`;
  }
  box.innerHTML = html;
  box.dataset.x = j.x; box.dataset.y = j.y; box.dataset.model = j.model;
  const copy = $('copy-eval');
  if (copy) copy.onclick = () => navigator.clipboard && navigator.clipboard.writeText($('eval-command').textContent);
}

// ---------------------------------------------------------------------------------------
// The polar diagram (TUM's applet): the server samples illum::evaluate; this draws it.

const polarChannel = new Channel();
function requestPolar() {
  polarChannel.request(`api/polar?${query({ incidence: state.incidence })}`, async (response) => {
    if (response.ok) drawPolar(await response.json());
  });
}

function drawPolar(p) {
  const [cx, cy, R] = [210, 226, 180];
  const top = Math.max(1e-9, ...p.total);
  const point = (phi, r) => [cx + R * r * Math.sin((phi * Math.PI) / 180), cy - R * r * Math.cos((phi * Math.PI) / 180)];
  const path = (values, close) => {
    const pts = p.angles.map((a, i) => point(a, values[i] / top));
    return `M${close ? `${cx},${cy} L` : ''}${pts.map((q) => q.map((v) => v.toFixed(1)).join(',')).join(' L')}${close ? ' Z' : ''}`;
  };
  let svg = '<defs><marker id="arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="#ffe27a"/></marker></defs>';
  for (const f of [0.25, 0.5, 0.75, 1]) {
    svg += `<path class="grid" d="M${cx - R * f},${cy} A${R * f},${R * f} 0 0 1 ${cx + R * f},${cy}"/>`;
    svg += `<text x="${cx + R * f}" y="${cy + 15}" text-anchor="middle">${Number((top * f).toPrecision(2))}</text>`;
  }
  for (let a = -90; a <= 90; a += 30) {
    const [x, y] = point(a, 1.07);
    if (a !== 0) svg += `<line class="grid" x1="${cx}" y1="${cy}" x2="${point(a, 1)[0]}" y2="${point(a, 1)[1]}"/>`;
    if (Math.abs(a) !== 90) svg += `<text x="${x}" y="${y + 4}" text-anchor="middle">${a}°</text>`;
  }
  svg += `<line class="axis" x1="${cx - R - 8}" y1="${cy}" x2="${cx + R + 8}" y2="${cy}"/>`;
  svg += `<line class="axis" x1="${cx}" y1="${cy}" x2="${cx}" y2="${cy - R}"/>`;
  svg += `<text x="${cx}" y="${cy - R - 6}" text-anchor="middle" style="fill:#eceef4;font-weight:600">N</text>`;
  const [lx, ly] = point(-p.incidence, 0.98);
  svg += `<line class="light" x1="${lx}" y1="${ly}" x2="${cx}" y2="${cy}"/><text x="${lx - 6}" y="${ly - 6}" text-anchor="end" style="fill:#ffe27a">L</text>`;
  const [mx, my] = point(p.incidence, 0.98);
  svg += `<line class="mirror" x1="${cx}" y1="${cy}" x2="${mx}" y2="${my}"/><text x="${mx + 6}" y="${my - 4}" style="fill:#ffe27a">R</text>`;
  svg += `<path class="ambient" d="${path(p.ambient, false)}"/>`;
  svg += `<path class="diffuse" d="${path(p.diffuse, false)}"/>`;
  svg += `<path class="specular" d="${path(p.specular, false)}"/>`;
  svg += `<path class="total" d="${path(p.total, true)}"/>`;
  svg += `<text x="6" y="14">radius: intensity I (luminance)</text>`;
  svg += `<text x="6" y="29">angle: the view direction V from N</text>`;
  svg += `<text x="414" y="14" text-anchor="end">peak ${fmt(top)}</text>`;
  svg += `<text x="414" y="29" text-anchor="end">${p.specular_model === 'blinn' ? 'Blinn (N·H)ⁿ' : 'Phong (V·R)ⁿ'}</text>`;
  $('polar').innerHTML = svg;
  $('incidence-out').textContent = `${p.incidence}°`;
}

// ---------------------------------------------------------------------------------------
// The artefact panel

function showAnalysis(a) {
  const box = $('analysis');
  if (!a) { box.hidden = true; box.innerHTML = ''; return; }
  box.hidden = false;
  let html = '';
  if (a.overlay === 'error') {
    const m = a.metrics;
    html = `<h3>Error of ${TITLES[a.model]} against the reference</h3>
      <p>RMS <b class="mono">${fmt(m.rms)}</b> · max <b class="mono">${fmt(m.max_abs)}</b> · ${(100 * m.off_share).toFixed(1)} % of ${m.compared.toLocaleString('en-US')} pixels off by more than 1/255 · ${m.coverage_mismatch.toLocaleString('en-US')} pixels covered by only one <span class="chip" style="background:#ff00ff"></span></p>
      <div class="scalebar"></div><div class="scale-labels"><span>≤ 10⁻⁴</span><span>10⁻³</span><span>10⁻²</span><span>≥ 10⁻¹</span></div>
      <p class="muted">Largest channel difference per pixel, log scale. ${escapeHtml(a.against)}.</p>`;
  } else if (a.overlay === 'mach') {
    const row = (name, s) => `<tr><td>${name}</td><td>${s.measured}</td><td>${s.c0}</td><td>${s.c1}</td><td>${s.smooth}</td><td>${s.visible_bands}</td><td>${fmt(s.max_jump)}</td><td>${fmt(s.max_kink)}</td></tr>`;
    html = `<h3>Predicted Mach bands in ${TITLES[a.model]}</h3>
      <table><tr><th>along</th><th>edges</th><th>C0 jumps</th><th>C1 kinks</th><th>smooth</th><th>visible bands</th><th>max |jump|</th><th>max |kink|</th></tr>${row('rows', a.rows)}${row('columns', a.columns)}</table>
      <p><span class="chip" style="background:#ff9628"></span>light band <span class="chip" style="background:#2878ff"></span>dark band — centre–surround (DoG, σ = ${a.perception.centre_sigma} / ${a.perception.surround_sigma} px), visible at a Weber contrast ≥ ${a.perception.visible_at}</p>`;
  } else if (a.overlay === 'highlight') {
    const objects = a.objects.map((o) => `<tr><td>${o.object}</td><td>${fmt(o.gouraud_peak)}</td><td>${fmt(o.phong_peak)}</td><td>${fmt(o.reference_peak)}</td><td>${o.gouraud_area}</td><td>${o.phong_area}</td><td>${o.reference_area}</td></tr>`).join('');
    html = `<h3>Highlights: Gouraud against Phong and the reference</h3>
      <table><tr><th>object</th><th>peak G</th><th>peak P</th><th>peak ref</th><th>area G</th><th>area P</th><th>area ref</th></tr>${objects}</table>
      <p><span class="chip" style="background:#ff2828"></span>missed in ${a.missed_polygons.length} polygon(s) <span class="chip" style="background:#ffaa00"></span>oversize in ${a.oversize_polygons.length}</p>
      <p class="muted">Specular only (k<sub>a</sub> = k<sub>d</sub> = 0); against ${escapeHtml(a.against)}.</p>`;
  } else if (a.overlay === 'tjunction') {
    const rowsHtml = a.junctions.map((j) => `<tr><td>${j.vertex}</td><td>${j.edge[0]}–${j.edge[1]}</td><td>${fmt(j.t)}</td><td>${j.seam_unfixed.toExponential(2)}</td><td>${j.seam_subdivided.toExponential(2)}</td><td>${j.seam_ghost_vertex.toExponential(2)}</td></tr>`).join('');
    html = a.junctions.length
      ? `<h3>T-vertex seams (Gouraud)</h3><table><tr><th>vertex C</th><th>edge A–B</th><th>t</th><th>seam</th><th>subdivided</th><th>ghost vertex</th></tr>${rowsHtml}</table>
         <p class="muted">The largest colour jump across A–B; a fix removes it (≤ ${a.seam_tolerance}).</p>`
      : '<h3>T-vertex seams</h3><p class="muted">This mesh has no T-vertex. Try the object “Scene: exercises/scenes/t-junction.toml”.</p>';
  }
  box.innerHTML = html;
}

// ---------------------------------------------------------------------------------------
// Controls

function setSeg(id, value) {
  for (const b of $(id).querySelectorAll('button')) b.classList.toggle('on', (b.dataset.value || b.dataset.kind) === value);
}

// A colour term's slider (its strength) and colour input (its hue); the hue is kept exact
// while the strength moves (the colour input holds only 8 bits per channel).
function termControl(name, get, set) {
  const strength = $(`${name}-strength`);
  const colour = $(`${name}-colour`);
  const out = $(`${name}-out`);
  let hue = [1, 1, 1];
  const show = () => {
    const parts = split(get());
    hue = parts.hue;
    strength.max = Math.max(Number(strength.max), Math.ceil(parts.strength));
    strength.value = parts.strength;
    colour.value = toHex(hue);
    out.textContent = label(get());
  };
  const change = () => { set(joined(Number(strength.value), hue)); out.textContent = label(get()); changed(); };
  strength.addEventListener('input', change);
  colour.addEventListener('input', () => { hue = fromHex(colour.value); change(); });
  return show;
}

const shows = [];
function light() { return state.lights[selectedLight]; }

function showAll() {
  for (const show of shows) show();
  setSeg('specular', state.specular);
  setSeg('viewer', state.viewer);
  setSeg('interpolation', state.interpolation);
  setSeg('precision', state.precision);
  setSeg('normals', state.normals);
  setSeg('fix', state.fix);
  $('n').value = Number(state.n);
  $('n-out').textContent = short(state.n);
  $('object').value = state.object;
  $('size').value = String(state.width);
  $('wireframe').checked = state.wireframe;
  $('overlay').value = state.overlay;
  $('fix-row').style.display = state.overlay === 'tjunction' ? '' : 'none';
  $('tessellation-row').style.display = info.tessellation ? '' : 'none';
  if (state.tessellation) { $('tessellation').value = state.tessellation; $('tessellation-out').textContent = `${state.tessellation} × ${2 * state.tessellation}`; }
  $('material-of').textContent = info.material_of ? `of “${info.material_of}”` : '';
  $('incidence').value = state.incidence;
  for (const b of $('models').querySelectorAll('button')) {
    b.classList.toggle('on', b.dataset.model === state.model);
    if (b.dataset.model === 'reference') b.disabled = !info.reference;
  }
  $('overlay').querySelector('option[value=error]').disabled = !info.reference;
  showLights();
}

function showLights() {
  const tabs = $('light-tabs');
  tabs.innerHTML = '';
  state.lights.forEach((l, i) => {
    const b = document.createElement('button');
    b.textContent = `Light ${i + 1}${l.kind === 'point' ? ' · point' : ''}`;
    b.classList.toggle('on', i === selectedLight);
    b.onclick = () => { selectedLight = i; showLights(); };
    tabs.appendChild(b);
  });
  const l = light();
  $('light-editor').style.display = l ? '' : 'none';
  $('light-remove').disabled = state.lights.length <= 1;
  $('light-add').disabled = state.lights.length >= 8;
  if (!l) return;
  setSeg('light-kind', l.kind);
  $('dir-editor').style.display = l.kind === 'dir' ? '' : 'none';
  $('pos-editor').style.display = l.kind === 'point' ? '' : 'none';
  if (l.kind === 'point') {
    ['x', 'y', 'z'].forEach((a, k) => { $(`pos-${a}`).value = l.v[k]; $(`pos-${a}-out`).textContent = short(l.v[k]); });
  }
  $('dir-out').textContent = l.kind === 'dir' ? `L = (${normalized(l.v).map((v) => v.toFixed(3)).join(', ')})` : '';
  const { strength, hue } = split(l.ip);
  $('ip-strength').value = strength; $('ip-colour').value = toHex(hue); $('ip-out').textContent = label(l.ip);
  const [kind, values] = l.att.includes(':') ? l.att.split(/:(.*)/s) : [l.att, ''];
  $('att-kind').value = kind;
  const numbers = values ? values.split(',') : [];
  $('att-values').style.display = kind === 'none' ? 'none' : '';
  $('att-2').style.display = $('att-3').style.display = kind === 'poly' ? '' : 'none';
  numbers.forEach((v, k) => { $(`att-${k + 1}`).value = v; });
  drawWidget();
}

function normalized(v) {
  const m = Math.hypot(...v) || 1;
  return v.map((x) => x / m);
}

// The camera's axes in world space (from /api/defaults); the widget works in them.
function basis() {
  return info.camera || { right: [1, 0, 0], up: [0, 1, 0], back: [0, 0, 1] };
}
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

function drawWidget() {
  const canvas = $('sphere-widget');
  const g = canvas.getContext('2d');
  const [w, r] = [canvas.width, canvas.width / 2 - 6];
  g.clearRect(0, 0, w, w);
  g.save();
  g.translate(w / 2, w / 2);
  g.fillStyle = '#232733'; g.strokeStyle = '#4a5266'; g.lineWidth = 1;
  g.beginPath(); g.arc(0, 0, r, 0, 2 * Math.PI); g.fill(); g.stroke();
  for (const f of [-0.66, -0.33, 0.33, 0.66]) {
    g.beginPath(); g.ellipse(0, 0, r * Math.sqrt(1 - f * f), r, 0, 0, 2 * Math.PI); g.stroke();
    g.beginPath(); g.moveTo(-r * Math.sqrt(1 - f * f), f * r); g.lineTo(r * Math.sqrt(1 - f * f), f * r); g.stroke();
  }
  g.beginPath(); g.moveTo(-r, 0); g.lineTo(r, 0); g.moveTo(0, -r); g.lineTo(0, r); g.strokeStyle = '#5d6780'; g.stroke();
  const l = light();
  if (l && l.kind === 'dir') {
    const d = normalized(l.v);
    const b = basis();
    const [u, v, front] = [dot(d, b.right), dot(d, b.up), dot(d, b.back) >= 0];
    g.beginPath(); g.moveTo(0, 0); g.lineTo(u * r, -v * r); g.strokeStyle = '#ffe27a'; g.lineWidth = 2; g.stroke();
    g.beginPath(); g.arc(u * r, -v * r, 8, 0, 2 * Math.PI);
    g.lineWidth = 3; g.strokeStyle = '#ffe27a'; g.fillStyle = front ? '#ffe27a' : '#232733'; g.fill(); g.stroke();
  }
  g.restore();
}

function widgetDrag(event) {
  const l = light();
  if (!l || l.kind !== 'dir') return;
  const canvas = $('sphere-widget');
  const rect = canvas.getBoundingClientRect();
  const r = (rect.width / 2) * (1 - 12 / canvas.width);
  let u = (event.clientX - rect.left - rect.width / 2) / r;
  let v = -(event.clientY - rect.top - rect.height / 2) / r;
  const m = Math.hypot(u, v);
  if (m > 0.999) { u /= m / 0.999; v /= m / 0.999; }
  const w = Math.sqrt(Math.max(0, 1 - u * u - v * v)) * (event.shiftKey ? -1 : 1);
  const b = basis();
  l.v = [0, 1, 2].map((k) => u * b.right[k] + v * b.up[k] + w * b.back[k]);
  showLights();
  changed();
}

function wire() {
  shows.push(termControl('ka', () => state.ka, (v) => { state.ka = v; }));
  shows.push(termControl('kd', () => state.kd, (v) => { state.kd = v; }));
  shows.push(termControl('ks', () => state.ks, (v) => { state.ks = v; }));
  shows.push(termControl('ia', () => state.ia, (v) => { state.ia = v; }));
  $('n').addEventListener('input', () => { state.n = $('n').value; $('n-out').textContent = state.n; changed(); });
  const ipStrength = $('ip-strength'); const ipColour = $('ip-colour');
  const ipChange = (hue) => { light().ip = joined(Number(ipStrength.value), hue); $('ip-out').textContent = label(light().ip); changed(); };
  ipStrength.addEventListener('input', () => ipChange(split(light().ip).hue));
  ipColour.addEventListener('input', () => ipChange(fromHex(ipColour.value)));
  for (const b of $('models').querySelectorAll('button')) {
    b.addEventListener('click', () => {
      state.model = b.dataset.model;
      if (state.model !== 'all') pixelModel = state.model;
      showAll(); changed();
    });
  }
  const seg = (id, key) => $(id).querySelectorAll('button').forEach((b) => b.addEventListener('click', () => { state[key] = b.dataset.value; showAll(); changed(); }));
  seg('specular', 'specular'); seg('viewer', 'viewer'); seg('interpolation', 'interpolation'); seg('precision', 'precision'); seg('normals', 'normals'); seg('fix', 'fix');
  $('light-kind').querySelectorAll('button').forEach((b) => b.addEventListener('click', () => {
    const l = light();
    if (l.kind === b.dataset.kind) return;
    l.kind = b.dataset.kind;
    l.v = l.kind === 'point' ? normalized(l.v).map((x) => Number((4 * x).toFixed(2))) : normalized(l.v);
    if (l.kind === 'dir' && l.att !== 'none' && !l.att.startsWith('lecture-eye')) l.att = 'none';
    showLights(); changed();
  }));
  ['x', 'y', 'z'].forEach((a, k) => $(`pos-${a}`).addEventListener('input', () => { light().v[k] = Number($(`pos-${a}`).value); showLights(); changed(); }));
  const attChange = () => {
    const kind = $('att-kind').value;
    const v = (k) => $(`att-${k}`).value || '0';
    light().att = kind === 'none' ? 'none' : kind === 'poly' ? `poly:${v(1)},${v(2)},${v(3)}` : `${kind}:${v(1)}`;
    showLights(); changed();
  };
  $('att-kind').addEventListener('change', attChange);
  for (const k of [1, 2, 3]) $(`att-${k}`).addEventListener('input', attChange);
  $('light-add').addEventListener('click', () => {
    const b = basis();
    state.lights.push({ kind: 'dir', v: [0, 1, 2].map((k) => 0.5 * b.right[k] + 0.5 * b.up[k] + 0.7 * b.back[k]), ip: '0.5', att: 'none' });
    selectedLight = state.lights.length - 1; showLights(); changed();
  });
  $('light-remove').addEventListener('click', () => {
    state.lights.splice(selectedLight, 1); selectedLight = Math.max(0, selectedLight - 1); showLights(); changed();
  });
  const widget = $('sphere-widget');
  widget.addEventListener('pointerdown', (e) => { widget.setPointerCapture(e.pointerId); widgetDrag(e); });
  widget.addEventListener('pointermove', (e) => { if (e.buttons) widgetDrag(e); });
  $('object').addEventListener('change', () => chooseObject($('object').value));
  $('size').addEventListener('change', () => { state.width = state.height = Number($('size').value); state.x = state.y = null; changed(); });
  $('tessellation').addEventListener('input', () => { state.tessellation = Number($('tessellation').value); showAll(); changed(); });
  $('wireframe').addEventListener('change', () => { state.wireframe = $('wireframe').checked; changed(); });
  $('overlay').addEventListener('change', () => { state.overlay = $('overlay').value; showAll(); changed(); });
  $('incidence').addEventListener('input', () => { state.incidence = Number($('incidence').value); saveUrl(); requestPolar(); });
  $('upload').addEventListener('change', upload);
  $('export-scene').addEventListener('click', () => exportText('scene'));
  $('export-exercise').addEventListener('click', () => exportText('exercise'));
}

function changed() {
  saveUrl();
  requestFrames();
  requestPixel();
  requestPolar();
}

// ---------------------------------------------------------------------------------------
// Objects, uploads, exports

async function loadObjects() {
  const response = await fetch('api/objects');
  const j = await response.json();
  objects = j.objects;
  const select = $('object');
  select.innerHTML = '';
  const groups = { scene: 'Scenes', mesh: 'Meshes (tests/meshes)', upload: 'Uploaded' };
  for (const [group, label] of Object.entries(groups)) {
    const members = objects.filter((o) => o.group === group);
    if (!members.length) continue;
    const og = document.createElement('optgroup');
    og.label = label;
    for (const o of members) {
      const opt = document.createElement('option');
      opt.value = o.id; opt.textContent = o.title; opt.title = o.path || '';
      og.appendChild(opt);
    }
    select.appendChild(og);
  }
  $('upload').title = `At most ${Math.round(j.upload_limit / 1048576)} MiB`;
}

// Shows object `id`, its own parameters taken for those not in `keep` (the URL's).
async function chooseObject(id, keep = new Set()) {
  const response = await fetch(`api/defaults?object=${encodeURIComponent(id)}`);
  if (!response.ok) { status(await errorOf(response), true); return; }
  const d = await response.json();
  info = { reference: d.reference, tessellation: d.tessellation !== null, material_of: d.material_of, camera: d.camera };
  state.object = id;
  for (const k of ['ka', 'kd', 'ks', 'n', 'ia', 'specular', 'viewer', 'tessellation']) if (!keep.has(k)) state[k] = d[k];
  if (!keep.has('light')) state.lights = d.lights.map((l) => lightFromParams(l.light, l.ip, l.attenuation));
  if (!keep.has('x')) {
    state.x = state.y = null;
    $('breakdown').innerHTML = '<p class="muted">Click the picture.</p>';
    $('pixel-where').textContent = '— click the picture';
  }
  selectedLight = 0;
  if (state.model === 'reference' && !info.reference) state.model = 'phong';
  if (state.overlay === 'error' && !info.reference) state.overlay = 'none';
  showAll();
  changed();
}

async function upload() {
  const file = $('upload').files[0];
  if (!file) return;
  status(`uploading ${file.name} …`);
  const response = await fetch(`api/upload?name=${encodeURIComponent(file.name)}`, { method: 'POST', body: file });
  $('upload').value = '';
  if (!response.ok) { status(`${file.name}: ${await errorOf(response)}`, true); return; }
  const j = await response.json();
  await loadObjects();
  status(`${j.name}: ${j.vertices} vertices, ${j.polygons} polygons${j.warnings.length ? ` (${j.warnings.length} warnings: ${j.warnings[0]})` : ''}`);
  chooseObject(j.id);
}

async function exportText(kind) {
  const extra = kind === 'exercise' ? { model: pixelModel, x: state.x, y: state.y } : {};
  const response = await fetch(`api/${kind}?${query(extra)}`);
  const text = response.ok ? await response.text() : `# ${await errorOf(response)}`;
  const name = kind === 'scene' ? 'scene.toml' : 'exercise.toml';
  $('export-title').textContent = kind === 'scene' ? 'Scene TOML' : 'Exercise TOML';
  $('export-hint').innerHTML = kind === 'scene'
    ? 'Save it in the repository’s root folder and run <code>shadelab render scene.toml --compare</code>.'
    : 'Save it and run <code>shadelab solve exercise.toml</code>; students answer with <code>shadelab check</code>.';
  $('export-text').value = text;
  const link = $('export-download');
  if (link.href) URL.revokeObjectURL(link.href);
  link.href = URL.createObjectURL(new Blob([text], { type: 'text/plain' }));
  link.download = name;
  $('export-dialog').showModal();
}

// ---------------------------------------------------------------------------------------

async function start() {
  wire();
  await loadObjects();
  const given = loadUrl();
  if (state.model !== 'all') pixelModel = state.model;
  await chooseObject(state.object, given);
}

start().catch((e) => status(`${e}`, true));

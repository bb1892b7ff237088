'use strict';
// The page of `autotelic run --serve` and `autotelic serve DIR` (src/autotelic/view/serve.hpp). It polls
// api/index for the folder's runs; fetches a run's trials.csv (api/trials) when its version changes and
// draws one chart per column: a thin line per run, and the median across runs with its interquartile band
// (for a sweep, per point: the median of its seeds and their band). A live run's frames (api/frame) are
// drawn at the rate the server allows: S_t, P_(t-1), E_t, the arena from above and the drives.

const PALETTE = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b', '#e377c2',
  '#7f7f7f', '#bcbd22'];
const MEDIAN_COLOR = '#0b3d91';
const DEFAULT_COLUMNS = ['score', 'visible', 'interest_mean', 'tss', 'energy_mean', 'restless_mean', 'meals'];
// Columns whose values are fractions: their charts span at least [0, 1].
const UNIT_COLUMNS =
  /^(score|bearing_score|visible|in_view_.*|centred_.*|attention_.*|energy_.*|starving|restless_mean)$/;
const SVG_NS = 'http://www.w3.org/2000/svg';

const page = {
  index: null,
  runs: new Map(),  // run id -> {version, names, columns, rows}
  extra: '',
  frameRun: null,
  frameTimer: null,
  lastSeq: 0,
  gone: false,
  seenEnd: false,
};

function $(id) { return document.getElementById(id); }

function el(ns, tag, attrs, parent) {
  const e = ns ? document.createElementNS(ns, tag) : document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === 'style') e.style.cssText = v;  // through the CSSOM: the page's policy refuses style attributes
    else e.setAttribute(k, v);
  }
  if (parent) parent.appendChild(e);
  return e;
}

function fixed(v, digits) { return Number.isFinite(v) ? v.toFixed(digits) : '-'; }

// trials.csv's text: the header's names, a column of numbers per name, and the whole rows (a row cut short,
// as a file being written could be, is left out).
function parseCsv(text) {
  const lines = text.split('\n').filter((l) => l.length > 0);
  const names = lines.length ? lines[0].split(',') : [];
  const columns = {};
  for (const n of names) columns[n] = [];
  let rows = 0;
  for (let i = 1; i < lines.length; ++i) {
    const fields = lines[i].split(',');
    if (fields.length !== names.length) continue;
    names.forEach((n, k) => columns[n].push(fields[k] === '' ? NaN : Number(fields[k])));
    ++rows;
  }
  return { names, columns, rows };
}

async function fetchOk(url) {
  const r = await fetch(url, { cache: 'no-store' });
  if (!r.ok) throw new Error(url + ': ' + r.status);
  return r;
}

function setStatus(text, stateName) {
  const s = $('status');
  s.textContent = text;
  s.dataset.state = stateName;
}

// The server went away: a live run that ended stops its server, so say which.
function serverGone() {
  page.gone = true;
  if (page.frameTimer) clearInterval(page.frameTimer);
  setStatus(page.seenEnd ? 'the run has ended; the server has stopped' : 'the server has stopped', 'gone');
}

async function pollIndex() {
  let index;
  try {
    index = await (await fetchOk('api/index')).json();
  } catch (e) {
    serverGone();
    return;
  }
  page.index = index;
  let changed = false;
  for (const run of index.runs) {
    const have = page.runs.get(run.id);
    if (run.version === '' || (have && have.version === run.version)) continue;
    try {
      const text = await (await fetchOk('api/trials?run=' + encodeURIComponent(run.id))).text();
      page.runs.set(run.id, Object.assign(parseCsv(text), { version: run.version }));
      changed = true;
    } catch (e) {
      // tried again at the next poll
    }
  }
  document.title = 'autotelic: ' + index.name;
  $('title').textContent = 'autotelic: ' + index.name;
  drawStatus(index);
  drawRuns(index);
  drawSweep(index);
  setupLive(index);
  if (changed || !$('curves').dataset.drawn) drawCurves();
  setTimeout(pollIndex, index.live ? 1000 : 2000);
}

function drawStatus(index) {
  const done = index.runs.filter((r) => r.finished).length;
  if (index.live) {
    if (index.state === 'running') {
      setStatus('running: ' + done + ' of ' + index.runs.length + ' runs finished', 'running');
    } else {
      page.seenEnd = true;
      const what = { finished: 'the run has ended', stopped: 'the run was stopped',
        failed: 'the run failed' }[index.state] || index.state;
      setStatus(what + (index.message ? ': ' + index.message : ''), index.state);
    }
    return;
  }
  const kind = { run: 'a run folder', seeds: 'a seeds folder', sweep: 'a sweep folder' }[index.kind];
  setStatus(kind + ': ' + done + ' of ' + index.runs.length + ' runs finished',
    done === index.runs.length ? 'done' : 'running');
}

function runColor(index, run, k) {
  if (index.kind === 'sweep') {
    const p = (index.points || []).findIndex((q) => q.id === run.point);
    return PALETTE[Math.max(p, 0) % PALETTE.length];
  }
  return PALETTE[k % PALETTE.length];
}

function fileLink(parent, run, name) {
  const prefix = run.id === '.' ? 'files/'
    : 'files/' + run.id.split('/').map(encodeURIComponent).join('/') + '/';
  el(null, 'a', { href: prefix + name }, parent).textContent = name;
  parent.appendChild(document.createTextNode(' '));
}

function drawRuns(index) {
  const body = $('runs').querySelector('tbody');
  body.textContent = '';
  index.runs.forEach((run, k) => {
    const tr = el(null, 'tr', { 'data-run': run.id }, body);
    const name = el(null, 'td', {}, tr);
    el(null, 'span', { class: 'swatch', style: 'background:' + runColor(index, run, k) }, name);
    name.appendChild(document.createTextNode(run.label));
    const data = page.runs.get(run.id);
    el(null, 'td', {}, tr).textContent = (data ? data.rows : 0) + (index.trials ? ' / ' + index.trials : '');
    el(null, 'td', {}, tr).textContent = run.finished ? 'finished' : run.live ? 'live' : data ? 'going' : '-';
    const files = el(null, 'td', {}, tr);
    fileLink(files, run, 'config.toml');
    if (data) fileLink(files, run, 'trials.csv');
    if (run.finished) fileLink(files, run, 'summary.json');
  });
}

function drawSweep(index) {
  $('sweep').hidden = !index.sweep;
  if (!index.sweep) return;
  const s = index.sweep;
  const total = s.done + s.running + s.pending + s.failed;
  $('sweep-progress').textContent = 'tasks: ' + s.done + ' done, ' + s.running + ' running, ' + s.pending +
    ' pending, ' + s.failed + ' failed, of ' + total + ' (' + (index.points || []).length + ' points)';
  const list = $('sweep-failures');
  list.textContent = '';
  for (const f of s.failures) el(null, 'li', {}, list).textContent = f;
}

// The columns charted: the usual ones the runs have, attention per body, and the one picked.
function chartColumns() {
  const names = new Set();
  for (const data of page.runs.values()) for (const n of data.names) names.add(n);
  const cols = DEFAULT_COLUMNS.filter((c) => names.has(c));
  for (const n of names) if (n.startsWith('attention_')) cols.push(n);
  if (page.extra && names.has(page.extra) && !cols.includes(page.extra)) cols.push(page.extra);
  const pick = $('column-pick');
  const offered = Array.from(pick.options).map((o) => o.value);
  for (const n of names) {
    if (n !== 'trial' && !offered.includes(n)) el(null, 'option', { value: n }, pick).textContent = n;
  }
  return cols;
}

function quantile(sorted, q) {
  const at = (sorted.length - 1) * q;
  const lo = Math.floor(at), hi = Math.ceil(at);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (at - lo);
}

// Per trial, the median and the quartiles over `series` (arrays by trial index), where two or more have one.
function spread(series, trials) {
  const med = [], lo = [], hi = [];
  for (let t = 0; t < trials; ++t) {
    const v = series.map((s) => s[t]).filter(Number.isFinite).sort((a, b) => a - b);
    if (v.length < 2) continue;
    med.push([t + 1, quantile(v, 0.5)]);
    lo.push([t + 1, quantile(v, 0.25)]);
    hi.push([t + 1, quantile(v, 0.75)]);
  }
  return { med, lo, hi };
}

function drawChart(parent, column, index) {
  const W = 460, H = 210, L = 48, R = 20, T = 22, B = 30;
  const runs = index.runs.map((run, k) => ({ run, k, data: page.runs.get(run.id) }))
    .filter((r) => r.data && r.data.columns[column]);
  let trials = index.trials || 0, ymin = Infinity, ymax = -Infinity;
  for (const r of runs) {
    trials = Math.max(trials, r.data.rows);
    for (const v of r.data.columns[column]) {
      if (Number.isFinite(v)) { ymin = Math.min(ymin, v); ymax = Math.max(ymax, v); }
    }
  }
  if (!Number.isFinite(ymin)) { ymin = 0; ymax = 1; }
  if (UNIT_COLUMNS.test(column)) { ymin = Math.min(ymin, 0); ymax = Math.max(ymax, 1); }
  if (ymax - ymin < 1e-9) { ymax += 0.5; ymin -= 0.5; }
  trials = Math.max(trials, 2);
  const x = (t) => L + (t - 1) / (trials - 1) * (W - L - R);
  const y = (v) => T + (ymax - v) / (ymax - ymin) * (H - T - B);
  const svg = el(SVG_NS, 'svg', { class: 'chart', id: 'chart-' + column, width: W, height: H,
    viewBox: '0 0 ' + W + ' ' + H, 'data-column': column }, parent);
  el(SVG_NS, 'text', { x: L, y: 14 }, svg).textContent = column + ' per trial';
  for (let k = 0; k <= 4; ++k) {
    const v = ymin + (ymax - ymin) * k / 4;
    el(SVG_NS, 'line', { class: 'grid', x1: L, x2: W - R, y1: y(v), y2: y(v) }, svg);
    const digits = ymax - ymin < 5 ? 2 : ymax - ymin < 50 ? 1 : 0;
    el(SVG_NS, 'text', { x: 4, y: y(v) + 4 }, svg).textContent = fixed(v, digits);
    const t = Math.round(1 + (trials - 1) * k / 4);
    el(SVG_NS, 'text', { x: x(t), y: H - 10, 'text-anchor': 'middle' }, svg).textContent = String(t);
  }
  el(SVG_NS, 'line', { class: 'axis', x1: L, x2: L, y1: T, y2: H - B }, svg);
  el(SVG_NS, 'line', { class: 'axis', x1: L, x2: W - R, y1: H - B, y2: H - B }, svg);
  const groups = new Map();  // a sweep's point, or every run together
  for (const r of runs) {
    const key = index.kind === 'sweep' ? r.run.point : '';
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key).push(r);
  }
  const line = (pts) => pts.map(([t, v]) => x(t).toFixed(1) + ',' + y(v).toFixed(1)).join(' ');
  for (const [key, members] of groups) {
    const color = key === '' ? MEDIAN_COLOR : runColor(index, members[0].run, 0);
    const s = spread(members.map((r) => r.data.columns[column]), trials);
    if (s.med.length) {
      el(SVG_NS, 'polygon', { class: 'band', fill: color, 'data-point': key,
        points: line(s.hi) + ' ' + line(s.lo.slice().reverse()) }, svg);
    }
    for (const r of members) {
      const values = r.data.columns[column], trial = r.data.columns.trial || [];
      const pts = [];
      values.forEach((v, i) => { if (Number.isFinite(v)) pts.push([trial[i] || i + 1, v]); });
      el(SVG_NS, 'polyline', { class: 'run', stroke: runColor(index, r.run, r.k), 'data-run': r.run.id,
        'data-rows': r.data.rows, points: line(pts) }, svg);
      if (pts.length === 1) {
        const fill = runColor(index, r.run, r.k);
        el(SVG_NS, 'circle', { cx: x(pts[0][0]), cy: y(pts[0][1]), r: 2.5, fill }, svg);
      }
    }
    if (s.med.length) {
      el(SVG_NS, 'polyline', { class: 'median', stroke: color, 'data-point': key, points: line(s.med) }, svg);
    }
  }
}

function drawCurves() {
  const index = page.index;
  const box = $('curves');
  box.textContent = '';
  box.dataset.drawn = '1';
  if (!index) return;
  for (const c of chartColumns()) drawChart(box, c, index);
  box.dataset.charts = String(box.children.length);
}

function setupLive(index) {
  $('live').hidden = !index.live;
  if (!index.live) return;
  const pick = $('run-pick');
  const ids = index.runs.filter((r) => r.live || r.finished).map((r) => r.id);
  const offered = Array.from(pick.options).map((o) => o.value);
  for (const id of ids) {
    if (!offered.includes(id)) {
      el(null, 'option', { value: id }, pick).textContent = index.runs.find((r) => r.id === id).label;
    }
  }
  const liveNow = index.runs.find((r) => r.live);
  if (page.frameRun === null && liveNow) { page.frameRun = liveNow.id; pick.value = liveNow.id; }
  if (!page.frameTimer && !page.gone) {
    page.frameTimer = setInterval(pollFrame, Math.max(50, 1000 / (index.fps || 10)));
  }
}

async function pollFrame() {
  if (page.gone || page.frameRun === null || page.busy) return;
  page.busy = true;
  try {
    const r = await fetch('api/frame?run=' + encodeURIComponent(page.frameRun), { cache: 'no-store' });
    if (r.ok) {
      const f = await r.json();
      if (f.seq !== page.lastSeq) { page.lastSeq = f.seq; drawFrame(f); }
    }
  } catch (e) {
    // the index poll notices a server gone
  }
  page.busy = false;
}

function grayRgb(v) { const g = Math.round(Math.max(0, Math.min(1, v)) * 255); return [g, g, g]; }

function errorRgb(v, threshold) {
  if (v > threshold) return [255, 40, 40];
  if (v > 0) return [Math.round(60 + 120 * Math.min(1, v / Math.max(threshold, 1e-9))), 0, 0];
  if (v < 0) return [0, 0, Math.round(60 + 195 * Math.min(1, -v))];
  return [0, 0, 0];
}

// A picture {w, h, v, robot} on `canvas`, one canvas pixel per cell, shown 8 times larger.
function drawPicture(canvas, pic, rgbOf, marks) {
  canvas.width = pic.w;
  canvas.height = pic.h;
  const scale = Math.max(2, Math.min(8, Math.floor(640 / pic.w)));
  canvas.style.width = pic.w * scale + 'px';
  canvas.style.height = pic.h * scale + 'px';
  const ctx = canvas.getContext('2d');
  const img = ctx.createImageData(pic.w, pic.h);
  const robot = new Set(pic.robot || []);
  pic.v.forEach((v, i) => {
    const rgb = v === null ? (robot.has(i) ? [140, 90, 40] : [0, 0, 0]) : rgbOf(v);
    img.data.set([rgb[0], rgb[1], rgb[2], 255], 4 * i);
  });
  for (const [col, row, rgb] of marks || []) {
    if (col >= 0 && col < pic.w && row >= 0 && row < pic.h) {
      img.data.set([...rgb, 255], 4 * (row * pic.w + col));
    }
  }
  ctx.putImageData(img, 0, 0);
}

function clearPicture(canvas) { canvas.getContext('2d').clearRect(0, 0, canvas.width, canvas.height); }

function drawArena(canvas, a) {
  const ctx = canvas.getContext('2d');
  const W = canvas.width, H = canvas.height, s = (W / 2 - 8) / a.radius_m;
  const px = (x) => W / 2 + x * s, py = (y) => H / 2 - y * s;
  ctx.clearRect(0, 0, W, H);
  ctx.fillStyle = '#f4f4f0';
  ctx.strokeStyle = '#555';
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.arc(W / 2, H / 2, a.radius_m * s, 0, 2 * Math.PI);
  ctx.fill();
  ctx.stroke();
  if (a.path.length > 1) {
    ctx.strokeStyle = 'rgba(31,119,180,0.6)';
    ctx.lineWidth = 1;
    ctx.beginPath();
    a.path.forEach(([x, y], i) => (i ? ctx.lineTo(px(x), py(y)) : ctx.moveTo(px(x), py(y))));
    ctx.stroke();
  }
  for (const b of a.bodies) {
    if (!b.present) continue;
    ctx.save();
    ctx.translate(px(b.x), py(b.y));
    if (b.food) {
      ctx.fillStyle = '#2ca02c';
      ctx.beginPath();
      ctx.arc(0, 0, Math.max(3, 0.1 * s), 0, 2 * Math.PI);
      ctx.fill();
    } else {
      ctx.rotate(-b.heading_rad);
      const g = Math.round(60 + 180 * b.gray);
      ctx.fillStyle = 'rgb(' + g + ',' + g + ',' + g + ')';
      ctx.strokeStyle = b.legs ? '#d62728' : '#333';
      ctx.lineWidth = 1.5;
      const l = Math.max(4, b.length_m * s), w = Math.max(3, b.width_m * s);
      ctx.fillRect(-l / 2, -w / 2, l, w);
      ctx.strokeRect(-l / 2, -w / 2, l, w);
    }
    ctx.restore();
  }
  const rx = px(a.robot[0]), ry = py(a.robot[1]);
  const half = a.fov_deg * Math.PI / 360, reach = 2 * a.radius_m * s;
  ctx.save();
  ctx.beginPath();
  ctx.arc(W / 2, H / 2, a.radius_m * s, 0, 2 * Math.PI);
  ctx.clip();  // the field of view's edges end at the wall
  ctx.strokeStyle = 'rgba(214,39,40,0.5)';
  ctx.lineWidth = 1;
  for (const d of [-half, half]) {
    ctx.beginPath();
    ctx.moveTo(rx, ry);
    ctx.lineTo(rx + reach * Math.cos(a.heading_rad + d), ry - reach * Math.sin(a.heading_rad + d));
    ctx.stroke();
  }
  ctx.restore();
  ctx.fillStyle = '#d62728';
  ctx.beginPath();
  ctx.arc(rx, ry, Math.max(4, 0.2 * s), 0, 2 * Math.PI);
  ctx.fill();
  ctx.strokeStyle = '#000';
  ctx.beginPath();
  ctx.moveTo(rx, ry);
  ctx.lineTo(rx + 0.35 * s * Math.cos(a.heading_rad), ry - 0.35 * s * Math.sin(a.heading_rad));
  ctx.stroke();
}

function drawDrives(d) {
  const box = $('drives');
  box.hidden = !d;
  if (!d) return;
  box.textContent = '';
  for (const [name, v] of Object.entries(d)) {
    const item = el(null, 'span', { 'data-drive': name }, box);
    item.appendChild(document.createTextNode(name + ' ' + fixed(v, 2) + ' '));
    const bar = el(null, 'span', { class: 'bar' }, item);
    const width = Math.round(100 * Math.max(0, Math.min(1, Math.abs(v))));
    el(null, 'span', { style: 'width:' + width + '%' }, bar);
  }
}

function drawFrame(f) {
  const motor = f.level < 4 ? 'left' : f.level > 4 ? 'right' : 'stop';
  $('live-text').textContent = 'trial ' + f.trial + ' of ' + f.trials + ', step ' + f.step +
    (f.feedback ? ', r ' + (f.r > 0 ? '+1' : f.r < 0 ? '-1' : '0') + ', tau ' + fixed(f.tau, 0) : '') +
    ', interest ' + fixed(f.interest, 3) + ', motor ' + f.level + ' (' + motor + ')';
  $('live').dataset.seq = String(f.seq);
  drawPicture($('camera'), f.s, grayRgb);
  $('camera-caption').textContent = 'S_t: ' + f.s.banks;
  $('camera-png').href = $('camera').toDataURL('image/png');
  if (f.p) drawPicture($('prediction'), f.p, grayRgb); else clearPicture($('prediction'));
  if (f.e) {
    const at = f.e.camera_at || [0, 0];
    const yellow = [255, 230, 0];
    const marks = f.centroid
      ? [[Math.round(f.centroid[0]) + at[0], Math.round(f.centroid[1]) + at[1], yellow]] : [];
    const rgb = f.map_kind === 'image' ? grayRgb : (v) => errorRgb(v, f.threshold);
    drawPicture($('error'), f.e, rgb, marks);
    $('error-caption').textContent = (f.map_kind === 'image' ? 'visual map S_t' : f.map_kind === 'progress'
      ? 'progress map' : 'error map E_t = S_t - P_(t-1)') + ': red > ' + fixed(f.threshold, 2) +
      ', blue < 0, yellow: the centroid';
  } else {
    clearPicture($('error'));
    $('error-caption').textContent = 'error map: none at this step (a leg\'s first step)';
  }
  drawArena($('arena'), f.arena);
  $('arena-caption').textContent = 'the arena from above: robot red, its field of view, the ' +
    f.arena.path_of + '\'s last ' + f.arena.path.length + ' steps blue';
  drawDrives(f.drives);
}

$('run-pick').addEventListener('change', (e) => { page.frameRun = e.target.value; page.lastSeq = 0; });
$('column-pick').addEventListener('change', (e) => { page.extra = e.target.value; drawCurves(); });
pollIndex();

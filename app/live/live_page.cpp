// The pages of the live view (app/live/live_server.h): one HTML string each, with its style and
// script inline, so the browser fetches nothing but rockfrac's own routes. The run page
// polls /live.json every 500 ms, appends /curves.json?from=N and swaps a field's image when
// a newer frame is on disk. Element ids (step, frame, reload, ...) are what the headless
// browser test reads (tests/app/live_view_test.cpp).
#include "app/live/live_server.h"

namespace rockfrac::app {

namespace {

const char* const page_style = R"CSS(
body { font: 14px/1.35 system-ui, sans-serif; margin: 16px; background: #fafafa; color: #222; }
h1 { font-size: 18px; margin: 0 0 8px; }
.row { display: flex; flex-wrap: wrap; gap: 16px; align-items: flex-start; }
.card { background: #fff; border: 1px solid #ddd; border-radius: 6px; padding: 10px; }
table { border-collapse: collapse; }
td, th { padding: 2px 8px; text-align: left; border-bottom: 1px solid #eee; vertical-align: top; }
th { font-weight: 600; }
figure { margin: 0; }
figcaption { font-size: 12px; color: #555; }
img { image-rendering: pixelated; max-width: 480px; border: 1px solid #ccc; background: #000; }
.error { color: #b00020; }
.live { color: #0a6; }
.restart { color: #a60; }
#status-line { font-size: 12px; color: #666; }
)CSS";

const char* const run_body = R"HTML(
<h1>rockfrac: <span id="scenario">(waiting for the first frame)</span></h1>
<div id="status-line">polling /live.json every 500 ms</div>
<div class="row">
  <div class="card" id="frames"></div>
  <div class="card"><canvas id="curve" width="520" height="320"></canvas>
    <div>platen force against nominal strain: <span style="color:#1565c0">top</span>,
      <span style="color:#c62828">bottom</span>, <span style="color:#222">average</span></div></div>
</div>
<div class="row" style="margin-top:16px">
  <div class="card"><table>
    <tr><th>status</th><td id="status"></td></tr>
    <tr><th>strain rate</th><td id="rate"></td></tr>
    <tr><th>time</th><td id="time"></td></tr>
    <tr><th>nominal strain</th><td id="strain"></td></tr>
    <tr><th>step</th><td id="step"></td></tr>
    <tr><th>frame</th><td id="frame"></td></tr>
    <tr><th>particle-steps/s</th><td id="speed"></td></tr>
    <tr><th>ETA</th><td id="eta"></td></tr>
    <tr><th>peak</th><td id="peak"></td></tr>
    <tr><th>first crack</th><td id="crack"></td></tr>
    <tr><th>message</th><td id="message"></td></tr>
  </table></div>
  <div class="card"><b>last hot reload</b>
    <div id="reload" data-sequence="0">none yet (run with --watch and save the scenario)</div></div>
  <div class="card"><b>parameters</b> (<span class="live">live</span>: applied at the next frame;
    <span class="restart">restart</span>: the run starts again)
    <table id="parameters"></table></div>
</div>
)HTML";

const char* const run_script = R"JS(
const $ = id => document.getElementById(id);
const sig = (v, d = 4) => v === null || v === undefined ? '-' : Number(v.toPrecision(d)).toString();
const esc = s => String(s).replace(/[&<>"]/g, c => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
const duration = s => s === null ? '-' : s < 90 ? sig(s, 3) + ' s' : s < 5400 ? sig(s / 60, 3) + ' min' : sig(s / 3600, 3) + ' h';
let generation = -1, points = [], shown = {}, reloadSeen = -1, paramsSeen = -1;

function text(id, value) { const e = $(id); if (e.textContent !== value) e.textContent = value; }

function showFrames(j) {
  const box = $('frames');
  for (const f of j.frames) {
    let img = $('img-' + f.field);
    if (!img) {
      const fig = document.createElement('figure');
      fig.innerHTML = '<img id="img-' + f.field + '" alt="' + f.field + '"><figcaption id="cap-' + f.field + '"></figcaption>';
      box.appendChild(fig);
      img = $('img-' + f.field);
    }
    const key = generation + ':' + f.frame;
    if (f.frame !== null && shown[f.field] !== key) {
      shown[f.field] = key;
      img.src = '/frame/' + f.field + '.png?n=' + f.frame + '&g=' + generation;
      text('cap-' + f.field, f.field + ', frame ' + f.frame);
    }
  }
}

function showPanel(j) {
  text('scenario', j.scenario + (j.description ? ' (' + j.description + ')' : ''));
  text('status', j.status + (j.stop && j.stop !== 'none' ? ' (stop: ' + j.stop + ')' : ''));
  text('rate', sig(j.strain_rate_per_s) + ' /s');
  text('time', sig(j.time_s * 1e6) + ' us' + (j.expected_end_s ? ' of ' + sig(j.expected_end_s * 1e6) + ' us' : ''));
  text('strain', sig(j.nominal_strain));
  text('step', String(j.step));
  text('frame', String(j.frame));
  text('speed', j.particle_steps_per_s === null ? '-' : sig(j.particle_steps_per_s, 3));
  text('eta', duration(j.eta_s));
  text('peak', j.peak ? sig(j.peak.stress_Pa / 1e6) + ' MPa (' + sig(j.peak.force_N_per_m / 1e3) + ' kN/m) at t = ' + sig(j.peak.time_s * 1e6) + ' us' : '-');
  text('crack', j.first_crack ? 't = ' + sig(j.first_crack.time_s * 1e6) + ' us, ' + j.first_crack.particles + ' particles' + (j.first_crack.fraction_of_peak === null ? '' : ', ' + sig(j.first_crack.fraction_of_peak, 3) + ' of the peak force') : '-');
  text('message', j.message.text || '-');
  $('message').className = j.message.error ? 'error' : '';
}

function showReload(j) {
  const r = j.reload, e = $('reload');
  if (!r || r.sequence === reloadSeen) return;
  reloadSeen = r.sequence;
  e.dataset.sequence = r.sequence;
  e.dataset.outcome = r.outcome;
  e.dataset.frame = r.frame;
  let html = '<div>' + r.outcome + ' at frame ' + r.frame + ' (t = ' + sig(r.time_s * 1e6) + ' us), seen ' + r.seen_utc + '</div>';
  for (const c of r.changes)
    html += '<div class="' + c.reload + '">' + esc(c.key) + ': ' + esc(c.before) + ' -> ' + esc(c.after) + ' (' + c.reload + ')</div>';
  for (const d of r.errors)
    html += '<div class="error reload-error">' + esc(d.file) + ':' + d.line + ': key ' + esc(d.key || '(none)') + ': ' + esc(d.message) + '</div>';
  if (r.error) html += '<div class="error">' + esc(r.error) + '</div>';
  e.innerHTML = html;
  e.className = r.errors.length || r.error ? 'error' : '';
}

function showParameters(j) {
  const seq = j.reload ? j.reload.sequence : 0;
  if (seq === paramsSeen) return;
  paramsSeen = seq;
  let html = '';
  for (const p of j.parameters)
    html += '<tr><td>' + esc(p.key) + '</td><td>' + esc(p.value) + '</td><td class="' + p.reload + '">' + p.reload + '</td></tr>';
  $('parameters').innerHTML = html;
}

function drawCurve() {
  const c = $('curve'), g = c.getContext('2d'), W = c.width, H = c.height, m = 48;
  g.clearRect(0, 0, W, H);
  g.fillStyle = '#fff'; g.fillRect(0, 0, W, H);
  let xmax = 1e-12, ymin = 0, ymax = 1e-9;
  for (const p of points) { xmax = Math.max(xmax, p[0]); for (let k = 1; k < 4; ++k) { ymax = Math.max(ymax, p[k] / 1e3); ymin = Math.min(ymin, p[k] / 1e3); } }
  const X = x => m + (W - m - 10) * x / xmax, Y = y => H - m + (m + 10 - H) * (y - ymin) / (ymax - ymin);
  g.strokeStyle = '#999'; g.beginPath(); g.moveTo(m, 10); g.lineTo(m, H - m); g.lineTo(W - 10, H - m); g.stroke();
  g.fillStyle = '#333'; g.font = '12px sans-serif';
  g.fillText('nominal strain (max ' + sig(xmax, 3) + ')', W / 2 - 60, H - 12);
  g.save(); g.translate(14, H / 2 + 50); g.rotate(-Math.PI / 2); g.fillText('platen force [kN/m]', 0, 0); g.restore();
  g.fillText(sig(ymax, 3), 4, 16); g.fillText(sig(ymin, 3), 4, H - m);
  [['#1565c0', 1], ['#c62828', 2], ['#222', 3]].forEach(([colour, k]) => {
    g.strokeStyle = colour; g.beginPath();
    points.forEach((p, i) => { const x = X(p[0]), y = Y(p[k] / 1e3); i ? g.lineTo(x, y) : g.moveTo(x, y); });
    g.stroke();
  });
}

async function fetchCurve(j) {
  if (j.curve.generation !== generation) { generation = j.curve.generation; points = []; shown = {}; }
  while (points.length < j.curve.rows) {
    const c = await (await fetch('/curves.json?from=' + points.length, { cache: 'no-store' })).json();
    if (c.generation !== generation || c.points.length === 0) break;
    points.push(...c.points);
  }
  drawCurve();
}

async function tick() {
  try {
    const r = await fetch('/live.json', { cache: 'no-store' });
    if (r.ok) {
      const j = await r.json();
      await fetchCurve(j);
      showPanel(j); showFrames(j); showReload(j); showParameters(j);
      text('status-line', 'updated ' + new Date().toLocaleTimeString() + ' (polling /live.json every 500 ms)');
    }
  } catch (err) {
    text('status-line', 'the run does not answer (' + err + '); it may have ended');
  }
  setTimeout(tick, 500);
}
tick();
)JS";

const char* const sweep_body = R"HTML(
<h1>rockfrac sweep: <span id="sweep">(loading)</span></h1>
<div id="status-line">polling /sweep.json every 1 s</div>
<table class="card" id="runs"><tr><th>#</th><th>run</th><th>varied</th><th>status</th>
  <th>rate [/s]</th><th>strength so far [MPa]</th><th>step</th><th>newest frame</th></tr></table>
)HTML";

const char* const sweep_script = R"JS(
const $ = id => document.getElementById(id);
const sig = (v, d = 4) => v === null || v === undefined ? '-' : Number(v.toPrecision(d)).toString();
async function tick() {
  try {
    const s = await (await fetch('/sweep.json', { cache: 'no-store' })).json();
    $('sweep').textContent = s.sweep;
    const table = $('runs');
    s.runs.forEach(r => {
      let row = $('run-' + r.index);
      if (!row) {
        row = table.insertRow(); row.id = 'run-' + r.index;
        for (let k = 0; k < 8; ++k) row.insertCell();
        row.cells[7].innerHTML = '<img style="max-width:160px">';
      }
      const cells = [String(r.index + 1), r.name, r.varied, r.status, sig(r.strain_rate_per_s),
                     r.strength_Pa === null ? '-' : sig(r.strength_Pa / 1e6), r.step === null ? '-' : String(r.step)];
      cells.forEach((t, k) => { if (row.cells[k].textContent !== t) row.cells[k].textContent = t; });
      const img = row.cells[7].firstChild, key = r.status + ':' + r.frame;
      if (r.frame !== null && img.dataset.key !== key) { img.dataset.key = key; img.src = '/run/' + r.index + '/live.png?f=' + r.frame; }
    });
    $('status-line').textContent = 'updated ' + new Date().toLocaleTimeString();
  } catch (err) {
    $('status-line').textContent = 'the sweep does not answer (' + err + '); it may have ended';
  }
  setTimeout(tick, 1000);
}
tick();
)JS";

std::string page(const char* title, const char* body, const char* script) {
  return std::string("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>") + title +
         "</title>\n<style>" + page_style + "</style></head>\n<body>" + body + "<script>" + script +
         "</script>\n</body></html>\n";
}

}  // namespace

const std::string& run_page_html() {
  static const std::string html = page("rockfrac live", run_body, run_script);
  return html;
}

const std::string& sweep_page_html() {
  static const std::string html = page("rockfrac sweep", sweep_body, sweep_script);
  return html;
}

}  // namespace rockfrac::app

// The viewer page (docs/viewer.md): a score list from the server, the editor, the stage and
// the timeline, and playback of the frames a run streams. `window.labansim` exposes the
// page's state for tests and the console: the frames received, the run's end message and
// diagnostics, and the first frame's latency.
import { Connection } from './connection.js';
import { Editor } from './editor.js';
import { Stage } from './stage.js';
import { Timeline } from './timeline.js';

const $ = (id) => document.getElementById(id);
const stage = new Stage($('stage'));
const timeline = new Timeline($('timeline'), $('tooltip'));
const editor = new Editor({ text: $('text'), backdrop: $('backdrop'), list: $('diagnostics'), drop: $('drop') },
                          (name, text) => { state.name = name; editor.value = text; run(); });
const connection = new Connection(`${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/api/run`);

const state = window.labansim = {
  name: 'edited.score',  // the editor's score as the server names it
  status: 'idle',         // idle, running, done, error
  frames: [],
  end: null,
  error: null,
  requestedAt: 0,
  firstFrameLatencyMs: null,  // from sending the request to the first frame's arrival
  startLatencyMs: null,       // ... to the start message's arrival
  current: 0,
  playing: false,
  speed: 1,
  run: (request) => run(request),
  timelineCount: () => timeline.count(),
};

function setStatus(text, error = false) {
  $('status').textContent = text;
  $('status').classList.toggle('error', error);
}

function showFrame(k) {
  if (state.frames.length === 0) return;
  state.current = Math.max(0, Math.min(state.frames.length - 1, k));
  const f = state.frames[state.current];
  stage.show(f);
  timeline.setTime(f.t);
  $('scrub').max = String(state.frames.length - 1);
  $('scrub').value = String(state.current);
  $('clock').textContent = `t = ${f.t.toFixed(3)} s (${f.time}) · frame ${state.current} / ${state.frames.length - 1}`;
}

async function run(request) {
  request = request ?? { name: state.name, text: editor.value };
  Object.assign(state, { status: 'running', frames: [], end: null, error: null, firstFrameLatencyMs: null });
  timeline.set(null);
  editor.mark([]);
  setStatus('running…');
  await connection.open();
  state.requestedAt = performance.now();
  await connection.run(request, {
    start(m) {
      state.startLatencyMs = performance.now() - state.requestedAt;
      stage.setFigures(m.figures, m.segments);
    },
    frame(m) {
      if (state.firstFrameLatencyMs === null) state.firstFrameLatencyMs = performance.now() - state.requestedAt;
      state.frames.push(m.frame);
      if (!state.playing) showFrame(state.frames.length - 1);
    },
    end(m) {
      state.end = m;
      timeline.set(m.timeline);
      showFrame(state.current);
      state.status = 'done';
      setStatus(`${m.frames} frames, ${m.cycles} cycles, ${m.messages} messages`);
    },
    error(m) {
      state.error = m;
      state.status = 'error';
      editor.mark(m.diagnostics ?? []);
      setStatus(m.diagnostics && m.diagnostics.length
                  ? `${m.diagnostics.length} error(s): ${m.diagnostics[0].line}:${m.diagnostics[0].column} ${m.diagnostics[0].message}`
                  : m.message, true);
    },
    closed() { if (state.status === 'running') { state.status = 'error'; setStatus('connection closed', true); } },
  });
}

// Playback: the score's time runs from where play began, times the speed.
let playClock = null;
function startClock() {
  playClock = { wall: performance.now(), t: state.frames.length ? state.frames[state.current].t : 0 };
}
function tick(now) {
  if (state.playing && state.frames.length > 1) {
    const f = state.frames;
    const target = playClock.t + ((now - playClock.wall) / 1000) * state.speed;
    let k = state.current;
    while (k + 1 < f.length && f[k + 1].t <= target) ++k;
    if (k !== state.current) showFrame(k);
    if (k === f.length - 1) state.playing = false;
  }
  $('play').textContent = state.playing ? '❚❚' : '▶';
  requestAnimationFrame(tick);
}
requestAnimationFrame(tick);

$('play').onclick = () => {
  if (!state.playing && state.current >= state.frames.length - 1) showFrame(0);
  state.playing = !state.playing;
  startClock();
};
$('step').onclick = () => { state.playing = false; showFrame(state.current + 1); };
$('step-back').onclick = () => { state.playing = false; showFrame(state.current - 1); };
$('scrub').oninput = (e) => { state.playing = false; showFrame(Number(e.target.value)); };
$('speed').onchange = (e) => { state.speed = Number(e.target.value); startClock(); };
$('run').onclick = () => run();
$('load').onclick = () => load($('scores').value);

async function load(path) {
  if (!path) return;
  const res = await fetch(`/api/score?path=${encodeURIComponent(path)}`);
  if (!res.ok) { setStatus(`${path}: ${res.status}`, true); return; }
  state.name = path.split('/').pop();
  editor.value = await res.text();
}

async function listScores() {
  const { scores } = await (await fetch('/api/scores')).json();
  $('scores').replaceChildren(...scores.map((s) => new Option(s, s)));
  const walk = scores.find((s) => s.endsWith('/walk.score') || s === 'walk.score');
  if (walk) $('scores').value = walk;
  await load($('scores').value);
  state.ready = true;
}
connection.open().catch((e) => setStatus(e.message, true));
listScores();

// The message timeline of a run (serve/run_job.hpp's "timeline"): a lane per processor, every
// message sent as a tick on its sender's lane at its cycle, the cycle under the playhead
// highlighted; hovering a tick shows the message.
const LANE_LABEL = 150;

export class Timeline {
  constructor(canvas, tooltip) {
    this.canvas = canvas;
    this.tooltip = tooltip;
    this.data = null;
    this.cycle = -1;
    canvas.addEventListener('mousemove', (e) => this.hover(e));
    canvas.addEventListener('mouseleave', () => { this.tooltip.hidden = true; });
    new ResizeObserver(() => this.draw()).observe(canvas);
  }

  /// The timeline of a finished run; null clears it.
  set(data) {
    this.data = data;
    if (data) {
      this.cycles = data.cycle_s.map(([c]) => c);
      this.times = data.cycle_s.map(([, s]) => s);
      this.index = new Map(this.cycles.map((c, i) => [c, i]));
      this.byCell = new Map();
      for (const m of data.messages) {
        const key = `${m[1]}:${this.index.get(m[0])}`;
        if (!this.byCell.has(key)) this.byCell.set(key, []);
        this.byCell.get(key).push(m);
      }
    }
    this.cycle = -1;
    this.background = null;
    this.draw();
  }

  /// The number of messages the timeline holds (0 when none).
  count() { return this.data ? this.data.messages.length : 0; }

  /// Moves the playhead to the last cycle that began at or before `seconds`.
  setTime(seconds) {
    if (!this.data) return;
    let lo = 0;
    let hi = this.times.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (this.times[mid] <= seconds + 1e-9) lo = mid; else hi = mid - 1;
    }
    if (lo !== this.cycle) { this.cycle = lo; this.draw(); }
  }

  geometry() {
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    const lanes = this.data ? this.data.lanes.length : 1;
    const columns = this.data ? Math.max(1, this.cycles.length) : 1;
    return { w, h, laneH: h / lanes, colW: (w - LANE_LABEL) / columns };
  }

  draw() {
    const c = this.canvas;
    c.width = c.clientWidth;
    c.height = c.clientHeight;
    const g = c.getContext('2d');
    g.clearRect(0, 0, c.width, c.height);
    if (!this.data || c.width === 0) return;
    if (!this.background || this.background.width !== c.width || this.background.height !== c.height) {
      this.background = this.lanesAndTicks(c.width, c.height);
    }
    g.drawImage(this.background, 0, 0);
    if (this.cycle >= 0) {
      const { laneH, colW } = this.geometry();
      g.fillStyle = 'rgba(255, 170, 0, 0.45)';
      g.fillRect(LANE_LABEL + this.cycle * colW, 0, Math.max(2, colW), laneH * this.data.lanes.length);
    }
  }

  /// The lanes and every message's tick, drawn once per size.
  lanesAndTicks(width, height) {
    const canvas = document.createElement('canvas');
    canvas.width = width;
    canvas.height = height;
    const g = canvas.getContext('2d');
    const { laneH, colW } = this.geometry();
    g.font = `${Math.max(6, Math.min(11, laneH - 1))}px ui-monospace, monospace`;
    this.data.lanes.forEach((lane, i) => {
      if (i % 2 === 0) { g.fillStyle = '#f0f0f0'; g.fillRect(0, i * laneH, width, laneH); }
      g.fillStyle = '#444';
      if (laneH >= 6) g.fillText(lane, 2, (i + 1) * laneH - 1);
    });
    g.fillStyle = '#1f4f99';
    for (const m of this.data.messages) {
      const col = this.index.get(m[0]);
      g.fillRect(LANE_LABEL + col * colW, m[1] * laneH + 1, Math.max(1, colW - 0.5), Math.max(1, laneH - 2));
    }
    return canvas;
  }

  hover(e) {
    if (!this.data) return;
    const r = this.canvas.getBoundingClientRect();
    const { laneH, colW } = this.geometry();
    const lane = Math.floor((e.clientY - r.top) / laneH);
    const col = Math.floor((e.clientX - r.left - LANE_LABEL) / colW);
    const here = this.byCell.get(`${lane}:${col}`);
    if (!here) { this.tooltip.hidden = true; return; }
    const d = this.data;
    const lines = here.slice(0, 8).map((m) => `${d.types[m[3]]}  ${d.lanes[m[1]]} → ${d.lanes[m[2]]}`);
    if (here.length > 8) lines.push(`… ${here.length - 8} more`);
    this.tooltip.textContent = `cycle ${this.cycles[col]}, t = ${this.times[col].toFixed(3)} s\n${lines.join('\n')}`;
    this.tooltip.style.left = `${Math.min(e.clientX - r.left + 12, r.width - 320)}px`;
    this.tooltip.style.top = '4px';
    this.tooltip.hidden = false;
  }
}

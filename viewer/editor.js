// The editor pane: the score's text in a textarea over a backdrop that marks each diagnostic's
// line and column; the diagnostics listed below (clicking one puts the caret there); a score
// file dropped on the pane replaces the text.
function escapeHtml(s) {
  return s.replace(/[&<>]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;' }[c]));
}

export class Editor {
  constructor({ text, backdrop, list, drop }, onDrop) {
    this.text = text;
    this.backdrop = backdrop;
    this.list = list;
    this.diagnostics = [];
    text.addEventListener('input', () => this.mark([]));
    text.addEventListener('scroll', () => {
      backdrop.scrollTop = text.scrollTop;
      backdrop.scrollLeft = text.scrollLeft;
    });
    drop.addEventListener('dragover', (e) => { e.preventDefault(); drop.classList.add('dragging'); });
    drop.addEventListener('dragleave', () => drop.classList.remove('dragging'));
    drop.addEventListener('drop', async (e) => {
      e.preventDefault();
      drop.classList.remove('dragging');
      const file = e.dataTransfer.files[0];
      if (file) onDrop(file.name, await file.text());
    });
  }

  get value() { return this.text.value; }
  set value(v) { this.text.value = v; this.mark([]); }

  /// Marks `diagnostics` ({line, column, message}, 1-based; line 0: the whole file).
  mark(diagnostics) {
    this.diagnostics = diagnostics;
    const lines = this.text.value.split('\n');
    const at = new Map();
    for (const d of diagnostics) if (d.line > 0) at.set(d.line, d);
    this.backdrop.innerHTML = lines.map((l, i) => {
      const d = at.get(i + 1);
      if (!d) return escapeHtml(l);
      const c = Math.max(0, Math.min(l.length, d.column - 1));
      const marked = `${escapeHtml(l.slice(0, c))}<mark data-line="${d.line}" data-column="${d.column}">` +
          `${escapeHtml(l.slice(c, c + 1) || ' ')}</mark>${escapeHtml(l.slice(c + 1))}`;
      return `<span class="error-line">${marked}</span>`;
    }).join('\n') + '\n';
    this.list.replaceChildren(...diagnostics.map((d) => {
      const li = document.createElement('li');
      li.textContent = `${d.line}:${d.column}: ${d.message}` +
          (d.expected ? ` (expected ${d.expected}${d.found ? `, found ${d.found}` : ''})` : '');
      li.addEventListener('click', () => this.select(d));
      return li;
    }));
  }

  /// Puts the caret at a diagnostic's line and column.
  select(d) {
    const lines = this.text.value.split('\n');
    let offset = 0;
    for (let i = 0; i < d.line - 1 && i < lines.length; ++i) offset += lines[i].length + 1;
    offset += Math.max(0, d.column - 1);
    this.text.focus();
    this.text.setSelectionRange(offset, offset + 1);
  }
}

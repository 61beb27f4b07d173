// The run protocol of `labansim serve` (serve/run_job.hpp): one WebSocket to /api/run per
// page, a request {"path"} or {"name","text"}, then start, frames, and end or error.
export class Connection {
  constructor(url) {
    this.url = url;
    this.socket = null;
    this.handlers = null;
  }

  open() {
    if (this.socket && this.socket.readyState <= WebSocket.OPEN) return this.ready;
    this.socket = new WebSocket(this.url);
    this.ready = new Promise((resolve, reject) => {
      this.socket.onopen = resolve;
      this.socket.onerror = () => reject(new Error(`cannot connect to ${this.url}`));
    });
    this.socket.onmessage = (e) => {
      const m = JSON.parse(e.data);
      const h = this.handlers;
      if (h && h[m.type]) h[m.type](m);
    };
    this.socket.onclose = () => {
      if (this.handlers && this.handlers.closed) this.handlers.closed();
      this.socket = null;
    };
    return this.ready;
  }

  /// Sends a run request; `handlers` get its messages by type (start, frame, end, error).
  async run(request, handlers) {
    await this.open();
    this.handlers = handlers;
    this.socket.send(JSON.stringify(request));
  }
}

// One WebSocket connection to tunnelsight-server's /ws: each binary message is one Envelope
// (proto/README.md, the same handshake and requests as on TCP, without the length prefix).
// request() resolves with the reply's body or rejects with a ServerError naming the field;
// pushes (keyframes, session states, scene extensions) go to the handlers given to onPush().
import { Envelope, ErrorCode, num } from './proto.js';

export class ServerError extends Error {
  constructor(reply, request) {
    const code = ErrorCode[reply.code] || 'ERROR_CODE_INTERNAL';
    super(`${reply.message}${reply.field ? ` (field ${reply.field})` : ''}`);
    this.code = code.replace('ERROR_CODE_', '');
    this.field = reply.field || '';
    this.request = request;
  }
}

/** The page's address for /ws: the same host and scheme (wss on https) as the page itself. */
export function defaultSocketUrl(location) {
  const scheme = location.protocol === 'https:' ? 'wss:' : 'ws:';
  return `${scheme}//${location.host}/ws`;
}

export class Client {
  constructor(url) {
    this.url = url;
    this.nextId = 1;
    this.pending = new Map();
    this.pushHandlers = new Map();
    this.closeHandlers = [];
    this.role = '';
    this.serverVersion = '';
    this.clockOffset = 0; // server clock minus performance.now()/1000, seconds
    this.clockRoundTrip = Infinity;
  }

  /** Opens the socket and does the Hello; resolves with the HelloReply. */
  connect(token) {
    return new Promise((resolve, reject) => {
      const ws = new WebSocket(this.url);
      ws.binaryType = 'arraybuffer';
      this.ws = ws;
      let greeted = false;
      ws.onopen = () => this.send(0, 'hello', { protocol_version: 1, client_name: 'tunnelsight-web/0.1.0', token });
      ws.onerror = () => {
        if (!greeted) reject(new Error(`cannot reach the server at ${this.url}`));
      };
      ws.onclose = (event) => {
        const why = event.reason || `the connection closed (code ${event.code})`;
        for (const { reject: fail } of this.pending.values()) fail(new Error(why));
        this.pending.clear();
        if (!greeted) reject(new Error(this.lastError || why));
        for (const fn of this.closeHandlers) fn(this.lastError || why);
      };
      ws.onmessage = (event) => {
        const env = Envelope.decode(new Uint8Array(event.data));
        const id = num(env.request_id);
        if (!greeted) {
          if (env.body === 'hello_reply') {
            greeted = true;
            this.role = env.hello_reply.role;
            this.serverVersion = env.hello_reply.server_version;
            resolve(env.hello_reply);
          } else if (env.body === 'error') {
            this.lastError = new ServerError(env.error, 'hello').message;
            reject(new ServerError(env.error, 'hello'));
          }
          return;
        }
        this.dispatch(id, env);
      };
    });
  }

  dispatch(id, env) {
    const waiter = this.pending.get(id);
    if (id !== 0 && waiter) {
      this.pending.delete(id);
      if (env.body === 'error') waiter.reject(new ServerError(env.error, waiter.name));
      else waiter.resolve(env[env.body]);
      return;
    }
    if (env.body === 'error') {
      // id 0: about the stream itself (timeout, shutdown); the close follows.
      this.lastError = new ServerError(env.error, 'stream').message;
      return;
    }
    const handler = this.pushHandlers.get(env.body);
    if (handler) handler(env[env.body]);
  }

  send(id, name, body) {
    this.ws.send(Envelope.encode({ request_id: id, [name]: body }).finish());
  }

  /** Sends `name` (an Envelope body field, e.g. 'dose_request') and waits for its reply. */
  request(name, body) {
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject, name });
      this.send(id, name, body);
    });
  }

  onPush(name, fn) {
    this.pushHandlers.set(name, fn);
  }

  onClose(fn) {
    this.closeHandlers.push(fn);
  }

  close() {
    if (this.ws) this.ws.close();
  }

  /** NTP-style offset (proto/README.md, "Clock sync"): the best of `count` exchanges. */
  async syncClock(count = 8) {
    for (let i = 0; i < count; i++) {
      const t1 = performance.now() / 1000;
      const reply = await this.request('clock_sync_request', { client_send_s: t1 });
      const t4 = performance.now() / 1000;
      const roundTrip = t4 - t1 - (reply.server_send_s - reply.server_receive_s);
      if (roundTrip < this.clockRoundTrip || i === 0) {
        this.clockRoundTrip = roundTrip;
        this.clockOffset = (reply.server_receive_s - t1 + (reply.server_send_s - t4)) / 2;
      }
    }
  }

  /** The server's monotonic clock now, seconds. */
  serverNow() {
    return performance.now() / 1000 + this.clockOffset;
  }
}

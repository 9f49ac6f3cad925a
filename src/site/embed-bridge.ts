/**
 * The embed page's postMessage API: the page that frames a widget can set its parameters, read
 * its readout, and hear its changes. Every message is an object with `pbr: 1` and a `type`:
 *
 *   in  { pbr: 1, type: 'hello' }                        -> { pbr: 1, type: 'ready', tag, values }
 *   in  { pbr: 1, type: 'set', name, value, id? }        -> { pbr: 1, type: 'result', id, ok, messages, values }
 *   in  { pbr: 1, type: 'get', id? }                     -> { pbr: 1, type: 'readout', id, readout, values }
 *   out { pbr: 1, type: 'change', name, value, source }  (to every origin that said hello)
 *
 * Checks: only the framing window (`event.source === window.parent`) is heard; with
 * `origin=<o1> <o2>` in the embed link only those origins are; a reply goes to the asking
 * origin and a change only to origins that said hello (never to '*'). A value goes through the
 * widget's schema, as an attribute would. Messages without `pbr: 1` belong to someone else and
 * are ignored; a malformed PBR Lab message gets an `error` reply.
 */
import type { ChangeDetail, PbrElement } from '../widgets/base/element';
import type { Schema } from '../state/schema';

export const PROTOCOL = 1;

type Widget = PbrElement<Schema>;

/** A readout as plain data (typed arrays become arrays; what JSON cannot hold is dropped). */
export function plainData(value: unknown): unknown {
  const text = JSON.stringify(value, (_k, v: unknown) =>
    ArrayBuffer.isView(v) && !(v instanceof DataView) ? Array.from(v as unknown as ArrayLike<number>) : v,
  );
  return text === undefined ? null : JSON.parse(text);
}

/** Whether `origin` may talk to the widget: any, or one of the embed link's `origin=` list. */
export function originAllowed(origin: string, allowed: readonly string[] | null): boolean {
  return allowed === null || allowed.includes(origin);
}

interface Request {
  readonly type: string;
  readonly id?: unknown;
  readonly name?: unknown;
  readonly value?: unknown;
}

function isRequest(data: unknown): data is Request & { pbr: number } {
  return typeof data === 'object' && data !== null && (data as { pbr?: unknown }).pbr === PROTOCOL;
}

/** The reply to one request. */
function answer(el: Widget, req: Request): Record<string, unknown> {
  const id = req.id ?? null;
  switch (req.type) {
    case 'hello':
      return { type: 'ready', tag: el.localName, values: plainData(el.values) };
    case 'get':
      return { type: 'readout', id, readout: plainData(el.readout), values: plainData(el.values) };
    case 'set': {
      if (typeof req.name !== 'string') return { type: 'error', id, message: 'set needs a parameter name (a string).' };
      const known = el.setParam(req.name, req.value, 'message');
      if (!known) return { type: 'error', id, message: `<${el.localName}> has no parameter ${JSON.stringify(req.name.slice(0, 60))}.` };
      return { type: 'result', id, ok: true, messages: el.messages, values: plainData(el.values) };
    }
    default:
      return { type: 'error', id, message: `Unknown message type ${JSON.stringify(String(req.type).slice(0, 60))}; use hello, get or set.` };
  }
}

/**
 * Connect `el` to the framing page. `allowed` is the embed link's origin list (null: any).
 * Returns a function that disconnects it.
 */
export function installBridge(el: Widget, allowed: readonly string[] | null, win: Window = window): () => void {
  const listeners = new Set<string>();
  const post = (origin: string, msg: Record<string, unknown>) => win.parent.postMessage({ pbr: PROTOCOL, ...msg }, origin);
  const onMessage = (e: MessageEvent) => {
    if (win.parent === win || e.source !== win.parent || !originAllowed(e.origin, allowed) || !isRequest(e.data)) return;
    if (e.data.type === 'hello') listeners.add(e.origin);
    post(e.origin, answer(el, e.data));
  };
  const onChange = (e: Event) => {
    const { name, value, source } = (e as CustomEvent<ChangeDetail>).detail;
    for (const origin of listeners) post(origin, { type: 'change', name, value: plainData(value), source });
  };
  win.addEventListener('message', onMessage);
  el.addEventListener('change', onChange);
  return () => {
    win.removeEventListener('message', onMessage);
    el.removeEventListener('change', onChange);
  };
}

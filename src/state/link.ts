/**
 * A page's widget state as a short string for a link (`lessons/x.html#s=1.eJy...`), and back.
 * No server keeps anything: the state is the link. Nothing here touches the DOM.
 *
 * Format, version 1: `1.` then base64url (RFC 4648 §5, no padding) of raw DEFLATE (RFC 1951,
 * fflate) of UTF-8 JSON `{ "w": [entry...], "f": key? }`, one entry per widget:
 * `{ "t": tag, "k": key, "p": { param: value }, "a": { attribute: text }, "x": { name: value } }`,
 * where `p` holds the widget's schema parameters (only those a link needs: see
 * PbrElement.linkEntry), `a` its other attributes (compact, label, controls, the lobe's
 * compare...) and `x` what is neither (the lobe's 3D camera). `f` is the key of the
 * widget the link was shared from, which the page scrolls to.
 *
 * Decoding checks the envelope only (length, version, base64url, inflated size, JSON shape);
 * every value still goes through its widget's schema when it is applied, exactly as an
 * attribute would, so a stale or hostile link is clamped or refused with the usual messages.
 */
import { deflateSync, inflateSync, strToU8 } from 'fflate';
import { clip } from '../format';

/** The version this code writes and reads; a link names its version before the first dot. */
export const LINK_VERSION = 1;
/**
 * The longest state text read: a link longer than this is refused before decoding. Generous
 * against real states (the fullest five-widget page encodes to well under 2,000 characters:
 * tests/unit/state/link.test.ts measures it) and small enough that decoding junk costs nothing.
 */
export const MAX_LINK_CHARS = 8192;
/** Inflated JSON larger than this is refused (a small link can inflate to a lot: a zip bomb). */
export const MAX_STATE_BYTES = 65536;
/** More widget entries than this are refused (no page has nearly as many widgets). */
export const MAX_ENTRIES = 64;
/** DEFLATE level: the states are tiny, so the slowest, smallest setting costs nothing. */
const DEFLATE_LEVEL = 9;

/** A parameter value as a link carries it: what a schema store holds. */
export type LinkValue = number | boolean | string | number[];

/** One widget's part of a link. */
export interface LinkEntry {
  /** The widget's tag, e.g. 'pbr-material'. */
  readonly t: string;
  /** Which widget of the page: its id, or `<tag>:<n>` for the n-th (from 1) of its tag without one. */
  readonly k: string;
  /** Schema parameters, by property name. */
  readonly p: Readonly<Record<string, LinkValue>>;
  /**
   * Other attributes, by attribute name: the text the attribute holds, or null for one the
   * page's markup had and the reader removed (a lobe's follow-pick switched off).
   */
  readonly a?: Readonly<Record<string, string | null>>;
  /** State that is neither (the lobe's 3D camera), by name; each widget checks its own. */
  readonly x?: Readonly<Record<string, unknown>>;
}

export interface LinkState {
  readonly w: readonly LinkEntry[];
  /** The key of the widget the link was shared from. */
  readonly f?: string;
}

export type Decoded = { readonly ok: true; readonly state: LinkState } | { readonly ok: false; readonly message: string };

/** The state as link text: `1.` + base64url(deflate(JSON)). */
export function encodeLink(state: LinkState): string {
  const json = JSON.stringify(state);
  return `${LINK_VERSION}.${toBase64Url(deflateSync(strToU8(json), { level: DEFLATE_LEVEL }))}`;
}

const ENVELOPE = /^(\d{1,6})\.([A-Za-z0-9_-]*)$/;

/** Read link text back; any failure is a sentence for the reader, never an exception. */
export function decodeLink(text: string): Decoded {
  const fail = (why: string): Decoded => ({ ok: false, message: `This link's saved state ${why}; the page shows its usual settings.` });
  if (text.length > MAX_LINK_CHARS) return fail(`is ${text.length} characters, more than the ${MAX_LINK_CHARS} a state can be`);
  const m = ENVELOPE.exec(text);
  if (!m) return fail(`(${JSON.stringify(clip(text))}) is not a PBR Lab state`);
  const version = Number(m[1]);
  if (version !== LINK_VERSION) return fail(`is version ${version}, and this PBR Lab reads version ${LINK_VERSION}`);
  const bytes = fromBase64Url(m[2]!);
  if (!bytes) return fail('is not valid base64url');
  const json = inflateBounded(bytes);
  if (json === null) return fail('could not be unpacked');
  if (json === undefined) return fail(`unpacks to more than ${MAX_STATE_BYTES} bytes`);
  let raw: unknown;
  try {
    raw = JSON.parse(json);
  } catch {
    return fail('is damaged (not JSON)');
  }
  const state = readState(raw);
  return state ? { ok: true, state } : fail('has the wrong shape');
}

/** Inflate at most MAX_STATE_BYTES: null when the data is not DEFLATE, undefined when too large. */
function inflateBounded(bytes: Uint8Array): string | null | undefined {
  // fflate writes into a fixed buffer without growing it and stops when it is full, so one byte
  // more than the limit tells "exactly at the limit" from "cut off".
  const out = new Uint8Array(MAX_STATE_BYTES + 1);
  let result: Uint8Array;
  try {
    result = inflateSync(bytes, { out });
  } catch {
    return null;
  }
  if (result.length > MAX_STATE_BYTES) return undefined;
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(result);
  } catch {
    return null;
  }
}

const isRecord = (x: unknown): x is Record<string, unknown> => typeof x === 'object' && x !== null && !Array.isArray(x);

/** The JSON's shape, or null. Values stay unchecked here: each widget's schema checks them. */
function readState(raw: unknown): LinkState | null {
  if (!isRecord(raw) || !Array.isArray(raw.w) || raw.w.length > MAX_ENTRIES) return null;
  if (raw.f !== undefined && typeof raw.f !== 'string') return null;
  const entries: LinkEntry[] = [];
  for (const e of raw.w) {
    if (!isRecord(e) || typeof e.t !== 'string' || typeof e.k !== 'string' || !isRecord(e.p)) return null;
    if ((e.a !== undefined && !isRecord(e.a)) || (e.x !== undefined && !isRecord(e.x))) return null;
    entries.push({
      t: e.t,
      k: e.k,
      p: e.p as Record<string, LinkValue>,
      ...(e.a ? { a: e.a as Record<string, string | null> } : {}),
      ...(e.x ? { x: e.x } : {}),
    });
  }
  return raw.f === undefined ? { w: entries } : { w: entries, f: raw.f };
}

const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';

/** base64url without padding (RFC 4648 §5). */
export function toBase64Url(bytes: Uint8Array): string {
  let out = '';
  for (let i = 0; i < bytes.length; i += 3) {
    const n = (bytes[i]! << 16) | ((bytes[i + 1] ?? 0) << 8) | (bytes[i + 2] ?? 0);
    const chars = Math.min(4, Math.ceil(((bytes.length - i) * 8) / 6));
    for (let c = 0; c < chars; c++) out += B64[(n >> (18 - 6 * c)) & 63];
  }
  return out;
}

/** base64url text back to bytes; null when it is not base64url (a length of 4n+1 cannot be). */
export function fromBase64Url(text: string): Uint8Array | null {
  if (text.length % 4 === 1) return null;
  const out = new Uint8Array(Math.floor((text.length * 6) / 8));
  let bits = 0;
  let acc = 0;
  let j = 0;
  for (const ch of text) {
    const v = B64.indexOf(ch);
    if (v < 0) return null;
    acc = (acc << 6) | v;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out[j++] = (acc >> bits) & 255;
    }
  }
  return out;
}

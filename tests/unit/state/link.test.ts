/**
 * The state-link codec (src/state/link.ts): every widget's every parameter survives a round
 * trip; the format is what it says (base64url checked against Node's own, DEFLATE against
 * zlib); and no input, however hostile, throws or gets through unchecked.
 */
import { deflateRawSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import { MAX_LINK_CHARS, MAX_STATE_BYTES, decodeLink, encodeLink, fromBase64Url, toBase64Url, type LinkState } from '../../../src/state/link';
import { WIDGET_SCHEMAS, allOtherValues } from '../../support/params';
import { PLAYGROUND_SCHEMA } from '../../../src/state/playground';
import { exerciseById } from '../../../src/widgets/playground/exercises/index';

const fullState = (): LinkState => ({
  w: Object.entries(WIDGET_SCHEMAS).map(([t, schema]) => ({ t, k: `${t}:1`, p: allOtherValues(schema) })),
  f: 'pbr-material:1',
});

/** A payload made by hand: `version.` + base64url(raw DEFLATE of `json`), as Node's zlib writes it. */
const handMade = (json: string, version = 1) => `${version}.${deflateRawSync(Buffer.from(json)).toString('base64url')}`;

describe('state links: round trip', () => {
  for (const [tag, schema] of Object.entries(WIDGET_SCHEMAS)) {
    it(`keeps every parameter of <${tag}>, each at a value other than its default`, () => {
      const state: LinkState = { w: [{ t: tag, k: 'x', p: allOtherValues(schema), a: { label: 'Ünïcode “label”', compact: '', gone: null } }] };
      const back = decodeLink(encodeLink(state));
      expect(back).toEqual({ ok: true, state });
      // The values really are other than the defaults, or the test could not see a dropped one.
      for (const [name, spec] of Object.entries(schema)) expect(state.w[0]!.p[name], name).not.toEqual(spec.default);
    });
  }

  it('keeps the shared widget and the order of the entries', () => {
    const state = fullState();
    expect(decodeLink(encodeLink(state))).toEqual({ ok: true, state });
  });

  it('stays short enough for a QR code: every widget with every parameter changed', () => {
    const text = encodeLink(fullState());
    // Reported, and bounded: QR version 25 at level L holds 1,273 bytes; the fullest page of five
    // widgets with every parameter changed must fit one, with room for the page's URL.
    console.info(`fullest five-widget state: ${text.length} characters`);
    expect(text.length).toBeLessThan(1000);
    expect(text.length).toBeLessThan(MAX_LINK_CHARS);
  });

  it('keeps a playground: every parameter, its text and its own uniforms', () => {
    const entry = {
      t: 'pbr-playground',
      k: 'pg',
      p: allOtherValues(PLAYGROUND_SCHEMA),
      x: { source: 'uniform float uScale; // @slider 0 2 1 "Scale"\nfloat D_GGX(float NdotH, float NxH2, float alpha) { return 0.0; }', 'uniform.uScale': 1.5 },
    };
    expect(decodeLink(encodeLink({ w: [entry], f: 'pg' }))).toEqual({ ok: true, state: { w: [entry], f: 'pg' } });
  });

  it('stays short enough for a QR code: the longest realistic state, a 40-line shader beside every other widget changed', () => {
    // The playground's longest starter text, grown to 40 lines with the reader's own comments
    // (what an edited exercise looks like), every playground parameter changed, two uniforms.
    const starter = exerciseById('common-mistakes')!.solution.split('\n');
    const lines = [
      ...starter,
      ...Array.from({ length: Math.max(0, 40 - starter.length) }, (_, i) => `// note ${i + 1}: tried roughness ${(0.1 * i).toFixed(1)} here`),
    ].slice(0, 40);
    expect(lines).toHaveLength(40);
    const playground = {
      t: 'pbr-playground',
      k: 'pg',
      p: allOtherValues(PLAYGROUND_SCHEMA),
      x: { source: lines.join('\n'), 'uniform.uA': 0.25, 'uniform.uTint': '#ff8800' },
    };
    const text = encodeLink({ ...fullState(), w: [...fullState().w, playground] });
    // Reported, and bounded: a QR code (version 40, level L) holds 2,953 bytes; the link must fit
    // one with room for the page's URL (under 200 characters).
    console.info(`a 40-line playground beside five changed widgets: ${text.length} characters`);
    expect(text.length).toBeLessThan(2953 - 200);
  });

  it('reads what Node writes: raw DEFLATE and base64url are the standard ones', () => {
    const state = fullState();
    expect(decodeLink(handMade(JSON.stringify(state)))).toEqual({ ok: true, state });
    const bytes = Uint8Array.from({ length: 1000 }, (_, i) => (i * 7919 + (i >> 3)) & 255);
    for (let n = 0; n <= 7; n++) {
      const slice = bytes.subarray(0, 100 + n);
      expect(toBase64Url(slice)).toBe(Buffer.from(slice).toString('base64url'));
      expect(fromBase64Url(toBase64Url(slice))).toEqual(slice);
    }
  });
});

describe('state links: hostile or stale text', () => {
  const refused = (text: string) => {
    const r = decodeLink(text);
    expect(r.ok).toBe(false);
    return r.ok ? '' : r.message;
  };

  it('refuses text that is not a state, saying why and that the page keeps its settings', () => {
    expect(refused('hello')).toMatch(/is not a PBR Lab state; the page shows its usual settings/);
    expect(refused('')).toMatch(/not a PBR Lab state/);
    expect(refused('1.ab!d')).toMatch(/not a PBR Lab state/);
    expect(refused('1.abcde')).toMatch(/not valid base64url/);
  });

  it('names a version it cannot read', () => {
    expect(refused(handMade(JSON.stringify(fullState()), 2))).toMatch(/version 2, and this PBR Lab reads version 1/);
  });

  it('refuses 100 kB of junk before decoding it', () => {
    expect(refused(`1.${'A'.repeat(100_000)}`)).toMatch(/100002 characters, more than the 8192/);
  });

  it('refuses a small link that unpacks to more than MAX_STATE_BYTES (a zip bomb)', () => {
    const bomb = handMade(`{"w":[],"x":"${' '.repeat(10 * MAX_STATE_BYTES)}"}`);
    expect(bomb.length).toBeLessThan(MAX_LINK_CHARS);
    expect(refused(bomb)).toMatch(/unpacks to more than 65536 bytes/);
  });

  it('refuses data that is not DEFLATE, not UTF-8, not JSON, or JSON of the wrong shape', () => {
    expect(refused(`1.${Buffer.from('not deflate at all').toString('base64url')}`)).toMatch(/could not be unpacked|damaged|not JSON/);
    expect(refused(`1.${deflateRawSync(Buffer.from([0xff, 0xfe, 0x00])).toString('base64url')}`)).toMatch(/could not be unpacked/);
    expect(refused(handMade('{"w": [1, 2'))).toMatch(/not JSON/);
    for (const json of [
      '[]',
      '{"w": {}}',
      '{"w": [{"t": 1, "k": "a", "p": {}}]}',
      '{"w": [{"t": "x", "k": "a"}]}',
      '{"w": [], "f": 3}',
      '{"w": [{"t":"x","k":"a","p":{},"a":[]}]}',
    ])
      expect(refused(handMade(json)), json).toMatch(/wrong shape/);
    expect(refused(handMade(JSON.stringify({ w: Array.from({ length: 65 }, () => ({ t: 'x', k: 'a', p: {} })) })))).toMatch(/wrong shape/);
  });

  it('leaves values unchecked for the widget: out-of-range and odd values come through as they are', () => {
    const r = decodeLink(handMade('{"w":[{"t":"pbr-material","k":"a","p":{"roughness":5,"metallic":"lots","albedo":{"x":1}}}]}'));
    expect(r.ok && r.state.w[0]!.p).toEqual({ roughness: 5, metallic: 'lots', albedo: { x: 1 } });
  });

  it('never throws, whatever the text (2,000 random strings from the link alphabet and beyond)', () => {
    let seed = 12345;
    const random = () => {
      seed = (seed * 1103515245 + 12345) % 2 ** 31;
      return seed / 2 ** 31;
    };
    const alphabet = '01.ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_=+/%é\u0000';
    for (let i = 0; i < 2000; i++) {
      const len = Math.floor(random() * 80);
      let text = random() < 0.5 ? '1.' : '';
      for (let j = 0; j < len; j++) text += alphabet[Math.floor(random() * alphabet.length)];
      expect(() => decodeLink(text)).not.toThrow();
    }
  });
});

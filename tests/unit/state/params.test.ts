import { describe, expect, test } from 'vitest';
import { formatCompare, parseCompare, LOBE_SCHEMA } from '../../../src/state/lobe';
import { ENERGY_SCHEMA } from '../../../src/state/energy';
import { ParamStore } from '../../../src/state/schema';
import { hexToLinear } from '../../../src/color/srgb';
import { toHexColor } from '../../../src/color/luminance';

describe('lobe and energy parameters (src/state schema)', () => {
  test('out-of-range view angles are clamped below 90 deg, where n.v = 0', () => {
    const store = new ParamStore(LOBE_SCHEMA);
    const warn = console.warn;
    console.warn = () => {};
    try {
      expect(store.set('theta', '120', 'attribute')).toBe(true);
      expect(store.get('theta')).toBe(89);
      expect(store.allMessages()[0]).toMatch(/theta="120" is outside \[0, 89\]/);
      store.set('phi', '-5', 'attribute');
      expect(store.get('phi')).toBe(0);
      expect(store.set('scale', 'cubic', 'attribute')).toBe(false);
      expect(store.get('scale')).toBe('linear');
      expect(store.allMessages().length).toBe(3);
    } finally {
      console.warn = warn;
    }
  });

  test('the energy plot opens at roughness 1, the headline case', () => {
    expect(new ParamStore(ENERGY_SCHEMA).get('roughness')).toBe(1);
  });

  test('hex colours round-trip through linear RGB', () => {
    for (const hex of ['#c4704a', '#000000', '#ffffff', '#0a0b0c']) expect(toHexColor(hexToLinear(hex))).toBe(hex);
  });
});

describe('compare attribute', () => {
  test('takes key:value pairs', () => {
    expect(parseCompare('geometry:smith-height-correlated fresnel:exact').value).toEqual({
      shading: null,
      model: { geometry: 'smith-height-correlated', fresnel: 'exact' },
    });
    expect(parseCompare('shading:blinn-phong').value).toEqual({ shading: 'blinn-phong', model: {} });
    expect(parseCompare('multi-scatter:true,diffuse:burley').value).toEqual({ shading: null, model: { multiScatter: true, diffuse: 'burley' } });
    expect(parseCompare(null)).toEqual({ value: null, message: null });
  });

  test('drops bad pairs with a message and keeps good ones', () => {
    const p = parseCompare('geometry:beckmann fresnel:exact colour');
    expect(p.value).toEqual({ shading: null, model: { fresnel: 'exact' } });
    expect(p.message).toContain('"geometry:beckmann"');
    expect(p.message).toContain('"colour"');
    expect(parseCompare('geometry:nope').value).toBeNull();
  });

  test('formats back to the same spec', () => {
    for (const text of ['geometry:smith-separable', 'shading:blinn-phong', 'fresnel:exact multi-scatter:true']) {
      expect(parseCompare(formatCompare(parseCompare(text).value)).value).toEqual(parseCompare(text).value);
    }
  });
});

import { describe, expect, it } from 'vitest';
import { DEFAULT_MODEL, allModels } from '../../src/brdf/index';
import { SHADER_FILES } from '../../src/gl/core/shaderLoader';
import type { MaterialVariant } from '../../src/gl/material/variants';
import {
  DEFAULT_VARIANT,
  VARIANT_VOCABULARY_DEFINES,
  cloneVariant,
  makeVariant,
  validateVariant,
  variantBuildOptions,
  variantDefines,
  variantFromModel,
  variantKey,
  variantModel,
} from '../../src/gl/material/variants';
import { DIMENSIONS, coveredVariants } from '../glsl/variantCoverage';

describe('DEFAULT_VARIANT', () => {
  it('is the TS reference model with every term on, no view, no mistake', () => {
    expect(variantModel(DEFAULT_VARIANT)).toEqual(DEFAULT_MODEL);
    expect(Object.values(DEFAULT_VARIANT.terms).every(Boolean)).toBe(true);
    expect(DEFAULT_VARIANT.debugView).toBe('none');
    expect(DEFAULT_VARIANT.shading).toBe('cook-torrance');
    expect(DEFAULT_VARIANT.precision).toBe('highp');
    expect(DEFAULT_VARIANT.mistakes).toEqual({ linearRoughness: false, noFresnel: false, zeroF0: false, bakedLighting: false, normalMap: 'none' });
  });

  it('is frozen, nested objects included (a widget must copy it, not edit it)', () => {
    expect(() => ((DEFAULT_VARIANT as { geometry: string }).geometry = 'smith-separable')).toThrow(TypeError);
    expect(() => ((DEFAULT_VARIANT.terms as { D: boolean }).D = false)).toThrow(TypeError);
    const copy = cloneVariant(DEFAULT_VARIANT);
    copy.terms.D = false;
    expect(DEFAULT_VARIANT.terms.D).toBe(true);
  });
});

describe('variantKey', () => {
  it('is the same for equal variants however the object was built', () => {
    const a = makeVariant({ geometry: 'smith-separable', terms: { G: false } });
    const shuffled = JSON.parse(JSON.stringify(a, Object.keys(a).reverse())) as MaterialVariant;
    const b: MaterialVariant = { ...shuffled, terms: { specular: true, diffuse: true, F: true, G: false, D: true }, mistakes: { ...a.mistakes } };
    expect(variantKey(b)).toBe(variantKey(a));
  });

  it('changes with every single field, for every value', () => {
    const base = variantKey(DEFAULT_VARIANT);
    const seen = new Set([base]);
    for (const d of DIMENSIONS)
      for (const value of d.values) {
        const v = cloneVariant(DEFAULT_VARIANT);
        d.set(v, value);
        const key = variantKey(v);
        if (JSON.stringify(v) === JSON.stringify(DEFAULT_VARIANT)) expect(key).toBe(base);
        else {
          expect(seen.has(key), `${d.name} = ${String(value)}`).toBe(false);
          seen.add(key);
        }
      }
  });

  it('is unique across the variants the checks compile (key <-> define set)', () => {
    const variants = coveredVariants();
    const keys = new Set(variants.map(variantKey));
    const defineSets = new Set(variants.map((v) => JSON.stringify([variantDefines(v), v.precision])));
    expect(keys.size).toBe(variants.length);
    expect(defineSets.size).toBe(variants.length);
  });
});

describe('variantDefines', () => {
  it('gives every define a 0/1 flag or a vocabulary symbol', () => {
    for (const v of coveredVariants())
      for (const [name, value] of Object.entries(variantDefines(v))) expect(value === '0' || value === '1' || value in VARIANT_VOCABULARY_DEFINES, `${name}=${value}`).toBe(true);
  });

  it('keeps symbol ids distinct within each choice', () => {
    const byPrefix = new Map<string, Set<string>>();
    for (const [symbol, id] of Object.entries(VARIANT_VOCABULARY_DEFINES)) {
      const prefix = symbol.replace(/_[A-Z0-9]+$/, '');
      const ids = byPrefix.get(prefix) ?? new Set();
      expect(ids.has(id), symbol).toBe(false);
      byPrefix.set(prefix, ids.add(id));
    }
    expect(VARIANT_VOCABULARY_DEFINES.GEOMETRY_SMITH_HEIGHT_CORRELATED).toBeDefined();
  });

  it('names only defines some shader reads (no dead switch)', () => {
    const all = Object.values(SHADER_FILES).join('\n');
    for (const name of Object.keys(variantDefines(DEFAULT_VARIANT))) expect(all.match(new RegExp(`#(?:el)?if[^\\n]*\\b${name}\\b`, 'g'))?.length ?? 0, name).toBeGreaterThan(0);
  });

  it('passes the precision as the stage precision, not as a define', () => {
    const o = variantBuildOptions(makeVariant({ precision: 'mediump' }));
    expect(o.precision).toBe('mediump');
    expect(Object.keys(o.defines).some((k) => /PRECISION|MEDIUMP/.test(k))).toBe(false);
  });
});

describe('validateVariant', () => {
  it('refuses what is not a variant, naming the field', () => {
    const bad = (patch: Record<string, unknown>) => () => validateVariant({ ...cloneVariant(DEFAULT_VARIANT), ...patch } as MaterialVariant);
    expect(bad({ geometry: 'beckmann' })).toThrow(/variant\.geometry: "beckmann"/);
    expect(bad({ multiScatter: 'yes' })).toThrow(/variant\.multiScatter/);
    expect(bad({ terms: { ...DEFAULT_VARIANT.terms, G: 1 } })).toThrow(/variant\.terms\.G/);
    expect(bad({ terms: undefined })).toThrow(/variant\.terms/);
    expect(bad({ mistakes: { ...DEFAULT_VARIANT.mistakes, normalMap: 'object' } })).toThrow(/variant\.mistakes\.normalMap/);
    expect(() => variantKey({ ...cloneVariant(DEFAULT_VARIANT), debugView: 'V' as never })).toThrow(RangeError);
  });
});

describe('variantFromModel', () => {
  it('round-trips every TS model and keeps the rest of the base', () => {
    const base = makeVariant({ debugView: 'F', precision: 'mediump' });
    for (const model of allModels()) {
      const v = variantFromModel(model, base);
      expect(variantModel(v)).toEqual(model);
      expect(v.debugView).toBe('F');
      expect(v.precision).toBe('mediump');
    }
    expect(() => variantFromModel({ geometry: 'nope' as never })).toThrow(RangeError);
  });
});

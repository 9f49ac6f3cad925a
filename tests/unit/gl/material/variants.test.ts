import { describe, expect, it } from 'vitest';
import { DEFAULT_MODEL, DIFFUSE_MODELS, FRESNEL_MODELS, GEOMETRY_MODELS, allModels } from '../../../../src/brdf/index';
import { SHADER_FILES } from '../../../../src/gl/core/shaderLoader';
import { variantFromParams } from '../../../../src/gl/material/params';
import type { MaterialVariant } from '../../../../src/gl/material/variants';
import {
  DEFAULT_VARIANT,
  VARIANT_ROWS,
  VARIANT_VOCABULARY_DEFINES,
  cloneVariant,
  makeVariant,
  rowValues,
  validateVariant,
  variantBuildOptions,
  variantDefines,
  variantFromModel,
  variantKey,
  variantModel,
} from '../../../../src/gl/material/variants';
import { defaults } from '../../../../src/state/schema';
import { MATERIAL_SCHEMA, VARIANT_TABLE } from '../../../../src/state/material';
import { DIMENSIONS, coveredVariants } from '../../../glsl/variantCoverage';

describe('the variant table (src/state/material.ts VARIANT_TABLE)', () => {
  it('is one flat row per parameter: each key its parameter, each row in the material schema', () => {
    for (const [key, row] of Object.entries(VARIANT_TABLE)) {
      expect(row.param.name).toBe(key);
      expect(MATERIAL_SCHEMA[key as keyof typeof MATERIAL_SCHEMA]).toBe(row.param);
    }
    expect(Object.keys(DEFAULT_VARIANT)).toEqual(Object.keys(VARIANT_TABLE));
  });

  it('lists the TS reference models in their order, so the GLSL symbol ids match src/brdf', () => {
    expect(rowValues(VARIANT_TABLE.geometry)).toEqual(GEOMETRY_MODELS);
    expect(rowValues(VARIANT_TABLE.fresnel)).toEqual(FRESNEL_MODELS);
    expect(rowValues(VARIANT_TABLE.diffuse)).toEqual(DIFFUSE_MODELS);
  });

  it('gives every define once, and names a kind each row can take', () => {
    const defines = VARIANT_ROWS.flatMap((row) => (row.kind === 'precision' ? [] : [row.define]));
    expect(new Set(defines).size).toBe(defines.length);
    for (const row of VARIANT_ROWS) expect(row.param.type, row.param.name).toBe(row.kind === 'flag' ? 'boolean' : 'enum');
  });

  it("maps a widget's parameters to the variant of its table fields, a hovered term overriding the view", () => {
    const params = { ...defaults(MATERIAL_SCHEMA), geometry: 'smith-separable' as const, termG: false, roughness: 0.9 };
    const v = variantFromParams(params);
    expect(v).toEqual({ ...DEFAULT_VARIANT, geometry: 'smith-separable', termG: false });
    expect(variantFromParams(params, 'F').view).toBe('F');
  });
});

describe('DEFAULT_VARIANT', () => {
  it('is the TS reference model with every term on, no view, no mistake: the schema defaults', () => {
    expect(variantModel(DEFAULT_VARIANT)).toEqual(DEFAULT_MODEL);
    expect([DEFAULT_VARIANT.termD, DEFAULT_VARIANT.termG, DEFAULT_VARIANT.termF, DEFAULT_VARIANT.termDiffuse, DEFAULT_VARIANT.termSpecular]).toEqual([
      true,
      true,
      true,
      true,
      true,
    ]);
    expect(DEFAULT_VARIANT.view).toBe('none');
    expect(DEFAULT_VARIANT.shading).toBe('cook-torrance');
    expect(DEFAULT_VARIANT.precision).toBe('highp');
    expect([
      DEFAULT_VARIANT.mistakeLinearRoughness,
      DEFAULT_VARIANT.mistakeNoFresnel,
      DEFAULT_VARIANT.mistakeZeroF0,
      DEFAULT_VARIANT.mistakeBakedLighting,
    ]).toEqual([false, false, false, false]);
    expect(DEFAULT_VARIANT.normalMap).toBe('none');
    expect(variantFromParams(defaults(MATERIAL_SCHEMA))).toEqual(DEFAULT_VARIANT);
  });

  it('is frozen (a widget must copy it, not edit it)', () => {
    expect(() => ((DEFAULT_VARIANT as { geometry: string }).geometry = 'smith-separable')).toThrow(TypeError);
    const copy = cloneVariant(DEFAULT_VARIANT);
    copy.termD = false;
    expect(DEFAULT_VARIANT.termD).toBe(true);
  });
});

describe('variantKey', () => {
  it('is the same for equal variants however the object was built', () => {
    const a = makeVariant({ geometry: 'smith-separable', termG: false });
    const b = Object.fromEntries(Object.entries(a).reverse()) as unknown as MaterialVariant;
    expect(JSON.stringify(b)).not.toBe(JSON.stringify(a));
    expect(variantKey(b)).toBe(variantKey(a));
    expect(variantKey(a)).toContain('BRDF_GEOMETRY=GEOMETRY_SMITH_SEPARABLE;');
    expect(variantKey(a)).toContain('BRDF_TERM_G=0;');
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
      for (const [name, value] of Object.entries(variantDefines(v)))
        expect(value === '0' || value === '1' || value in VARIANT_VOCABULARY_DEFINES, `${name}=${value}`).toBe(true);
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
    for (const name of Object.keys(variantDefines(DEFAULT_VARIANT)))
      expect(all.match(new RegExp(`#(?:el)?if[^\\n]*\\b${name}\\b`, 'g'))?.length ?? 0, name).toBeGreaterThan(0);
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
    expect(bad({ termG: 1 })).toThrow(/variant\.termG/);
    expect(bad({ termG: undefined })).toThrow(/variant\.termG/);
    expect(bad({ normalMap: 'object' })).toThrow(/variant\.normalMap/);
    expect(bad({ precision: 'lowp' })).toThrow(/variant\.precision/);
    expect(() => variantKey({ ...cloneVariant(DEFAULT_VARIANT), view: 'V' as never })).toThrow(RangeError);
  });
});

describe('variantFromModel', () => {
  it('round-trips every TS model and keeps the rest of the base', () => {
    const base = makeVariant({ view: 'F', precision: 'mediump' });
    for (const model of allModels()) {
      const v = variantFromModel(model, base);
      expect(variantModel(v)).toEqual(model);
      expect(v.view).toBe('F');
      expect(v.precision).toBe('mediump');
    }
    expect(() => variantFromModel({ geometry: 'nope' as never })).toThrow(RangeError);
  });
});

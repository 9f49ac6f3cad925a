/**
 * The picked point of <pbr-material>: every term at that pixel from the TS reference (what the
 * `pbr-pick` event carries and a <pbr-lobe follow-pick> follows), and its table.
 */
import type { BrdfTerms, BrdfValue, LessonSwitches, Material, ResolvedModel, Vec3 } from '../../brdf/index';
import { alphaFromRoughness, directionalReflectance, evaluateBlinnPhong, evaluateLessonTerms, roughnessFloor } from '../../brdf/index';
import { dot, normalize } from '../../brdf/vec3';
import type { DirectionalLight } from '../../gl/material/programs';
import { materialFromParams, modelFromParams, uniformsFromParams } from '../../gl/material/params';
import type { LinkableTerm, MaterialParams } from '../../state/material';
import { valueTable, type TableRow } from '../base/table';

/** phi steps of the picked point's R(v) integral: ~1e-5 accurate, ~10 ms per pick here. */
const PICK_REFLECTANCE_PHI_STEPS = 64;

export interface PickDetail {
  /** Where on the canvas, in CSS pixels from its top-left corner. */
  canvas: { x: number; y: number };
  point: Vec3;
  n: Vec3;
  v: Vec3;
  /** Direction to the key light (the one the readout is for). */
  l: Vec3;
  material: Material;
  model: ResolvedModel;
  /** The shading model the sphere shows ('blinn-phong' is the legacy baseline of lesson 2). */
  shading: 'cook-torrance' | 'blinn-phong';
  /**
   * The terms at (n, v, l) as the picture computes them (the reference with the lesson's switches,
   * mistakes and precision floor), or null where the BRDF is zero (light below the horizon).
   */
  terms: BrdfTerms | null;
  /** f_r at (n, v, l) as the sphere computes it: Cook-Torrance (= terms) or legacy Blinn-Phong. */
  lobes: BrdfValue;
  /**
   * R(v) = integral f_r (n.l) dω_l per channel: the fraction of uniform white light this point
   * reflects toward the viewer (energy conservation: <= 1), from the TS reference.
   */
  reflectance: Vec3;
  /**
   * The radiance the picture shows at this point before exposure, tone mapping and encoding:
   * L_out = sum_i f_r(v, l_i) E_i (n.l_i) over every light of the scene. Like the terms, at the
   * geometric normal with the material's albedo and without a debug view (a normal map, the
   * baked-lighting mistake or a term shown alone change the picture, not this).
   */
  radiance: Vec3;
}

/** Where a pick hit the surface (canvas position, the point, its normal and view direction). */
export interface PickHit {
  x: number;
  y: number;
  point: Vec3;
  n: Vec3;
  v: Vec3;
}

/** The switches, mistakes and precision the picture is drawn with (the same variant parameters). */
export function lessonSwitches(p: MaterialParams): LessonSwitches {
  return {
    termD: p.termD,
    termG: p.termG,
    termF: p.termF,
    termDiffuse: p.termDiffuse,
    termSpecular: p.termSpecular,
    mistakeLinearRoughness: p.mistakeLinearRoughness,
    mistakeNoFresnel: p.mistakeNoFresnel,
    mistakeZeroF0: p.mistakeZeroF0,
    precision: p.precision,
  };
}

const ZERO: Vec3 = [0, 0, 0];

/**
 * L_out = sum_i f_r(v, l_i) E_i (n.l_i), E_i = colour x intensity (the irradiance at normal
 * incidence), as shaders/material.frag sums it (src/gl/material/programs.ts gives E_i). A light at
 * or below the horizon adds nothing (the BRDF is zero there, and the shader skips it).
 */
export function pickRadiance(brdf: (toLight: Vec3) => BrdfValue, n: Vec3, lights: readonly DirectionalLight[]): Vec3 {
  let sum = ZERO;
  for (const light of lights) {
    const l = normalize(light.direction);
    const NdotL = l ? dot(n, l) : 0;
    if (!l || !(NdotL > 0)) continue;
    const { diffuse: d, specular: s } = brdf(l);
    const [r, g, b] = light.color;
    const k = light.intensity * NdotL;
    sum = [sum[0] + (d[0] + s[0]) * r * k, sum[1] + (d[1] + s[1]) * g * k, sum[2] + (d[2] + s[2]) * b * k];
  }
  return sum;
}

/**
 * The pick of one point under the current parameters, as the picture computes it: the lesson's
 * term switches and mistakes and the precision's roughness floor (src/brdf/lesson.ts). R(v), the slow part, depends only on the
 * material, the model, the shading and the point's n and v (not on the lights or the display),
 * so it is kept and recomputed only when one of those changes.
 */
export class PickEvaluator {
  private cache: { key: unknown[]; value: Vec3 } | null = null;

  evaluate(hit: PickHit, p: MaterialParams): PickDetail {
    const material = materialFromParams(p);
    const model = modelFromParams(p);
    const lights = uniformsFromParams(p).lights; // the picture's lights (element.ts applyToView)
    const l = lights[0]!.direction; // the key light
    const switches = lessonSwitches(p);
    const terms = evaluateLessonTerms(material, hit.n, hit.v, l, model, switches);
    const shading = p.shading;
    const brdf = (toLight: Vec3): BrdfValue => {
      if (shading === 'blinn-phong') {
        // shadeBlinnPhong (shaders/lesson/shading.glsl): the legacy lobes, the lobe switches kept.
        const legacy = evaluateBlinnPhong(material, hit.n, hit.v, toLight);
        return { diffuse: switches.termDiffuse ? legacy.diffuse : ZERO, specular: switches.termSpecular ? legacy.specular : ZERO };
      }
      const t = evaluateLessonTerms(material, hit.n, hit.v, toLight, model, switches);
      return t ? { diffuse: t.diffuse, specular: t.specular } : { diffuse: ZERO, specular: ZERO };
    };
    const reflectance = this.reflectance(brdf, material, model, shading, switches, hit.n, hit.v);
    const radiance = pickRadiance(brdf, hit.n, lights);
    return { canvas: { x: hit.x, y: hit.y }, point: hit.point, n: hit.n, v: hit.v, l, material, model, shading, terms, lobes: brdf(l), reflectance, radiance };
  }

  private reflectance(
    brdf: (toLight: Vec3) => BrdfValue,
    material: Material,
    model: ResolvedModel,
    shading: PickDetail['shading'],
    switches: LessonSwitches,
    n: Vec3,
    v: Vec3,
  ): Vec3 {
    const key: unknown[] = [
      shading,
      ...material.albedo,
      material.metallic,
      material.roughness,
      ...Object.values(model),
      ...Object.values(switches),
      ...n,
      ...v,
    ];
    const cached = this.cache;
    if (cached && cached.key.length === key.length && cached.key.every((k, i) => Object.is(k, key[i]))) {
      return [...cached.value];
    }
    const total = (toLight: Vec3): Vec3 => {
      const f = brdf(toLight);
      return [f.diffuse[0] + f.specular[0], f.diffuse[1] + f.specular[1], f.diffuse[2] + f.specular[2]];
    };
    const value = directionalReflectance(total, n, v, alphaFromRoughness(material.roughness, roughnessFloor(switches.precision)), PICK_REFLECTANCE_PHI_STEPS);
    this.cache = { key, value };
    return [...value];
  }
}

/** A BRDF value to 4 significant digits (exponent form outside everyday magnitudes). */
export function fmt(x: number): string {
  if (x === 0) return '0';
  const a = Math.abs(x);
  return a >= 1e4 || a < 1e-3 ? x.toExponential(3) : x.toPrecision(4);
}
const vec = (v: Vec3) => `(${v.map((c) => c.toFixed(3)).join(', ')})`;
const rgb = (v: Vec3) => v.map(fmt).join(', ');

/** The rows of the picked-point table: label, value, and the equation term the row is. */
function pickRows(d: PickDetail): [string, string, LinkableTerm?][] {
  const rows: [string, string, LinkableTerm?][] = [
    ['n', vec(d.n)],
    ['v', vec(d.v)],
    ['l', vec(d.l)],
  ];
  const t = d.terms;
  if (t && d.shading === 'blinn-phong') {
    rows.push(
      ['h', vec(t.h)],
      ['n·l, n·v', `${t.NdotL.toFixed(3)}, ${t.NdotV.toFixed(3)}`],
      ['n·h', t.NdotH.toFixed(3)],
      ['diffuse f_d (r, g, b)', rgb(d.lobes.diffuse), 'diffuse'],
      ['highlight k_s (n·h)^s (r, g, b)', rgb(d.lobes.specular), 'specular'],
    );
  } else if (t) {
    rows.push(
      ['h', vec(t.h)],
      ['n·l, n·v', `${t.NdotL.toFixed(3)}, ${t.NdotV.toFixed(3)}`],
      ['n·h, v·h', `${t.NdotH.toFixed(3)}, ${t.VdotH.toFixed(3)}`],
      ['α = roughness²', fmt(t.alpha)],
      ['D', fmt(t.D), 'D'],
      ['G', fmt(t.G), 'G'],
      ['4 (n·l)(n·v)', fmt(4 * t.NdotL * t.NdotV), 'denominator'],
      ['F (r, g, b)', rgb(t.F), 'F'],
      ['diffuse f_d (r, g, b)', rgb(t.diffuse), 'diffuse'],
      ['specular f_s (r, g, b)', rgb(t.specular), 'specular'],
    );
  }
  rows.push(['reflected energy R(v), white light = 1 (r, g, b)', rgb(d.reflectance)]);
  return rows;
}

/** The picked point as a table; the row of the equation term being pointed at is highlighted. */
export function pickTable(d: PickDetail, linkedTerm: LinkableTerm | null): HTMLTableElement {
  const model = d.shading === 'blinn-phong' ? 'legacy Blinn-Phong: no D, G or F' : 'TS reference';
  const caption = d.terms
    ? `Picked point (${model}, key light; values per steradian where a BRDF)`
    : 'Picked point: the light is below the horizon, so the BRDF is zero';
  const rows = pickRows(d).map(([label, value, term]): TableRow => [label, value, term && term === linkedTerm ? 'linked' : undefined]);
  return valueTable(caption, rows);
}

/** What the status line says after a pick. */
export function pickSentence(d: PickDetail): string {
  const t = d.terms;
  return t
    ? `Picked a point: n·l ${t.NdotL.toFixed(3)}, D ${fmt(t.D)}, G ${fmt(t.G)}.`
    : 'Picked a point where the light is below the horizon: the BRDF is zero there.';
}

/**
 * What <pbr-material> reports: the `readout` property's type, and the canvas's text
 * alternative, which follows every parameter that changes the picture.
 */
import type { Vec3 } from '../../brdf/index';
import type { DebugView } from '../../gl/material/params';
import { MATERIAL_SCHEMA, type LinkableTerm, type MaterialParams } from '../../state/material';
import { formatValue } from '../../state/schema';
import type { PickDetail } from './pick';
import { wrapDegrees } from './interaction';

export interface MaterialReadout {
  params: MaterialParams;
  albedoLinear: Vec3;
  alpha: number;
  F0: Vec3;
  /** The debug view shown now (an equation hover overrides the `view` parameter). */
  view: DebugView;
  /** The equation term being pointed at, or null. */
  linkedTerm: LinkableTerm | null;
  pick: PickDetail | null;
}

/** Words for where the key light is, seen from the camera. */
function lightWords(p: MaterialParams): string {
  const rel = wrapDegrees(p.lightAzimuth - p.cameraAzimuth);
  const side = Math.abs(rel) < 20 ? '' : rel > 0 ? 'right' : 'left';
  const depth = Math.abs(rel) > 110 ? 'behind' : '';
  const el = p.lightElevation - p.cameraElevation;
  const vert = el > 20 ? 'upper' : el < -20 ? 'lower' : '';
  const words = [vert, side, depth].filter(Boolean).join(' ');
  return words ? `lit from the ${words}` : 'lit from the front';
}

/** The canvas's text alternative: follows every parameter that changes the picture. */
export function textAlternative(p: MaterialParams, view: DebugView, linked: LinkableTerm | null): string {
  const S = MATERIAL_SCHEMA;
  const off = (['termD', 'termG', 'termF', 'termDiffuse', 'termSpecular'] as const).filter((k) => !p[k]).map((k) => S[k].label);
  const parts = [
    `${p.surface === 'plane' ? 'Plane' : 'Sphere'}: albedo ${p.albedo}, metallic ${p.metallic.toFixed(2)}, roughness ${p.roughness.toFixed(2)}`,
    `${lightWords(p)}${p.lights > 1 ? ` plus ${p.lights - 1} dimmer light${p.lights > 2 ? 's' : ''}` : ''}, ${formatValue(S.lightIntensity, p.lightIntensity)}`,
    p.shading === 'blinn-phong'
      ? 'Blinn-Phong shading'
      : `${S.geometry.options.find((o) => o.value === p.geometry)?.label}, ${p.fresnel} Fresnel, ${p.diffuse} diffuse${p.multiScatter ? ', multiple scattering' : ''}`,
  ];
  if (view !== 'none') parts.push(`showing ${view} alone${linked ? ' (from the equation)' : ''}`);
  if (off.length) parts.push(`switched off: ${off.join(', ')}`);
  if (p.exposure !== 0) parts.push(`exposure ${formatValue(S.exposure, p.exposure)}`);
  return `${parts.join('; ')}.`;
}

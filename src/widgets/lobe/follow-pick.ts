/**
 * `follow-pick` of <pbr-lobe>: which `pbr-pick` events (from src/widgets/material/pick.ts) the
 * lobe follows, and what a pick sets: its material, its model, and its view angle and slice
 * from the frame of (n, v, l) (src/plots/lobe.ts frameOfPick), plus the light direction to mark.
 */
import { toHexColor } from '../../color/luminance';
import { MAX_VIEW_ANGLE_DEG, type LobeValues } from '../../state/lobe';
import { frameOfPick } from '../../plots/lobe';
import { RAD_TO_DEG } from '../../plots/lobe-plot';
import type { PickDetail } from '../material/pick';

/**
 * The pick an event carries if the lobe follows it: `follow` is the follow-pick attribute
 * (null: off; '' or 'true': any material; else the id of the one material to follow).
 */
export function followedPick(e: Event, follow: string | null): PickDetail | null {
  if (follow === null) return null;
  const target = e.target instanceof Element ? e.target : null;
  if (follow !== '' && follow !== 'true' && target?.id !== follow) return null;
  const d = (e as CustomEvent<PickDetail>).detail;
  if (!d?.n || !d.v || !d.l || !d.material) return null;
  return d;
}

export interface PickedLobe {
  /** Parameter values to set, in this order. */
  values: [keyof LobeValues & string, unknown][];
  /** Signed slice angle of the light direction (radians), or null when the frame is degenerate. */
  light: number | null;
}

/** What a pick sets on the lobe. */
export function lobeOfPick(d: PickDetail): PickedLobe {
  const values: PickedLobe['values'] = [
    ['albedo', toHexColor(d.material.albedo)],
    ['metallic', d.material.metallic],
    ['roughness', d.material.roughness],
  ];
  if (d.model) {
    values.push(['geometry', d.model.geometry], ['fresnel', d.model.fresnel], ['diffuse', d.model.diffuse], ['multiScatter', d.model.multiScatter]);
  }
  const frame = frameOfPick(d.n, d.v, d.l);
  if (!frame) return { values, light: null };
  values.push(['theta', Math.min(MAX_VIEW_ANGLE_DEG, frame.thetaV * RAD_TO_DEG)], ['phi', frame.phi * RAD_TO_DEG]);
  return { values, light: frame.tL };
}

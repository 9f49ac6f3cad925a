/**
 * The current pixel of <pbr-ibl>'s comparison images (the centre until the reader clicks one):
 * its n·v, its LUT lookup against the TS quadrature, where the prefiltered map is read, and the
 * three radiances; its place is marked on the split view and its lookup on the LUT.
 */
import { alphaFromRoughness, dominantDirectionMix, splitSum, type Vec3 } from '../../brdf/index';
import { COMPARE_SIZE } from '../../gl/ibl/constants';
import { lutAt } from './lut-view';
import { hasImages, pickRows, type PixelReadout } from './readout';
import { valueTable } from '../base/table';

const PIXEL_CAPTION = 'The current pixel (linear radiance); its LUT lookup is marked on the LUT';
import type { IblContext } from './views';

/** A pixel of the COMPARE_SIZE^2 images, x right, y up from the bottom row. */
export interface Pixel {
  x: number;
  y: number;
}

export class PickPanel {
  /** The pixel clicked, or null for the centre. */
  pick: Pixel | null = null;
  private readonly box: HTMLElement;
  private readonly marker: HTMLElement;
  private readonly lutMarker: HTMLElement;

  constructor(
    root: ShadowRoot,
    private readonly ctx: IblContext,
  ) {
    this.box = root.querySelector<HTMLElement>('.pick')!;
    this.marker = root.querySelector<HTMLElement>('.pick-marker')!;
    this.lutMarker = root.querySelector<HTMLElement>('.lut-marker')!;
  }

  readout(): PixelReadout | null {
    const { engine: e, mods: m, params: p } = this.ctx;
    if (!m || !hasImages(e)) return null;
    const at = this.pick ?? { x: COMPARE_SIZE >> 1, y: COMPARE_SIZE >> 1 };
    const hit = m.scene.tracePixel(p.scene, at.x, at.y, COMPARE_SIZE, COMPARE_SIZE);
    const k = at.y * COMPARE_SIZE + at.x;
    if (!hit || !e.mask(k)) return null;
    const NdotV = Math.max(0, hit.n[0] * hit.v[0] + hit.n[1] * hit.v[1] + hit.n[2] * hit.v[2]);
    const img = e.images;
    const rgb = (a: Float32Array): Vec3 => [a[4 * k]!, a[4 * k + 1]!, a[4 * k + 2]!];
    const exact = splitSum(NdotV, p.roughness, { geometry: p.geometry });
    return {
      x: at.x,
      y: at.y,
      NdotV,
      roughness: p.roughness,
      splitSum: rgb(img.splitSum),
      groundTruth: e.groundTruthAt(k),
      three: e.targets.threeReady ? rgb(img.three) : null,
      lut: lutAt(e, NdotV, p.roughness),
      exact: { scale: exact.scale, bias: exact.bias },
      directionMix: p.dominantDirection ? dominantDirectionMix(NdotV, p.roughness, { geometry: p.geometry }) : null,
    };
  }

  /** The table and the two markers (hidden until the images exist). */
  render(): void {
    const r = this.readout();
    if (!r) {
      this.box.hidden = true;
      this.marker.hidden = true;
      this.lutMarker.hidden = true;
      return;
    }
    this.box.hidden = false;
    place(this.marker, (r.x + 0.5) / COMPARE_SIZE, (r.y + 0.5) / COMPARE_SIZE);
    this.marker.hidden = this.pick === null;
    place(this.lutMarker, r.NdotV, r.roughness);
    this.lutMarker.hidden = false;
    this.box.replaceChildren(valueTable(PIXEL_CAPTION, pickRows(r, this.pick !== null, alphaFromRoughness(r.roughness) ** 2)));
  }
}

/** Put a marker at (u, v) of its stage, v up. */
function place(marker: HTMLElement, u: number, v: number): void {
  marker.style.left = `${u * 100}%`;
  marker.style.top = `${(1 - v) * 100}%`;
}

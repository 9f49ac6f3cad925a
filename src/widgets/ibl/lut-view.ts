/**
 * Step 4 of <pbr-ibl>'s pipeline: the DFG LUT (scale in red, bias in green; n·v to the right,
 * roughness up), read out under the cursor (pointer or arrow keys: ./interaction.ts) against the
 * TS quadrature. The current pixel's lookup is marked on it by ./pick.ts.
 */
import { splitSum } from '../../brdf/index';
import type { IblEngine } from '../../gl/ibl/engine';
import { lutSentence, type LutCursorReadout } from './readout';
import type { DrawFrame, IblContext, IblViews } from './views';

/** A point of the LUT's domain: n·v and roughness, each in [0, 1]. */
export interface LutPoint {
  NdotV: number;
  roughness: number;
}

/** The GPU LUT at (n.v, roughness): bilinear between its nodes i / (N - 1), as the shader reads it. */
export function lutAt(e: IblEngine | null, NdotV: number, roughness: number): { scale: number; bias: number } {
  const nodes = e?.lutNodes;
  const n = e?.lut?.size ?? 0;
  if (!nodes || n < 2) return { scale: NaN, bias: NaN };
  const axis = (t: number): [number, number, number] => {
    const x = Math.min(1, Math.max(0, t)) * (n - 1);
    const i0 = Math.min(n - 2, Math.floor(x));
    return [i0, i0 + 1, x - i0];
  };
  const [i0, i1, fx] = axis(NdotV);
  const [j0, j1, fy] = axis(roughness);
  const at = (i: number, j: number, c: number) => nodes[2 * (j * n + i) + c]!;
  const lerp2 = (c: number) => (at(i0, j0, c) * (1 - fx) + at(i1, j0, c) * fx) * (1 - fy) + (at(i0, j1, c) * (1 - fx) + at(i1, j1, c) * fx) * fy;
  return { scale: lerp2(0), bias: lerp2(1) };
}

export class LutView {
  /** Where the reader points on the LUT, or null. */
  cursor: LutPoint | null = null;
  private readonly out: HTMLElement;
  private readonly marker: HTMLElement;

  constructor(
    root: ShadowRoot,
    private readonly views: IblViews,
    private readonly ctx: IblContext,
  ) {
    this.out = root.querySelector<HTMLElement>('.lut-readout')!;
    this.marker = root.querySelector<HTMLElement>('.lut-cursor')!;
    views.add('lut', root.querySelector<HTMLCanvasElement>('canvas[data-view="lut"]')!, (_, f) => this.draw(f));
  }

  get canvas(): HTMLCanvasElement {
    return this.views.canvas('lut');
  }

  /** Move the cursor (null: the pointer left) and show its read-out. */
  setCursor(point: LutPoint | null): void {
    this.cursor = point;
    this.render();
  }

  draw({ renderer, display: d, engine: e, options: o }: DrawFrame): void {
    if (e.lut) d.drawLut(renderer, o, e.lut.texture, e.lut.size);
    else d.drawBlank(renderer);
  }

  cursorReadout(): LutCursorReadout | null {
    const c = this.cursor;
    if (!c) return null;
    const exact = splitSum(c.NdotV, c.roughness, { geometry: this.ctx.params.geometry });
    return { ...c, lut: lutAt(this.ctx.engine, c.NdotV, c.roughness), exact: { scale: exact.scale, bias: exact.bias } };
  }

  /** The read-out under the cursor, and the cursor's square. */
  render(): void {
    const r = this.cursorReadout();
    this.out.textContent = lutSentence(r);
    this.marker.hidden = !r;
    if (!r) return;
    this.marker.style.left = `${r.NdotV * 100}%`;
    this.marker.style.top = `${(1 - r.roughness) * 100}%`;
  }

  describe(): void {
    this.views.label('lut', 'The DFG lookup table: scale in red, bias in green; n·v increases to the right, roughness upwards. Arrow keys move the cursor.');
  }
}

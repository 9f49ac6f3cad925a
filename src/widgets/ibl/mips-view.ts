/**
 * Step 3 of <pbr-ibl>'s pipeline: the specular prefiltered chain, one figure per mip (seen with
 * n = v = R), each captioned with the roughness it is filtered for; the mips this material's
 * lod falls between are highlighted.
 */
import { ENV_CUBE_SIZE, PREFILTER_LEVELS, levelRoughness, prefilterSamplesAt, roughnessToLod } from '../../gl/ibl/constants';
import { lodNote, mipCaption, mipLabel, type MipInfo } from './readout';
import type { DrawFrame, IblContext, IblViews, ViewKind } from './views';

export class MipsView {
  private readonly box: HTMLElement;
  private readonly note: HTMLElement;

  constructor(
    root: ShadowRoot,
    views: IblViews,
    private readonly ctx: IblContext,
  ) {
    this.box = root.querySelector<HTMLElement>('.mips')!;
    this.note = root.querySelector<HTMLElement>('.mips-note')!;
    for (let m = 0; m < PREFILTER_LEVELS; m++) {
      const fig = document.createElement('figure');
      fig.className = 'mip';
      const canvas = document.createElement('canvas');
      canvas.dataset.view = `mip-${m}`;
      canvas.setAttribute('role', 'img');
      fig.append(canvas, document.createElement('figcaption'));
      this.box.append(fig);
      views.add(`mip-${m}`, canvas, (k, f) => this.draw(k, f));
    }
  }

  /** Each mip: its roughness, size and samples per texel under the current settings. */
  info(): MipInfo[] {
    const samples = this.ctx.params.prefilterSamples;
    return Array.from({ length: PREFILTER_LEVELS }, (_, m) => ({
      level: m,
      roughness: levelRoughness(m),
      size: Math.max(1, ENV_CUBE_SIZE >> m),
      samples: prefilterSamplesAt(m, samples),
    }));
  }

  /** Draw one mip of the prefiltered chain (blank until it is built). */
  draw(kind: ViewKind, { renderer, display: d, engine: e, params: p, options: o }: DrawFrame): void {
    const chain = e.env?.prefilteredChain({ strategy: p.strategy, fis: p.fis, samples: p.prefilterSamples });
    if (chain) d.drawCube(renderer, o, chain.value, Number(kind.slice(4)));
    else d.drawBlank(renderer);
  }

  /** Captions, text alternatives, the highlight and the lod note. */
  render(): void {
    const roughness = this.ctx.params.roughness;
    const current = roughnessToLod(roughness);
    for (const info of this.info()) {
      const fig = this.box.children[info.level] as HTMLElement | undefined;
      if (!fig) continue;
      const text = mipCaption(info);
      const cap = fig.querySelector('figcaption')!;
      if (cap.textContent !== text) cap.textContent = text;
      fig.classList.toggle('current', Math.abs(current - info.level) < 1);
      fig.querySelector('canvas')!.setAttribute('aria-label', mipLabel(info));
    }
    this.note.textContent = lodNote(roughness, current);
  }
}

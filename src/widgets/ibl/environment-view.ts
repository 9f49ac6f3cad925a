/**
 * The first steps of <pbr-ibl>'s pipeline: the environment as loaded (latitude-longitude) and
 * its diffuse irradiance E(n) / π, from the 9 SH coefficients, by cosine convolution, or the
 * difference of the two on the heat ramp (the reader's choice: ./interaction.ts).
 */
import type { Vec3 } from '../../brdf/index';
import type { IrradianceView } from '../../gl/ibl/display';
import { environmentInfo } from '../../gl/ibl/environmentList';
import { shIrradiance } from '../../gl/ibl/sh9';
import type { DrawFrame, IblContext, IblViews, ViewKind } from './views';

const IRRADIANCE_WORDS: Readonly<Record<IrradianceView, string>> = {
  sh: 'from 9 spherical-harmonic coefficients',
  convolution: 'by cosine convolution',
  difference: 'difference between the SH and convolution irradiance',
};

export class EnvironmentView {
  /** What the irradiance view shows. */
  irradianceView: IrradianceView = 'sh';
  private readonly legend: HTMLElement;

  constructor(
    root: ShadowRoot,
    private readonly views: IblViews,
    private readonly ctx: IblContext,
  ) {
    this.legend = root.querySelector<HTMLElement>('.irr-legend')!;
    for (const kind of ['environment', 'irradiance'] as const) {
      views.add(kind, root.querySelector<HTMLCanvasElement>(`canvas[data-view="${kind}"]`)!, (k, f) => this.draw(k, f));
    }
  }

  /** Show SH, convolution or their difference. */
  showIrradiance(view: IrradianceView): void {
    this.irradianceView = view;
    this.views.invalidate('all', ['irradiance']);
    this.describe();
  }

  /** Draw the environment (once decoded) or the irradiance (once precomputed). */
  draw(kind: ViewKind, { renderer, display: d, engine: e, params: p, options: o }: DrawFrame): void {
    const env = e.env;
    if (!env) {
      d.drawBlank(renderer);
      return;
    }
    if (kind === 'environment') {
      d.drawEquirect(renderer, o, env.equirect);
      return;
    }
    const cube = env.irradianceCube({ samples: p.irradianceSamples, fis: true });
    if (!cube) d.drawBlank(renderer);
    else d.drawIrradiance(renderer, o, this.irradianceView, env.sh, cube.value, irradianceHeatMax(env.sh));
  }

  /** The text alternatives, and the ramp's legend when the difference shows. */
  describe(): void {
    const info = environmentInfo(this.ctx.params.environment);
    this.views.label('environment', `The environment ${info.label} as a latitude-longitude map: ${info.description}`);
    const irr = IRRADIANCE_WORDS[this.irradianceView];
    this.views.label(
      'irradiance',
      this.irradianceView === 'difference' ? `Heat map of the ${irr}.` : `Diffuse irradiance divided by pi, ${irr}, as a latitude-longitude map.`,
    );
    this.legend.hidden = this.irradianceView !== 'difference';
  }
}

/** Top of the irradiance-difference ramp: 10% of the brightest SH irradiance / pi on a coarse grid. */
function irradianceHeatMax(sh: readonly Vec3[]): number {
  let max = 0;
  for (let j = 0; j < 16; j++)
    for (let i = 0; i < 32; i++) {
      const phi = ((i + 0.5) / 32 - 0.5) * 2 * Math.PI;
      const lat = ((j + 0.5) / 16 - 0.5) * Math.PI;
      const e = shIrradiance(sh, [Math.cos(lat) * Math.cos(phi), Math.sin(lat), Math.cos(lat) * Math.sin(phi)]);
      max = Math.max(max, Math.max(e[0], e[1], e[2]) / Math.PI);
    }
  return 0.1 * max;
}

/**
 * The curves <pbr-energy> draws, and their computation in slices: E(n·v) for the current
 * roughness (six curves of 65 nodes) and E_avg against roughness (six curves of 21 nodes, ~1e5
 * BRDF integrals in all), each yielding to the page between slices so the page stays responsive.
 * A hidden panel's curves are not computed (they are when it is shown).
 */
import { albedoCurve, averageCurveAsync, energyHeadline, energyKeys, type EnergyHeadline, type EnergyPoint } from '../../plots/energy';
import type { EnergyValues } from '../../state/energy';
import { ALBEDO_NODES } from './albedo-view';
import { AVERAGE_NODES } from './average-view';
import { curveName, keyId } from './readout';

/** Let the page run (paint, input) before the next slice. */
const nextTask = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

export interface EnergyHeadlines {
  single: EnergyHeadline;
  compensated: EnergyHeadline;
}

/** What a computation reports as it goes. */
export interface ComputeProgress {
  /** true once a newer computation has started (or the element left the page) */
  cancelled(): boolean;
  /** a curve was added: draw */
  drawn(): void;
  /** the busy line's text ('' when done) */
  busy(text: string): void;
}

export class EnergyCurves {
  /** E(n·v) curves at `albedoRoughness`, by keyId */
  private albedo = new Map<string, EnergyPoint[]>();
  private albedoRoughness = NaN;
  /** curves of the previous roughness, drawn until their replacements are computed */
  private staleAlbedo = new Map<string, EnergyPoint[]>();
  private average = new Map<string, EnergyPoint[]>();
  private headlines: EnergyHeadlines | null = null;

  /** The E(n·v) curves of `roughness` (none while they belong to another roughness). */
  albedoAt(roughness: number): ReadonlyMap<string, EnergyPoint[]> {
    return this.albedoRoughness === roughness ? this.albedo : new Map();
  }

  /** The E(n·v) curves to draw: the current ones over the previous roughness's. */
  albedoDrawn(): Map<string, EnergyPoint[]> {
    return new Map([...this.staleAlbedo, ...this.albedo]);
  }

  averageCurves(): ReadonlyMap<string, EnergyPoint[]> {
    return this.average;
  }

  /** The highlighted geometry's numbers at `roughness`, single scattering and compensated. */
  headline(roughness: number, geometry: EnergyValues['geometry']): EnergyHeadlines {
    const h = this.headlines;
    if (h && h.single.roughness === roughness && h.single.geometry === geometry) return h;
    this.headlines = {
      single: energyHeadline(roughness, { geometry, multiScatter: false }),
      compensated: energyHeadline(roughness, { geometry, multiScatter: true }),
    };
    return this.headlines;
  }

  /** Every curve of the shown panels is computed. */
  isComplete({ roughness, view }: EnergyValues): boolean {
    const n = energyKeys().length;
    const albedo = view === 'average' || (this.albedoRoughness === roughness && this.albedo.size === n);
    return albedo && (view === 'albedo' || this.average.size === n);
  }

  /** Compute every missing curve of the shown panels; curves already known are kept. */
  async compute({ roughness, view }: EnergyValues, progress: ComputeProgress): Promise<void> {
    if (view !== 'average') {
      if (!(await this.computeAlbedo(roughness, progress))) return;
    }
    if (view !== 'albedo') {
      if (!(await this.computeAverage(progress))) return;
    }
    progress.busy('');
  }

  /** The E(n·v) curves; false when cancelled. */
  private async computeAlbedo(roughness: number, progress: ComputeProgress): Promise<boolean> {
    if (this.albedoRoughness !== roughness) {
      this.staleAlbedo = new Map([...this.staleAlbedo, ...this.albedo]);
      this.albedo = new Map();
      this.albedoRoughness = roughness;
    }
    for (const key of energyKeys()) {
      if (this.albedo.has(keyId(key))) continue;
      await nextTask();
      if (progress.cancelled()) return false;
      this.albedo.set(keyId(key), albedoCurve(roughness, key, ALBEDO_NODES));
      progress.drawn();
    }
    this.staleAlbedo = new Map();
    return true;
  }

  /** The E_avg curves; false when cancelled. */
  private async computeAverage(progress: ComputeProgress): Promise<boolean> {
    for (const key of energyKeys()) {
      if (this.average.has(keyId(key))) continue;
      progress.busy(`Computing E_avg for ${curveName(key)}…`);
      const curve = await averageCurveAsync(key, AVERAGE_NODES, nextTask);
      if (progress.cancelled()) return false;
      this.average.set(keyId(key), curve);
      progress.drawn();
    }
    return true;
  }
}

/**
 * The energy-gain overlay's table, kept current for one playground: after each good compile
 * (the reader's file set) and each change of the material sliders, the directional albedo of
 * the reader's BRDF over n.v is computed again on the page's context
 * (src/gl/playground/energy-table.ts, loaded on demand with the probe), ENERGY_DEBOUNCE_MS after
 * the last change so that a dragged slider computes once, and handed to `onTable` (null while
 * none belongs to the current text). One run at a time; a newer change wins.
 */
import type { Material } from '../../brdf/index';
import { getPageRenderer } from '../../gl/core/renderer';
import type { ShaderFileSet } from '../../gl/core/shaderLoader';
import type { PlaygroundProbe } from '../../gl/playground/probe';

/** Quiet time after a compile or a slider change before the table is computed. */
export const ENERGY_DEBOUNCE_MS = 150;

export class EnergyTableKeeper {
  private files: ShaderFileSet | null = null;
  private material: Material | null = null;
  private probe: PlaygroundProbe | null = null;
  private timer: ReturnType<typeof setTimeout> | 0 = 0;
  private seq = 0;

  constructor(private readonly onTable: (table: Float32Array | null) => void) {}

  /** The reader's compiled text changed: the old table is dropped (it was another BRDF's). */
  setProgram(files: ShaderFileSet): void {
    this.files = files;
    this.seq++;
    this.dropProbe();
    this.onTable(null);
    this.schedule();
  }

  /** The sliders' material; the table follows if it changed (the old one stays meanwhile). */
  setMaterial(material: Material): void {
    const m = this.material;
    if (m && m.metallic === material.metallic && m.roughness === material.roughness && m.albedo.every((c, i) => c === material.albedo[i])) return;
    this.material = material;
    this.schedule();
  }

  /** The context was lost and is back: the probe's programs are gone; compute again. */
  restart(): void {
    this.seq++;
    this.dropProbe();
    this.onTable(null);
    this.schedule();
  }

  dispose(): void {
    clearTimeout(this.timer);
    this.seq++;
    this.dropProbe();
  }

  private schedule(): void {
    if (!this.files || !this.material) return;
    clearTimeout(this.timer);
    this.timer = setTimeout(() => void this.compute(), ENERGY_DEBOUNCE_MS);
  }

  private async compute(): Promise<void> {
    const seq = ++this.seq;
    const files = this.files;
    const material = this.material;
    const page = getPageRenderer();
    if (!files || !material || !page.hasContext()) return;
    const gl = page.renderer.getContext() as WebGL2RenderingContext;
    try {
      const { energyTable, energyProbe } = await import('../../gl/playground/energy-table');
      if (seq !== this.seq) return;
      if (!this.probe || this.probe.gl !== gl) {
        this.dropProbe();
        this.probe = energyProbe(gl, files);
      }
      const table = await energyTable(this.probe, material);
      if (seq === this.seq && !gl.isContextLost()) this.onTable(table);
    } catch {
      // A text the probe cannot build (the sphere compiled it, so: a lost context): no table, nothing marked.
      if (seq === this.seq) this.onTable(null);
    }
  }

  private dropProbe(): void {
    this.probe?.dispose();
    this.probe = null;
  }
}

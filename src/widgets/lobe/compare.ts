/**
 * The comparison of <pbr-lobe>: the `compare` attribute read (src/state/lobe.ts parses it) into
 * the model drawn beside the main one, and the "Compare with" picker of presets, which writes
 * that attribute; a `compare` that is no preset is shown as a "Custom" option.
 */
import { resolveModel } from '../../brdf';
import { formatCompare, parseCompare, type CompareSpec } from '../../state/lobe';
import type { LobeModel } from '../../plots/lobe';

/** The current comparison: what the `compare` attribute asked for, read once per change. */
export class Comparison {
  private spec: CompareSpec | null = null;
  /** The comparison as compare-attribute text ('' for none). */
  text = '';

  /** Read a `compare` attribute; returns whether the comparison changed and the message (or null). */
  read(raw: string | null): { changed: boolean; message: string | null } {
    const parsed = parseCompare(raw);
    const text = formatCompare(parsed.value);
    const changed = text !== this.text;
    this.spec = parsed.value;
    this.text = text;
    return { changed, message: parsed.message };
  }

  /** The comparison model: the main model with the attribute's overrides, or null for none. */
  model(main: LobeModel): LobeModel | null {
    const c = this.spec;
    if (!c) return null;
    return { shading: c.shading ?? main.shading, model: resolveModel({ ...main.model, ...c.model }) };
  }
}

/** Comparison presets offered in the picker (any other compare attribute is shown as "custom"). */
export const COMPARE_PRESETS: readonly { value: string; label: string }[] = [
  { value: '', label: 'None' },
  { value: 'geometry:schlick-ggx', label: 'G: Schlick-GGX' },
  { value: 'geometry:smith-separable', label: 'G: separable Smith' },
  { value: 'geometry:smith-height-correlated', label: 'G: height-correlated Smith' },
  { value: 'fresnel:exact', label: 'F: exact Fresnel' },
  { value: 'fresnel:schlick', label: 'F: Schlick' },
  { value: 'diffuse:burley', label: 'Diffuse: Burley' },
  { value: 'multi-scatter:true', label: 'With multi-scatter' },
  { value: 'shading:blinn-phong', label: 'Blinn-Phong (legacy)' },
];

export class ComparePicker {
  /** The panel row: label and select, styled like a schema enum control. */
  readonly row: HTMLElement;
  private readonly select: HTMLSelectElement;

  /** `onPick(text)` gets the chosen preset's compare-attribute text. */
  constructor(id: string, onPick: (text: string) => void) {
    this.row = document.createElement('div');
    this.row.className = 'row enum';
    const label = document.createElement('label');
    label.htmlFor = id;
    label.textContent = 'Compare with';
    const sel = document.createElement('select');
    sel.id = id;
    for (const p of COMPARE_PRESETS) sel.add(new Option(p.label, p.value));
    sel.addEventListener('change', () => onPick(sel.value));
    this.select = sel;
    this.row.append(label, sel);
  }

  /** Show `text` (the current comparison as compare-attribute text; '' for none). */
  sync(text: string): void {
    const sel = this.select;
    sel.querySelector('option[data-custom]')?.remove();
    if (!COMPARE_PRESETS.some((p) => p.value === text)) {
      const o = new Option(`Custom: ${text}`, text);
      o.dataset.custom = '';
      sel.add(o);
    }
    sel.value = text;
  }
}

/**
 * The E(n·v) plot of <pbr-energy>: the directional albedo of a white metal against n·v = cos θv
 * at the widget's roughness, one curve per geometry model. The cursor rests at n·v = 1 (facing
 * the viewer), where the headline reads E.
 */
import type { PanelView } from './panel';

/** Nodes of the E(n·v) curves (step 1/64). */
export const ALBEDO_NODES = 65;

export const ALBEDO_VIEW: PanelView = {
  kind: 'albedo',
  xName: 'n·v',
  yName: 'E',
  xTitle: 'n·v = cos θv',
  yTitle: 'E(n·v)',
  cursorLabel: 'Read-out position n·v',
  initialX: 1,
  title: (roughness) => `Directional albedo E(n·v) of a white metal at roughness ${roughness.toFixed(2)}, per geometry model`,
  restingNode: (curve) => curve.length - 1,
  marker: () => null,
};

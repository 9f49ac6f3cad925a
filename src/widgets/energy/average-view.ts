/**
 * The E_avg plot of <pbr-energy>: the cosine-weighted average albedo of a white metal against
 * roughness, one curve per geometry model, with a marker at the widget's roughness, where the
 * cursor rests until it is moved.
 */
import { nearestNode } from '../../plots/energy';
import type { PanelView } from './panel';

/** Nodes of the E_avg(roughness) curves (step 0.05). */
export const AVERAGE_NODES = 21;

export const AVERAGE_VIEW: PanelView = {
  kind: 'average',
  xName: 'roughness',
  yName: 'E_avg',
  xTitle: 'roughness',
  yTitle: 'E_avg',
  cursorLabel: 'Read-out position roughness',
  initialX: 0,
  title: () => 'Average albedo E_avg against roughness of a white metal, per geometry model',
  restingNode: (curve, roughness) => nearestNode(curve, roughness),
  marker: (roughness) => roughness,
};

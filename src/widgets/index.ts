/**
 * Registers every PBR Lab custom element, and is the widget bundle's API (`npm run
 * build:widgets`: dist/widgets/pbr-lab.js with its declarations): every element class, the
 * base they share, and the types of their readouts and events. Import this once per page (the
 * lesson and index entries do); each module defines its element only if it is not defined yet.
 */
export { PbrElement, type ChangeDetail, type CommonAttribute } from './base/element';
export type { ChangeSource } from '../state/schema';

export { PbrMaterial, type MaterialReadout, type PickDetail } from './material/element';
export { PbrLobe, type LobeElementReadout, type Lobe3dState, type LobeViewMode } from './lobe/element';
export { PbrEnergy, type CursorReadout, type EnergyCurveReadout, type EnergyReadout } from './energy/element';
export { PbrFurnace, type FurnaceReadout, type SphereReadout, type SpherePixelValues } from './furnace/element';
export {
  PbrIbl,
  type ComparisonImages,
  type IblReadout,
  type LutCursorReadout,
  type PixelReadout,
} from './ibl/element';
export { PbrPlayground, type PlaygroundError, type PlaygroundReadout, type PlaygroundTimings } from './playground/element';

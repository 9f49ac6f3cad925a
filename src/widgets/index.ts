/**
 * Registers every PBR Lab custom element. Import this once per page (the lesson and index
 * entries do); each module defines its element only if it is not defined yet.
 */
import './material/element';
import './pbr-lobe';
import './pbr-energy';
import './pbr-furnace';
import './pbr-ibl';

export { PbrMaterial } from './material/element';
export type { MaterialReadout, PickDetail } from './material/element';

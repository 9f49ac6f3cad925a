/**
 * Registers every PBR Lab custom element. Import this once per page (the lesson and index
 * entries do); each module defines its element only if it is not defined yet.
 */
import './pbr-material';
import './pbr-lobe';
import './pbr-energy';
import './pbr-furnace';
import './pbr-ibl';

export { PbrMaterial } from './pbr-material';
export type { MaterialReadout, PickDetail } from './pbr-material';

import { INV_PI } from './constants';

/** Lambertian diffuse lobe, 1 / pi (Lambert 1760, "Photometria"; normalised so albedo 1 reflects all). */
export function Fd_Lambert(): number {
  return INV_PI;
}

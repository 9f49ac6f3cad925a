/**
 * The environments <pbr-ibl> offers, as data (no decoder): ids, labels, what each shows and the
 * exposure that suits it. The images themselves come from environments.ts, loaded on demand.
 */
export type EnvironmentId = 'studio' | 'sky' | 'night' | 'furnace' | 'sun-sky' | 'texel';

export interface EnvironmentInfo {
  readonly id: EnvironmentId;
  readonly label: string;
  /** One sentence: what it is and what it shows. */
  readonly description: string;
  readonly kind: 'exr' | 'analytic';
  /** Exposure (EV) that shows it well; the widget's exposure control adds to it. */
  readonly exposure: number;
}

export const ENVIRONMENTS: readonly EnvironmentInfo[] = [
  {
    id: 'studio',
    label: 'Studio (EXR)',
    kind: 'exr',
    exposure: -1,
    description: 'An indoor photo studio with soft boxes: broad, bright area lights (@pmndrs/assets studio.exr, CC0).',
  },
  {
    id: 'sky',
    label: 'Sunny sky (EXR)',
    kind: 'exr',
    exposure: -2,
    description: 'An open sky with the sun, 20 000 times brighter than the sky around it (@pmndrs/assets sky.exr, CC0).',
  },
  {
    id: 'night',
    label: 'Night (EXR)',
    kind: 'exr',
    exposure: 2,
    description: 'A city at night: dim, with small bright lights (@pmndrs/assets night.exr, CC0).',
  },
  {
    id: 'furnace',
    label: 'Furnace (uniform white)',
    kind: 'analytic',
    exposure: 0,
    description: 'Radiance 1 from every direction: an energy-conserving white surface must read exactly 1 everywhere.',
  },
  {
    id: 'sun-sky',
    label: 'Sun and sky (analytic)',
    kind: 'analytic',
    exposure: -1,
    description: 'A sky gradient and a small sun low behind the sphere, to the right.',
  },
  {
    id: 'texel',
    label: 'Single bright texel (analytic)',
    kind: 'analytic',
    exposure: 0,
    description: 'Black except one texel up and to the right: almost a directional light of irradiance 3.',
  },
];

export const ENVIRONMENT_IDS: readonly EnvironmentId[] = ENVIRONMENTS.map((e) => e.id);

export function environmentInfo(id: EnvironmentId): EnvironmentInfo {
  const info = ENVIRONMENTS.find((e) => e.id === id);
  if (!info) throw new RangeError(`unknown environment "${String(id)}" (known: ${ENVIRONMENT_IDS.join(', ')})`);
  return info;
}

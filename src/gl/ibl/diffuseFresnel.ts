/**
 * The diffuse Fresnel factor of split-sum IBL: with Schlick's F, the Lambert lobe's weight is
 * 1 - F = (1 - F0)(1 - Fc), Fc = (1 - v.h)^5 (Schlick 1994, eq. 15), so in a uniform
 * environment
 *   integral (1 - F) cos / pi dl = (1 - F0)(1 - c(mu)),   c(mu) = (1/pi) integral Fc(v.h) (n.l) dl,
 * a function of n.v alone (shaders/ibl/splitSumShade.glsl). Computed here by Gauss-Legendre
 * quadrature over the hemisphere of l, tabulated at mu_i = i / (N - 1) and interpolated linearly
 * (lookupDiffuseFresnel; GLSL twin diffuseFresnelLookup).
 */
import * as THREE from 'three';
import { gaussLegendre, TABLE_MIN_NDOTV } from '../../brdf/index';
import { floatDataTexture } from '../core/targets';
import { DIFFUSE_FRESNEL_TABLE_SIZE } from './constants';

const PANELS = 4;
const NODES = 24;

function* panelNodes(a: number, b: number): Generator<[number, number]> {
  const { nodes, weights } = gaussLegendre(NODES);
  const width = (b - a) / PANELS;
  for (let p = 0; p < PANELS; p++) {
    const lo = a + p * width;
    for (let k = 0; k < NODES; k++) yield [lo + (width / 2) * (1 + nodes[k]!), (width / 2) * weights[k]!];
  }
}

/**
 * c(mu) by quadrature in (theta_l, phi_l): v = (sin theta_v, 0, mu), v.h = sqrt((1 + v.l) / 2),
 * dl = sin theta dtheta dphi; symmetric in phi, so [0, pi] doubled. The integrand is smooth
 * (v.h >= 0 on the whole upper hemisphere), so 4 x 24 nodes per axis converge to fp64 rounding.
 */
export function diffuseFresnel(NdotV: number): number {
  const mu = Math.min(1, Math.max(NdotV, TABLE_MIN_NDOTV));
  const sinV = Math.sqrt(1 - mu * mu);
  let sum = 0;
  for (const [theta, wt] of panelNodes(0, Math.PI / 2)) {
    const c = Math.cos(theta);
    const s = Math.sin(theta);
    for (const [phi, wp] of panelNodes(0, Math.PI)) {
      const VdotL = sinV * s * Math.cos(phi) + mu * c;
      const VdotH = Math.sqrt(Math.max(0, (1 + VdotL) / 2));
      const x = 1 - VdotH;
      sum += x * x * x * x * x * c * s * wt * wp;
    }
  }
  return (2 * sum) / Math.PI;
}

let table: Float32Array | null = null;

/** c at the nodes mu_i = i / (N - 1), N = DIFFUSE_FRESNEL_TABLE_SIZE. */
export function diffuseFresnelTable(): Float32Array {
  if (!table) {
    const n = DIFFUSE_FRESNEL_TABLE_SIZE;
    table = new Float32Array(n);
    for (let i = 0; i < n; i++) table[i] = diffuseFresnel(i / (n - 1));
  }
  return table;
}

/** Linear interpolation between the table's nodes (the twin of diffuseFresnelLookup in GLSL). */
export function lookupDiffuseFresnel(NdotV: number): number {
  const t = diffuseFresnelTable();
  const n = t.length;
  const x = Math.min(1, Math.max(0, NdotV)) * (n - 1);
  const i0 = Math.min(n - 2, Math.floor(x));
  const f = x - i0;
  return t[i0]! * (1 - f) + t[i0 + 1]! * f;
}

let texture: THREE.DataTexture | null = null;

/** The table as an N x 1 R32F texture (texelFetch only, so NEAREST keeps it complete). */
export function diffuseFresnelTexture(): THREE.DataTexture {
  if (!texture) {
    texture = floatDataTexture(diffuseFresnelTable(), DIFFUSE_FRESNEL_TABLE_SIZE, 1, THREE.RedFormat, { name: 'ibl/diffuse-fresnel' });
  }
  return texture;
}

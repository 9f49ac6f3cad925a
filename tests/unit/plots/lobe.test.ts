import { describe, expect, test } from 'vitest';
import { DEG, gold, params, plastic } from './lobeFixtures';
import { evaluateBrdf, directionalAlbedo, blinnPhongSpecularColor, type Vec3 } from '../../../src/brdf';
import {
  findPeak,
  lobeAtAngle,
  lobeModel,
  sampleAngles,
  sampleHemisphere,
  sampleLobe,
  sliceAngleOf,
  mirrorDirection,
  viewDirection,
  type LobeParams,
} from '../../../src/plots/lobe';
import { buildLobePlot, lobeReadout } from '../../../src/plots/lobe-plot';
import { luminance } from '../../../src/color/luminance';

/** The test's own construction of the directions: n = +z, v in the x-z plane on the x < 0 side. */
function expectedLobe(p: LobeParams, t: number) {
  const v: Vec3 = [-Math.sin(p.thetaV), 0, Math.cos(p.thetaV)];
  const l: Vec3 = [Math.sin(t) * Math.cos(p.phi), Math.sin(t) * Math.sin(p.phi), Math.cos(t)];
  const f = evaluateBrdf(p.material, [0, 0, 1], v, l, p.lobe.model);
  const w = p.quantity === 'fr-cos' ? Math.max(0, Math.cos(t)) : 1;
  return { diffuse: luminance(f.diffuse) * w, specular: luminance(f.specular) * w };
}

describe('lobe samples are the reference BRDF', () => {
  // Same float64 operations in the same order as the test's construction, so equality is exact up
  // to the last bit of the luminance sum; 1e-12 relative leaves room for nothing else.
  const cases: [string, LobeParams][] = [
    ['gold, f_r cos, plane of incidence', params()],
    ['plastic, f_r, slice phi = 35 deg, exact Fresnel', params({ material: plastic, quantity: 'fr', phi: 35 * DEG, lobe: lobeModel({ fresnel: 'exact' }) })],
    ['gold, multi-scatter, grazing', params({ thetaV: 80 * DEG, lobe: lobeModel({ multiScatter: true, geometry: 'smith-separable' }) })],
  ];
  for (const [name, p] of cases) {
    test(name, () => {
      const samples = sampleLobe(p);
      expect(samples.length).toBeGreaterThan(360);
      for (const s of samples) {
        const e = expectedLobe(p, s.t);
        expect(s.diffuse).toBeCloseTo(e.diffuse, 12);
        expect(Math.abs(s.specular - e.specular)).toBeLessThanOrEqual(1e-12 * Math.max(1, e.specular));
        expect(s.total).toBe(s.diffuse + s.specular);
      }
    });
  }

  test('the red channel plots the red channel', () => {
    const p = params({ channel: 'r' });
    const s = lobeAtAngle(p, 20 * DEG);
    const f = evaluateBrdf(gold, [0, 0, 1], viewDirection(p.thetaV), s.l, p.lobe.model);
    expect(s.specular).toBeCloseTo(f.specular[0] * Math.cos(20 * DEG), 14);
  });

  test('the angles cover the whole slice and are sorted', () => {
    const a = sampleAngles(params({ material: { ...gold, roughness: 0.02 } }));
    expect(a[0]).toBeCloseTo(-Math.PI / 2, 15);
    expect(a[a.length - 1]).toBeCloseTo(Math.PI / 2, 15);
    for (let i = 1; i < a.length; i++) expect(a[i]!).toBeGreaterThan(a[i - 1]!);
  });
});

describe('mirror direction and peaks', () => {
  test('in the plane of incidence the mirror direction is at +theta_v', () => {
    for (const theta of [0, 25, 60, 85]) {
      const v = viewDirection(theta * DEG);
      expect(sliceAngleOf(mirrorDirection(v), 0)).toBeCloseTo(theta * DEG, 14);
    }
  });

  test('out of plane the mirror is projected onto the slice: 0 at phi = 90 deg', () => {
    expect(sliceAngleOf(mirrorDirection(viewDirection(50 * DEG)), 90 * DEG)).toBeCloseTo(0, 14);
  });

  test('a low-roughness spike is sampled: the largest sample is within 1% of the peak', () => {
    // r = 0.03 gives a lobe about 2 alpha ~ 0.1 deg wide, far narrower than the 0.5 deg uniform grid.
    const p = params({ material: { ...gold, roughness: 0.03 }, thetaV: 30 * DEG });
    const samples = sampleLobe(p);
    const peak = findPeak(p, 'specular', samples);
    const best = Math.max(...samples.map((s) => s.specular));
    expect(best).toBeGreaterThan(0.99 * peak.value);
    expect(Math.abs(peak.t - 30 * DEG)).toBeLessThan(0.05 * DEG);
  });

  test('the peak is a local maximum and no sample exceeds it', () => {
    for (const thetaV of [10, 45, 80]) {
      const p = params({ thetaV: thetaV * DEG, quantity: 'fr' });
      const samples = sampleLobe(p);
      const peak = findPeak(p, 'total', samples);
      for (const s of samples) expect(s.total).toBeLessThanOrEqual(peak.value);
      // 1e-4 rad either side: far larger than the golden-section bracket (1e-12), far smaller than the lobe.
      if (Math.abs(peak.t) < Math.PI / 2 - 1e-4) {
        expect(lobeAtAngle(p, peak.t - 1e-4).total).toBeLessThanOrEqual(peak.value);
        expect(lobeAtAngle(p, peak.t + 1e-4).total).toBeLessThanOrEqual(peak.value);
      }
    }
  });

  test('no direction on a fine grid beats the peak (global maximum)', () => {
    // 0.005 deg grid. No grid point can exceed the true maximum, and the found peak may fall
    // short of it only by the golden-section tolerance (~1e-12 relative).
    for (const [thetaV, roughness, quantity] of [
      [60, 0.4, 'fr-cos'],
      [30, 0.15, 'fr'],
      [85, 0.7, 'fr-cos'],
      [5, 0.9, 'fr'],
    ] as const) {
      const p = params({ thetaV: thetaV * DEG, quantity, material: { ...gold, roughness } });
      const peak = findPeak(p, 'total');
      let gridMax = 0;
      for (let i = 0; i <= 36000; i += 1) gridMax = Math.max(gridMax, lobeAtAngle(p, -Math.PI / 2 + (Math.PI * i) / 36000).total);
      expect(gridMax).toBeLessThanOrEqual(peak.value * (1 + 1e-12));
    }
  });

  test('at normal view the lobe is symmetric, so it peaks on the normal', () => {
    const p = params({ thetaV: 0 });
    expect(findPeak(p, 'specular').t).toBeCloseTo(0, 6);
  });

  test('off-specular peak: at grazing view f_r peaks beyond the mirror, f_r cos short of it', () => {
    // Torrance and Sparrow 1967: the 1 / (n.l) of f_r pushes its maximum toward grazing; the cosine
    // weighting pulls f_r cos toward the normal. Both shifts are several degrees at r = 0.5, 75 deg.
    const rough = { ...gold, roughness: 0.5 };
    const fr = lobeReadout(buildLobePlot({ material: rough, lobe: lobeModel(), compare: null, thetaDeg: 75, phiDeg: 0, quantity: 'fr', channel: 'luminance' }));
    const frCos = lobeReadout(
      buildLobePlot({ material: rough, lobe: lobeModel(), compare: null, thetaDeg: 75, phiDeg: 0, quantity: 'fr-cos', channel: 'luminance' }),
    );
    expect(fr.mirror).toBeCloseTo(75, 10);
    expect(fr.main.offSpecular).toBeGreaterThan(2);
    expect(frCos.main.offSpecular).toBeLessThan(-2);
  });
});

describe('Blinn-Phong overlay (lesson 2)', () => {
  test('its highlight peaks at k_s (white on a dielectric) whatever the roughness, while GGX grows as roughness falls', () => {
    const peakAtMirror = (roughness: number, shading: 'cook-torrance' | 'blinn-phong') => {
      const p = params({ material: { ...plastic, roughness }, lobe: lobeModel({}, shading), quantity: 'fr' });
      return lobeAtAngle(p, p.thetaV).specular;
    };
    // (n.h)^s = 1 at the mirror direction, so the peak is the specular colour k_s itself.
    const ks = luminance(blinnPhongSpecularColor(plastic));
    expect(ks).toBe(1);
    expect(peakAtMirror(0.2, 'blinn-phong')).toBeCloseTo(ks, 12);
    expect(peakAtMirror(0.8, 'blinn-phong')).toBeCloseTo(ks, 12);
    expect(peakAtMirror(0.2, 'cook-torrance') / peakAtMirror(0.8, 'cook-torrance')).toBeGreaterThan(10);
  });

  test('it has no directional albedo from the microfacet table', () => {
    const plot = buildLobePlot({
      material: plastic,
      lobe: lobeModel(),
      compare: lobeModel({}, 'blinn-phong'),
      thetaDeg: 30,
      phiDeg: 0,
      quantity: 'fr-cos',
      channel: 'luminance',
    });
    expect(plot.compare?.directionalAlbedo).toBeNull();
    expect(plot.main.directionalAlbedo).toBe(directionalAlbedo(Math.cos(30 * DEG), plastic.roughness, plot.main.lobe.model));
  });
});

describe('plot assembly', () => {
  test('the comparison is sampled on the same angles and is its own model', () => {
    const plot = buildLobePlot({
      material: gold,
      lobe: lobeModel({ geometry: 'schlick-ggx' }),
      compare: lobeModel({ geometry: 'smith-height-correlated' }),
      thetaDeg: 70,
      phiDeg: 0,
      quantity: 'fr-cos',
      channel: 'luminance',
    });
    const c = plot.compare!;
    expect(c.samples.map((s) => s.t)).toEqual(plot.main.samples.map((s) => s.t));
    const p = { ...c.params };
    for (const s of c.samples.filter((_, i) => i % 17 === 0)) expect(s.specular).toBeCloseTo(expectedLobe(p, s.t).specular, 12);
    // Schlick-GGX and height-correlated Smith differ by percents at 70 deg and r = 0.4.
    expect(Math.abs(c.peak.value / plot.main.peak.value - 1)).toBeGreaterThan(0.01);
    expect(plot.max).toBeGreaterThanOrEqual(Math.max(c.peak.value, plot.main.peak.value));
  });

  test('the hemisphere grid (for a 3D view) holds the same function', () => {
    const p = params();
    const grid = sampleHemisphere(p, 10, 8);
    for (let i = 0; i < grid.l.length; i += 7) {
      const l = grid.l[i]!;
      const f = evaluateBrdf(gold, [0, 0, 1], viewDirection(p.thetaV), l, p.lobe.model);
      expect(grid.values[i]!.specular).toBeCloseTo(luminance(f.specular) * l[2], 12);
    }
  });
});

describe('following a picked point', () => {
  test('the picked v and l are reproduced in the lobe frame', async () => {
    const { frameOfPick, sliceDirection, viewDirection } = await import('../../../src/plots/lobe');
    // An arbitrary tilted normal and directions (world space), then the frame's round trip:
    // v is at thetaV in the plane of incidence; l lies in the slice at its signed angle.
    const n: Vec3 = [0.3, 0.8, 0.52];
    const v: Vec3 = [0.9, 0.2, 0.4];
    for (const l of [
      [0.1, 0.3, 0.95],
      [-0.6, 0.7, 0.2],
      [0.9, 0.5, -0.1],
    ] as Vec3[]) {
      const f = frameOfPick(n, v, l);
      const nu = Math.hypot(...n);
      const NdotL = (n[0] * l[0] + n[1] * l[1] + n[2] * l[2]) / (nu * Math.hypot(...l));
      if (!(NdotL > 0)) {
        expect(f).toBeNull();
        continue;
      }
      expect(f).not.toBeNull();
      const NdotV = (n[0] * v[0] + n[1] * v[1] + n[2] * v[2]) / (nu * Math.hypot(...v));
      expect(Math.cos(f!.thetaV)).toBeCloseTo(NdotV, 12);
      expect(f!.phi).toBeGreaterThanOrEqual(0);
      expect(f!.phi).toBeLessThanOrEqual(Math.PI / 2);
      // Angles between v and l are frame-invariant: compare the world value with the lobe frame's.
      const VdotL = (v[0] * l[0] + v[1] * l[1] + v[2] * l[2]) / (Math.hypot(...v) * Math.hypot(...l));
      const vl = viewDirection(f!.thetaV);
      const ll = sliceDirection(f!.tL, f!.phi);
      expect(vl[0] * ll[0] + vl[1] * ll[1] + vl[2] * ll[2]).toBeCloseTo(VdotL, 12);
      expect(ll[2]).toBeCloseTo(NdotL, 12);
    }
  });
});

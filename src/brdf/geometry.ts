import type { GeometryModel } from './models';
import { G_SchlickGGX, V_SchlickGGX } from './G_SchlickGGX';
import { G_SmithSeparable, V_SmithSeparable } from './G_SmithSeparable';
import { G_SmithHeightCorrelated, V_SmithGGXCorrelated } from './V_SmithGGXCorrelated';

type GeometryFn = (NdotV: number, NdotL: number, alpha: number) => number;

/** The masking-shadowing term G(v, l) of a geometry model. */
export const G_BY_MODEL: Readonly<Record<GeometryModel, GeometryFn>> = {
  'schlick-ggx': G_SchlickGGX,
  'smith-separable': G_SmithSeparable,
  'smith-height-correlated': G_SmithHeightCorrelated,
};

/** The visibility V = G / (4 n.v n.l) of a geometry model, each in its cancelled, stable form. */
export const V_BY_MODEL: Readonly<Record<GeometryModel, GeometryFn>> = {
  'schlick-ggx': V_SchlickGGX,
  'smith-separable': V_SmithSeparable,
  'smith-height-correlated': V_SmithGGXCorrelated,
};
